#include "recovery/multiple_outcome_analysis.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace mend::recovery {
namespace {

using core::TestReading;

std::string Joined(const std::vector<std::string>& names, const char* separator = " ") {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : separator) + name;
  return text;
}

class Elimination {
 public:
  explicit Elimination(const OutcomeModel& model) : model_(model) {
    for (std::size_t i = 0; i < model.outcomes.size(); ++i) remaining_.push_back(i);
  }

  // True when the answer of `test` could remove a remaining outcome (Fig 5.5: tests whose
  // eliminations have all been made already are unnecessary).
  bool Useful(const OutcomeTest& test) const {
    return std::any_of(remaining_.begin(), remaining_.end(),
                       [&](std::size_t o) { return test.entries[o] != 0; });
  }

  // Applies the answer `value` of `test`; returns the names removed.
  std::vector<std::string> Apply(const OutcomeTest& test, bool value) {
    std::vector<std::string> removed;
    std::vector<std::size_t> kept;
    for (std::size_t o : remaining_) {
      if (test.entries[o] == (value ? -1 : 1)) {
        removed.push_back(model_.outcomes[o]);
      } else {
        kept.push_back(o);
      }
    }
    remaining_ = std::move(kept);
    return removed;
  }

  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (std::size_t o : remaining_) names.push_back(model_.outcomes[o]);
    return names;
  }

  bool Empty() const { return remaining_.empty(); }

  // One outcome left.
  bool Single() const { return remaining_.size() == 1; }

  // The remaining outcomes share one recovery (5.2.3: a positive TOUCH-TEST solves the
  // problem, whichever of IN-GRASP and PALM-TOUCH it was).
  bool SameRecovery() const {
    if (remaining_.empty()) return false;
    std::set<std::string> recoveries;
    for (std::size_t o : remaining_) {
      const OutcomeRecovery* recovery = model_.RecoveryOf(model_.outcomes[o]);
      recoveries.insert(recovery == nullptr ? "" : RecoveryKey(*recovery));
    }
    return recoveries.size() == 1;
  }

  bool Remains(std::string_view outcome) const {
    return std::any_of(remaining_.begin(), remaining_.end(),
                       [&](std::size_t o) { return model_.outcomes[o] == outcome; });
  }

 private:
  const OutcomeModel& model_;
  std::vector<std::size_t> remaining_;
};

// The next information-gathering action: the first ordering rule that applies and whose test
// is useful; failing that, the cheapest useful one not yet run.
const OutcomeTest* NextAcquire(const OutcomeModel& model, const Elimination& state,
                               const std::set<std::string>& run) {
  for (const AcquireRule& rule : model.rules) {
    if (run.count(rule.test) != 0) continue;
    const int index = model.TestIndex(rule.test);
    if (index < 0) continue;
    const bool applies = std::any_of(rule.if_any.begin(), rule.if_any.end(),
                                     [&](const std::string& o) { return state.Remains(o); });
    if (applies && state.Useful(model.tests[index])) return &model.tests[index];
  }
  const OutcomeTest* best = nullptr;
  for (const OutcomeTest& test : model.tests) {
    if (test.kind != OutcomeTest::Kind::kAcquire || run.count(test.name) != 0) continue;
    if (state.Useful(test) && (best == nullptr || test.cost < best->cost)) best = &test;
  }
  return best;
}

std::vector<core::Step> Bind(const OutcomeModel& model, const OutcomeRecovery& recovery,
                             const std::vector<std::string>& args,
                             const std::string& failure_frame) {
  std::vector<core::Step> steps = recovery.steps;
  for (core::Step& step : steps) {
    for (std::string& arg : step.args) {
      if (arg == "FAILURE-HAND") {
        arg = failure_frame;
        continue;
      }
      const auto param = std::find(model.params.begin(), model.params.end(), arg);
      if (param != model.params.end() && param - model.params.begin() < std::ssize(args)) {
        arg = args[param - model.params.begin()];
      }
    }
  }
  return steps;
}

}  // namespace

std::string_view OutcomeResultName(OutcomeAnalysis::Result result) {
  switch (result) {
    case OutcomeAnalysis::Result::kIdentified:
      return "identified";
    case OutcomeAnalysis::Result::kAmbiguous:
      return "ambiguous";
    case OutcomeAnalysis::Result::kAnomaly:
      return "anomaly";
  }
  return "ambiguous";
}

OutcomeAnalysis AnalyseOutcomes(const OutcomeModel& model, OutcomeTestReader& reader,
                                const std::vector<std::string>& args,
                                const std::string& failure_frame) {
  OutcomeAnalysis analysis;
  analysis.model = model.name;
  Elimination state(model);
  std::set<std::string> run;
  auto record = [&](const OutcomeTest& test, TestReading reading) {
    OutcomeTestRun entry{test.name, test.kind, std::move(reading), {}, {}, {}};
    if (entry.reading.status == TestReading::Status::kRead) {
      entry.eliminated = state.Apply(test, entry.reading.value);
    }
    entry.remaining = state.Names();
    analysis.tests_run.push_back(std::move(entry));
    run.insert(test.name);
  };
  // Fig 5.5: the feedback tests, in the model's order, while they can still eliminate.
  for (const OutcomeTest& test : model.tests) {
    if (test.kind != OutcomeTest::Kind::kFeedback || state.Empty() || state.Single()) continue;
    if (state.Useful(test)) record(test, reader.Feedback(test.name));
  }
  // 5.2.3: information-gathering actions while more than one outcome remains (a test may also
  // measure what the recovery needs: PISV-BUMP-TEST finds the object's side and place).
  while (!state.Empty() && !state.Single()) {
    const OutcomeTest* test = NextAcquire(model, state, run);
    if (test == nullptr) break;
    record(*test, reader.Acquire(test->name));
  }
  analysis.remaining = state.Names();
  if (state.Empty()) {
    analysis.result = OutcomeAnalysis::Result::kAnomaly;
    const OutcomeTestRun& last = analysis.tests_run.back();
    analysis.why = "anomaly: every outcome was eliminated (" + last.test + " " +
                   (last.reading.value ? "true" : "false") + " removed the last, " +
                   Joined(last.eliminated) + ")";
    return analysis;
  }
  const bool unread =
      std::any_of(analysis.tests_run.begin(), analysis.tests_run.end(), [](auto& t) {
        return t.kind == OutcomeTest::Kind::kAcquire &&
               t.reading.status != TestReading::Status::kRead;
      });
  if (!state.Single() && (unread || !state.SameRecovery())) {
    analysis.result = OutcomeAnalysis::Result::kAmbiguous;
    analysis.why = std::string(unread ? "an information-gathering action gave no reading; " : "") +
                   "no test left to tell " + Joined(analysis.remaining, ", ") + " apart";
    return analysis;
  }
  analysis.result = OutcomeAnalysis::Result::kIdentified;
  analysis.identified = Joined(analysis.remaining, "|");
  analysis.recovery = BoundRecovery(model, analysis.remaining.front(), args, failure_frame);
  analysis.human_aid = RecoveryAsksForAid(model, analysis.remaining.front());
  analysis.why = "outcome " + analysis.identified + " identified";
  return analysis;
}

bool RecoveryAsksForAid(const OutcomeModel& model, std::string_view outcome) {
  const OutcomeRecovery* recovery = model.RecoveryOf(outcome);
  return recovery != nullptr && recovery->human_aid;
}

std::vector<core::Step> BoundRecovery(const OutcomeModel& model, std::string_view outcome,
                                      const std::vector<std::string>& args,
                                      const std::string& failure_frame) {
  const OutcomeRecovery* recovery = model.RecoveryOf(outcome);
  return recovery == nullptr ? std::vector<core::Step>{}
                             : Bind(model, *recovery, args, failure_frame);
}

std::string DescribeTests(const OutcomeAnalysis& analysis) {
  std::string text;
  for (const OutcomeTestRun& test : analysis.tests_run) {
    text += text.empty() ? "" : "; ";
    text += test.test + " ";
    if (test.reading.status != TestReading::Status::kRead) {
      text += "no reading (" + test.reading.detail + ")";
      continue;
    }
    text += test.reading.value ? "true" : "false";
    if (!test.posterior.empty()) {
      const auto best = std::max_element(test.posterior.begin(), test.posterior.end());
      char share[16];
      std::snprintf(share, sizeof share, " %.2f)", *best);
      text += " (" + test.remaining.at(best - test.posterior.begin()) + share;
      continue;
    }
    text += test.eliminated.empty() ? " (eliminated nothing)"
                                    : " (eliminated " + Joined(test.eliminated) + ")";
  }
  return text;
}

}  // namespace mend::recovery
