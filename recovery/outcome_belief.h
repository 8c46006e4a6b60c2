// The probabilistic reading of an outcome model (issue 21): a posterior over its outcomes from
// test readings, with each test's likelihood of reading true in each outcome and the outcomes'
// frequencies as the prior. A learned model (`mend learn`) gives both as counts (READINGS,
// FREQUENCIES); a model without them, such as the thesis's, is read through its entries.
// Readings are taken as independent given the outcome (naive Bayes).
#ifndef MEND_RECOVERY_OUTCOME_BELIEF_H_
#define MEND_RECOVERY_OUTCOME_BELIEF_H_

#include <string>
#include <vector>

#include "recovery/outcome_model.h"

namespace mend::recovery {

struct BeliefOptions {
  // Without READINGS, an entry 1 reads true with probability 1 - entry_error, an entry -1 with
  // entry_error, an entry 0 with 1/2.
  double entry_error = 0.05;
};

// P(test reads true | outcome) for every test and outcome of `model`: from a test's READINGS
// the Jeffreys posterior mean (k + 1/2) / (n + 1), else from its entries.
std::vector<std::vector<double>> TrueLikelihoods(const OutcomeModel& model,
                                                 const BeliefOptions& options = {});

// The prior over the outcomes: FREQUENCIES (each plus 1/2, normalised), else uniform.
std::vector<double> OutcomePrior(const OutcomeModel& model);

// For each outcome, the index of its recovery class: outcomes whose recoveries are the same
// steps share one (PALM-TOUCH and IN-GRASP: NULL-PLAN), numbered in order of first outcome.
std::vector<int> RecoveryClasses(const OutcomeModel& model);

// The belief after some readings. Copyable: test selection looks ahead on copies.
class OutcomeBelief {
 public:
  OutcomeBelief(const OutcomeModel& model, const BeliefOptions& options = {});

  // Takes the reading `value` of test `test` (an index into the model's tests).
  void Observe(int test, bool value);

  // RecoveryClasses of the model.
  const std::vector<int>& classes() const { return classes_; }
  // The posterior over the outcomes, summing to 1.
  std::vector<double> Posterior() const;
  // The posterior of each recovery class (RecoveryClasses' numbering).
  std::vector<double> ClassPosterior() const;
  // The natural log of the readings' likelihood under the catalogued outcomes,
  // log sum_o prior(o) prod_t P(reading_t | o); 0 before any reading.
  double LogLikelihood() const;
  // The natural log of the readings' likelihood given outcome `o` alone,
  // log prod_t P(reading_t | o); 0 before any reading.
  double LogLikelihoodGiven(int o) const;
  // The probability that `test` reads true now.
  double ProbabilityTrue(int test) const;
  // How much reading `test` is expected to lower the entropy (in nats) of the recovery-class
  // posterior: the information it gives about which recovery applies.
  double ExpectedGain(int test) const;

 private:
  std::vector<std::vector<double>> likelihoods_;  // [test][outcome]: P(true)
  std::vector<int> classes_;
  int class_count_ = 0;
  std::vector<double> log_weights_;  // log prior + log likelihood, per outcome
  std::vector<double> log_prior_;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_OUTCOME_BELIEF_H_
