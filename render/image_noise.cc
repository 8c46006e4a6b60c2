#include "render/image_noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace mend::render {
namespace {

// For each 8-bit uniform draw i, the noise in whole levels: the level k whose probability
// interval under round(sigma * Z), Z standard normal, holds the quantile (i + 1/2) / 256.
// The rounded Gaussian to 1/256 in probability, its tails to 2.9 sigma (the rarest quantile
// drawn is 1/512).
std::vector<int16_t> QuantileTable(double sigma) {
  constexpr int kDraws = 1 << 8;
  std::vector<int16_t> table(kDraws);
  const int widest = static_cast<int>(std::ceil(6 * sigma)) + 1;
  // P(round(sigma Z) <= k) = Phi((k + 1/2) / sigma)
  auto below_or_at = [sigma](int k) {
    return 0.5 * std::erfc(-(k + 0.5) / sigma / std::sqrt(2.0));
  };
  int k = -widest;
  double cdf = below_or_at(k);
  for (int i = 0; i < kDraws; ++i) {
    const double quantile = (i + 0.5) / kDraws;
    while (quantile >= cdf && k < widest) cdf = below_or_at(++k);
    table[i] = static_cast<int16_t>(k);
  }
  return table;
}

// The table for `sigma`, made once per thread and sigma.
const std::vector<int16_t>& TableFor(double sigma) {
  thread_local double made_for = -1;
  thread_local std::vector<int16_t> table;
  if (sigma != made_for) {
    table = QuantileTable(sigma);
    made_for = sigma;
  }
  return table;
}

unsigned char Add(unsigned char value, int noise) {
  const int sum = value + noise;
  return static_cast<unsigned char>(sum < 0 ? 0 : (sum > 255 ? 255 : sum));
}

}  // namespace

void AddImageNoise(CameraImage* image, double sigma, uint64_t seed) {
  if (sigma <= 0) return;
  const std::vector<int16_t>& table = TableFor(sigma);
  std::mt19937_64 rng(seed);
  std::vector<unsigned char>& rgb = image->rgb;
  const size_t n = rgb.size();
  // eight samples from each 64-bit draw, a byte each (the generator is most of the cost)
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const uint64_t bits = rng();
    for (int k = 0; k < 8; ++k) rgb[i + k] = Add(rgb[i + k], table[(bits >> (8 * k)) & 0xFF]);
  }
  for (uint64_t bits = rng(); i < n; ++i, bits >>= 8) rgb[i] = Add(rgb[i], table[bits & 0xFF]);
}

}  // namespace mend::render
