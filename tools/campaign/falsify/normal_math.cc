#include "tools/campaign/falsify/normal_math.h"

#include <cmath>

namespace mend::campaign {

double NormalCdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

double NormalLogDensity(double z) {
  return -0.5 * z * z - 0.5 * std::log(2 * M_PI);
}

double UnitUniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double StandardNormal(std::mt19937_64& rng) {
  const double u1 = UnitUniform(rng);
  const double u2 = UnitUniform(rng);
  return std::sqrt(-2 * std::log(1 - u1)) * std::cos(2 * M_PI * u2);
}

}  // namespace mend::campaign
