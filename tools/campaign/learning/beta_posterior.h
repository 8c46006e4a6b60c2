// The Beta posterior of a test's probability of reading true in one outcome, from discovery's
// counts: a Jeffreys prior Beta(1/2, 1/2) updated by `true_count` of `n` readings, and its
// equal-tailed credible interval. Bad input (negative counts, more true readings than
// readings, a level outside (0, 1)) throws std::invalid_argument.
#ifndef MEND_TOOLS_CAMPAIGN_LEARNING_BETA_POSTERIOR_H_
#define MEND_TOOLS_CAMPAIGN_LEARNING_BETA_POSTERIOR_H_

#include "tools/campaign/summary/statistics.h"

namespace mend::campaign {

// The regularized incomplete beta function I_x(a, b), for a, b > 0 and x in [0, 1]: the
// continued fraction of Abramowitz and Stegun 26.5.8, evaluated by the modified Lentz method
// on whichever of x and 1 - x converges faster; about 1e-14 absolute.
double RegularizedIncompleteBeta(double a, double b, double x);

// The p-quantile of Beta(a, b): x with I_x(a, b) = p, by bisection to 1e-14.
double BetaQuantile(double a, double b, double p);

struct BetaPosterior {
  int true_count = 0;
  int n = 0;
  double alpha() const { return true_count + 0.5; }
  double beta() const { return n - true_count + 0.5; }
  double mean() const { return alpha() / (n + 1.0); }
  // The equal-tailed credible interval at `level` (e.g. 0.95: the 2.5% and 97.5% quantiles).
  Interval Credible(double level = 0.95) const;
};

// The Jeffreys posterior of `true_count` of `n`.
BetaPosterior JeffreysPosterior(int true_count, int n);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_LEARNING_BETA_POSTERIOR_H_
