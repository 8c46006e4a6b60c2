#include "tools/campaign/falsify/search.h"

#include <cmath>
#include <stdexcept>

#include "sim/errors/random_stream.h"
#include "tools/campaign/falsify/ams_search.h"
#include "tools/campaign/falsify/ce_search.h"

namespace mend::campaign {

const std::vector<std::string>& SearchMethods() {
  static const std::vector<std::string> methods = {"mc", "ce", "ams"};
  return methods;
}

std::unique_ptr<Search> MakeSearch(const LatentSpace& space, const SearchOptions& options) {
  if (options.method == "mc") return std::make_unique<CeSearch>(space, options, false);
  if (options.method == "ce") return std::make_unique<CeSearch>(space, options, true);
  if (options.method == "ams") return std::make_unique<AmsSearch>(space, options);
  throw std::invalid_argument("unknown search method '" + options.method + "'");
}

std::mt19937_64 SearchStream(uint64_t seed, uint64_t purpose) {
  return std::mt19937_64(sim::TrialSeed(sim::TrialSeed(seed, 0x66616c7369667921ull), purpose));
}

ProbabilityEstimate WilsonEstimate(int k, int n) {
  ProbabilityEstimate e;
  if (n <= 0) return e;
  constexpr double z = 1.959963984540054;
  const double p = double(k) / n;
  const double denominator = 1 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / denominator;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / denominator;
  e.p = p;
  e.lo = k == 0 ? 0.0 : std::max(0.0, centre - half);
  e.hi = std::min(1.0, centre + half);
  e.how = "the fraction of counterexamples among the nominal draws, with a Wilson interval";
  return e;
}

}  // namespace mend::campaign
