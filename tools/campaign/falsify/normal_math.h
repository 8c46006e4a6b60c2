// The standard normal distribution for the falsifier: its CDF and log density, and a portable
// draw (the same numbers on every machine and library). Its quantile is summary/statistics.h's.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_NORMAL_MATH_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_NORMAL_MATH_H_

#include <random>

namespace mend::campaign {

// P(Z <= z).
double NormalCdf(double z);

// log of the standard normal density at z.
double NormalLogDensity(double z);

// A standard normal draw: Box-Muller on two uniforms of 53 bits, two outputs of `rng`.
double StandardNormal(std::mt19937_64& rng);

// A uniform number in [0, 1) from one output of `rng` (its top 53 bits).
double UnitUniform(std::mt19937_64& rng);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_NORMAL_MATH_H_
