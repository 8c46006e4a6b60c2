#include "recovery/outcome_belief.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mend::recovery {
namespace {

double Entropy(const std::vector<double>& p) {
  double h = 0;
  for (const double x : p) {
    if (x > 0) h -= x * std::log(x);
  }
  return h;
}

// log sum exp of `values`.
double LogSum(const std::vector<double>& values) {
  const double top = *std::max_element(values.begin(), values.end());
  double sum = 0;
  for (const double v : values) sum += std::exp(v - top);
  return top + std::log(sum);
}

}  // namespace

std::vector<std::vector<double>> TrueLikelihoods(const OutcomeModel& model,
                                                 const BeliefOptions& options) {
  std::vector<std::vector<double>> likelihoods;
  for (const OutcomeTest& test : model.tests) {
    std::vector<double> row(model.outcomes.size(), 0.5);
    for (std::size_t o = 0; o < row.size(); ++o) {
      if (o < test.readings.size()) {
        const ReadingCount& c = test.readings[o];
        row[o] = (c.true_count + 0.5) / (c.count + 1.0);
      } else if (o < test.entries.size() && test.entries[o] != 0) {
        row[o] = test.entries[o] > 0 ? 1 - options.entry_error : options.entry_error;
      }
    }
    likelihoods.push_back(std::move(row));
  }
  return likelihoods;
}

std::vector<double> OutcomePrior(const OutcomeModel& model) {
  const std::size_t n = model.outcomes.size();
  std::vector<double> prior(n, n == 0 ? 0 : 1.0 / n);
  if (model.frequencies.size() != n || n == 0) return prior;
  double total = 0;
  for (std::size_t o = 0; o < n; ++o) total += prior[o] = model.frequencies[o] + 0.5;
  for (double& p : prior) p /= total;
  return prior;
}

std::vector<int> RecoveryClasses(const OutcomeModel& model) {
  std::map<std::string, int> numbers;
  std::vector<int> classes;
  for (const std::string& outcome : model.outcomes) {
    std::string key = "?" + outcome;  // no recovery: a class of its own
    if (const OutcomeRecovery* recovery = model.RecoveryOf(outcome)) key = RecoveryKey(*recovery);
    const auto [it, added] = numbers.try_emplace(key, static_cast<int>(numbers.size()));
    classes.push_back(it->second);
  }
  return classes;
}

OutcomeBelief::OutcomeBelief(const OutcomeModel& model, const BeliefOptions& options)
    : likelihoods_(TrueLikelihoods(model, options)), classes_(RecoveryClasses(model)) {
  for (const int c : classes_) class_count_ = std::max(class_count_, c + 1);
  for (const double p : OutcomePrior(model)) log_weights_.push_back(std::log(p));
  log_prior_ = log_weights_;
}

void OutcomeBelief::Observe(int test, bool value) {
  const std::vector<double>& row = likelihoods_[test];
  for (std::size_t o = 0; o < log_weights_.size(); ++o) {
    log_weights_[o] += std::log(value ? row[o] : 1 - row[o]);
  }
}

std::vector<double> OutcomeBelief::Posterior() const {
  std::vector<double> p(log_weights_.size());
  if (p.empty()) return p;
  const double total = LogSum(log_weights_);
  for (std::size_t o = 0; o < p.size(); ++o) p[o] = std::exp(log_weights_[o] - total);
  return p;
}

std::vector<double> OutcomeBelief::ClassPosterior() const {
  std::vector<double> p(class_count_, 0.0);
  const std::vector<double> outcomes = Posterior();
  for (std::size_t o = 0; o < outcomes.size(); ++o) p[classes_[o]] += outcomes[o];
  return p;
}

double OutcomeBelief::LogLikelihood() const {
  return log_weights_.empty() ? 0 : LogSum(log_weights_);
}

double OutcomeBelief::LogLikelihoodGiven(int o) const {
  return log_weights_[o] - log_prior_[o];
}

double OutcomeBelief::ProbabilityTrue(int test) const {
  const std::vector<double> p = Posterior();
  double sum = 0;
  for (std::size_t o = 0; o < p.size(); ++o) sum += p[o] * likelihoods_[test][o];
  return sum;
}

double OutcomeBelief::ExpectedGain(int test) const {
  const double p_true = ProbabilityTrue(test);
  OutcomeBelief if_true = *this, if_false = *this;
  if_true.Observe(test, true);
  if_false.Observe(test, false);
  const double after = p_true * Entropy(if_true.ClassPosterior()) +
                       (1 - p_true) * Entropy(if_false.ClassPosterior());
  return Entropy(ClassPosterior()) - after;
}

}  // namespace mend::recovery
