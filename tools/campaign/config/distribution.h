// A scalar error distribution of a campaign config: fixed, uniform, normal, or a mixture of
// those, drawn from a trial's own random stream.
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_DISTRIBUTION_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_DISTRIBUTION_H_

#include <random>
#include <string>
#include <vector>

namespace mend::campaign {

struct Distribution {
  enum class Kind { kFixed, kUniform, kNormal, kMixture };
  Kind kind = Kind::kFixed;
  double value = 0;            // kFixed
  double min = 0, max = 0;     // kUniform: [min, max)
  double mean = 0, sigma = 0;  // kNormal
  // kNormal: optional truncation; a draw outside [lo, hi] is clipped to it.
  double lo = -1e300, hi = 1e300;
  // kMixture: components (none of them a mixture) with weights summing to 1.
  std::vector<double> weights;
  std::vector<Distribution> components;

  static Distribution Fixed(double v) {
    Distribution d;
    d.value = v;
    return d;
  }
  static Distribution Uniform(double a, double b) {
    Distribution d;
    d.kind = Kind::kUniform;
    d.min = a;
    d.max = b;
    return d;
  }
  static Distribution Normal(double m, double s) {
    Distribution d;
    d.kind = Kind::kNormal;
    d.mean = m;
    d.sigma = s;
    return d;
  }

  // One draw. Consumes exactly kRawDraws outputs of `rng` whatever the kind and component (one
  // for the mixture component, one for a uniform, two for a normal by Box-Muller), so that
  // changing one distribution of a config never shifts the draws of the others. Portable: a
  // uniform in [0, 1) is the top 53 bits of one output, a normal comes from two such uniforms
  // (no std::*_distribution, whose results are implementation-defined).
  double Draw(std::mt19937_64& rng) const;
  static constexpr int kRawDraws = 4;

  // The smallest and largest value a draw can take (for range checks against physics).
  double Lowest() const;
  double Highest() const;

  // Same kind and parameters (a round trip through TOML keeps them exactly).
  bool operator==(const Distribution&) const = default;

  // In words, e.g. "U(0.018, 0.04)", "N(0, 0.002)", "N(0, 0.002) in [-0.005, 0.005]" (clipped),
  // "0.3", "70% 0 + 30% U(0.02, 0.04)".
  std::string ToString() const;
};

// The shortest text that reads back as exactly `v`: fixed notation for magnitudes in
// [1e-4, 1e16) and 0 ("0.018", "0.0002", "2"), scientific outside ("1e-05"); "nan", "inf",
// "-inf". The numbers of ToString and of config messages.
std::string ExactNumber(double v);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_DISTRIBUTION_H_
