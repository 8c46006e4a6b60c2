// Statistics for campaign summaries: Wilson intervals for one policy's success rate, and the
// paired comparison of two policies run on the same trials (Newcombe's hybrid score interval
// for the difference, the exact McNemar test). Bad input (negative counts, more successes
// than trials, a confidence outside (0, 1)) throws std::invalid_argument.
#ifndef MEND_TOOLS_CAMPAIGN_SUMMARY_STATISTICS_H_
#define MEND_TOOLS_CAMPAIGN_SUMMARY_STATISTICS_H_

#include <vector>

namespace mend::campaign {

// A closed interval [lo, hi].
struct Interval {
  double lo = 0, hi = 0;
};

//---------------------------------------------------------------------------------------------
// Building blocks

// The standard normal quantile: x with Phi(x) = p, for p in (0, 1); -inf at 0, +inf at 1.
// Acklam's rational approximation refined by one Halley step (relative error about 1e-15).
// Throws std::invalid_argument for p outside [0, 1] or NaN.
double NormalQuantile(double p);

// The exact two-sided McNemar p-value for `a_only` and `b_only` discordant pairs:
// min(1, 2 P(X <= min(a_only, b_only))) with X ~ Binomial(a_only + b_only, 1/2); 1 when there
// are no discordant pairs. Accurate to a few ulps of relative error for any int counts (Loader's
// saddle-point binomial terms); a p-value below about 1e-308 underflows to 0.
// Throws std::invalid_argument for a negative count.
double McNemarExactP(int a_only, int b_only);

//---------------------------------------------------------------------------------------------
// One policy

// The Wilson score interval for a binomial proportion `successes` / `trials` at the given
// two-sided `confidence` (e.g. 0.95), within [0, 1]; {0, 1} when trials == 0.
// Throws std::invalid_argument for negative counts, successes > trials, or a confidence
// outside (0, 1).
Interval WilsonInterval(int successes, int trials, double confidence = 0.95);

//---------------------------------------------------------------------------------------------
// Two policies on the same trials

// The comparison of policy a with policy b on paired trials.
struct PairedComparison {
  double difference = 0;   // success rate of a minus that of b, (a_only - b_only) / n
  Interval difference_ci;  // Newcombe's hybrid score interval, within [-1, 1]
  double mcnemar_p = 1;    // exact two-sided McNemar p-value
  int both = 0, a_only = 0, b_only = 0, neither = 0;  // the 2x2 table it was computed from
};

// Compares policies a and b from the 2x2 table of paired outcomes: `both` trials where both
// succeed, `a_only` where only a does, `b_only` where only b does, `neither`. The interval is
// Newcombe (1998, Stat Med 17:2635) method 10: the Wilson intervals of the two marginal rates
// combined with the phi correlation of the table (its numerator AD - BC reduced by n/2 when
// positive, at most to 0; phi = 0 when a margin is empty). With no trials at all, the
// difference is 0, the interval [-1, 1] and the p-value 1.
// Throws std::invalid_argument for negative counts or a confidence outside (0, 1).
PairedComparison ComparePaired(int both, int a_only, int b_only, int neither,
                               double confidence = 0.95);

// ComparePaired on per-trial outcomes: a[i] and b[i] tell whether policy a and policy b
// succeeded on trial i. Throws std::invalid_argument when the vectors differ in length.
PairedComparison ComparePairedOutcomes(const std::vector<bool>& a, const std::vector<bool>& b,
                                       double confidence = 0.95);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_SUMMARY_STATISTICS_H_
