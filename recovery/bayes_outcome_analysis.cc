#include "recovery/bayes_outcome_analysis.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace mend::recovery {
namespace {

using core::TestReading;

std::string Fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// The information-gathering action not yet run with the most expected information per unit of
// cost, or -1 when none is worth running.
int NextAcquire(const OutcomeModel& model, const OutcomeBelief& belief, const std::set<int>& run,
                const BayesOptions& options) {
  int best = -1;
  double best_rate = 0;
  for (std::size_t t = 0; t < model.tests.size(); ++t) {
    const OutcomeTest& test = model.tests[t];
    if (test.kind != OutcomeTest::Kind::kAcquire || run.count(static_cast<int>(t)) != 0) continue;
    const double gain = belief.ExpectedGain(static_cast<int>(t));
    if (gain < options.min_gain) continue;
    const double rate = gain / std::max(test.cost, 1e-9);
    if (best < 0 || rate > best_rate) {
      best = static_cast<int>(t);
      best_rate = rate;
    }
  }
  return best;
}

// The most probable recovery class, and its most probable outcome (-1: no outcomes).
// ANOMALY-THRESHOLDS: the readings' likelihood given each outcome is below that outcome's
// threshold (an outcome without one is never unlike them).
bool UnlikeEveryOutcome(const OutcomeModel& model, const std::vector<double>& given) {
  if (model.anomaly_thresholds.empty()) return false;
  for (std::size_t o = 0; o < given.size(); ++o) {
    const std::optional<double>& threshold = model.anomaly_thresholds[o];
    if (!threshold || given[o] >= *threshold) return false;
  }
  return true;
}

int BestOutcome(const OutcomeModel& model, const OutcomeBelief& belief) {
  const std::vector<double> classes = belief.ClassPosterior();
  const std::vector<double> posterior = belief.Posterior();
  const std::vector<int>& class_of = belief.classes();
  int best = -1;
  for (std::size_t o = 0; o < model.outcomes.size(); ++o) {
    const bool better =
        best < 0 || classes[class_of[o]] > classes[class_of[best]] ||
        (classes[class_of[o]] == classes[class_of[best]] && posterior[o] > posterior[best]);
    if (better) best = static_cast<int>(o);
  }
  return best;
}

// An information-gathering action an ACQUIRE-WHEN rule names for an outcome of `best`'s
// recovery class, whose entries tell two outcomes of that class apart, not yet run; -1 when
// none. Such a test cannot change the recovery, but the recovery may need what it measures
// (5.2.3: PISV-BUMP-TEST finds which side the object is on, and where).
int MeasurementForTheRecovery(const OutcomeModel& model, const std::vector<int>& class_of, int best,
                              const std::set<int>& run) {
  std::vector<int> members;
  for (std::size_t o = 0; o < model.outcomes.size(); ++o) {
    if (class_of[o] == class_of[best]) members.push_back(static_cast<int>(o));
  }
  for (const AcquireRule& rule : model.rules) {
    const int t = model.TestIndex(rule.test);
    if (t < 0 || run.count(t) != 0) continue;
    const bool names_member = std::any_of(rule.if_any.begin(), rule.if_any.end(), [&](auto& o) {
      const int index = model.OutcomeIndex(o);
      return index >= 0 && class_of[index] == class_of[best];
    });
    const std::vector<int>& entries = model.tests[t].entries;
    const bool separates = std::any_of(members.begin(), members.end(), [&](int a) {
      return std::any_of(members.begin(), members.end(), [&](int b) {
        return entries[a] != 0 && entries[b] != 0 && entries[a] != entries[b];
      });
    });
    if (names_member && separates) return t;
  }
  return -1;
}

}  // namespace

OutcomeAnalysis AnalyseOutcomesBayes(const OutcomeModel& model, OutcomeTestReader& reader,
                                     const std::vector<std::string>& args,
                                     const std::string& failure_frame,
                                     const BayesOptions& options) {
  OutcomeAnalysis analysis;
  analysis.model = model.name;
  OutcomeBelief belief(model, options.belief);
  std::set<int> run;
  auto record = [&](int t, TestReading reading) {
    const OutcomeTest& test = model.tests[t];
    if (reading.status == TestReading::Status::kRead) belief.Observe(t, reading.value);
    analysis.tests_run.push_back(
        {test.name, test.kind, std::move(reading), {}, model.outcomes, belief.Posterior()});
    run.insert(t);
  };
  for (std::size_t t = 0; t < model.tests.size(); ++t) {
    if (model.tests[t].kind != OutcomeTest::Kind::kFeedback) continue;
    record(static_cast<int>(t), reader.Feedback(model.tests[t].name));
  }
  while (true) {
    const std::vector<double> classes = belief.ClassPosterior();
    if (classes.empty() || *std::max_element(classes.begin(), classes.end()) >= options.level) {
      break;
    }
    const int next = NextAcquire(model, belief, run, options);
    if (next < 0) break;
    record(next, reader.Acquire(model.tests[next].name));
  }
  // what the recovery of the likeliest class needs measured, once the class is settled
  std::string unmeasured;  // such a test that gave no reading
  for (int best = BestOutcome(model, belief); best >= 0 && unmeasured.empty();) {
    const int measure = MeasurementForTheRecovery(model, belief.classes(), best, run);
    if (measure < 0) break;
    record(measure, reader.Acquire(model.tests[measure].name));
    if (analysis.tests_run.back().reading.status != TestReading::Status::kRead) {
      unmeasured = model.tests[measure].name;
    }
    best = BestOutcome(model, belief);
  }
  const bool unread =
      std::any_of(analysis.tests_run.begin(), analysis.tests_run.end(), [](auto& t) {
        return t.kind == OutcomeTest::Kind::kAcquire &&
               t.reading.status != TestReading::Status::kRead;
      });
  analysis.remaining = model.outcomes;
  analysis.posterior = belief.Posterior();
  analysis.log_likelihood = belief.LogLikelihood();
  const std::vector<double> classes = belief.ClassPosterior();
  const std::vector<int>& class_of = belief.classes();
  const int best = BestOutcome(model, belief);
  if (best < 0) {
    analysis.why = "the model has no outcomes";
    return analysis;
  }
  for (std::size_t o = 0; o < model.outcomes.size(); ++o) {
    analysis.outcome_log_likelihoods.push_back(belief.LogLikelihoodGiven(static_cast<int>(o)));
  }
  if (UnlikeEveryOutcome(model, analysis.outcome_log_likelihoods)) {
    analysis.result = OutcomeAnalysis::Result::kAnomaly;
    analysis.why = "anomaly: the readings are unlike every outcome (log-likelihood given " +
                   model.outcomes[best] + ", the likeliest, " +
                   Fixed(analysis.outcome_log_likelihoods[best], 2) + ", below its threshold " +
                   Fixed(*model.anomaly_thresholds[best], 2) + ")";
    return analysis;
  }
  const double likelihood = *analysis.log_likelihood;
  if (model.anomaly_threshold && likelihood < *model.anomaly_threshold) {
    analysis.result = OutcomeAnalysis::Result::kAnomaly;
    analysis.why = "anomaly: the readings' log-likelihood " + Fixed(likelihood, 2) +
                   " is below the model's threshold " + Fixed(*model.anomaly_threshold, 2) +
                   " (most like " + model.outcomes[best] + ")";
    return analysis;
  }
  const double sure = classes[class_of[best]];
  // as the thesis's MOA: a test that gave no reading leaves an unsure answer ambiguous, and a
  // recovery that needs a measurement it could not take cannot be carried out
  if (!unmeasured.empty() || (unread && sure < options.level)) {
    analysis.result = OutcomeAnalysis::Result::kAmbiguous;
    analysis.why = !unmeasured.empty()
                       ? unmeasured + " gave no reading, and the recovery of " +
                             model.outcomes[best] + " needs what it measures"
                       : "an information-gathering action gave no reading; the likeliest, " +
                             model.outcomes[best] + ", has posterior " + Fixed(sure, 3);
    return analysis;
  }
  analysis.result = OutcomeAnalysis::Result::kIdentified;
  analysis.identified = model.outcomes[best];
  analysis.recovery = BoundRecovery(model, analysis.identified, args, failure_frame);
  analysis.human_aid = RecoveryAsksForAid(model, analysis.identified);
  analysis.why = "outcome " + analysis.identified + " identified, posterior " +
                 Fixed(analysis.posterior[best], 3) + " (its recovery's " + Fixed(sure, 3) + ")" +
                 (sure < options.level ? ", the most probable when no test was left" : "");
  return analysis;
}

}  // namespace mend::recovery
