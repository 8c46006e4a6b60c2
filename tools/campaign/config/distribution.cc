#include "tools/campaign/config/distribution.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace mend::campaign {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kNoClip = 1e300;

// A uniform in [0, 1) from the top 53 bits of one raw output: every double it yields is a
// multiple of 2^-53, the same on every machine.
double UnitUniform(uint64_t raw) {
  return static_cast<double>(raw >> 11) * 0x1.0p-53;
}

// A standard normal by Box-Muller from two unit uniforms; 1 - u1 lies in (0, 1], so the log is
// finite.
double StandardNormal(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(kTwoPi * u2);
}

// A draw of a component (not a mixture) from its uniform and its standard normal.
double DrawSimple(const Distribution& d, double uniform, double normal) {
  switch (d.kind) {
    case Distribution::Kind::kFixed:
      return d.value;
    case Distribution::Kind::kUniform:
      return d.min + (d.max - d.min) * uniform;
    case Distribution::Kind::kNormal:
      return std::clamp(d.mean + d.sigma * normal, d.lo, d.hi);
    case Distribution::Kind::kMixture:
      break;
  }
  return 0;  // a nested mixture: rejected by the parser
}

bool Clipped(const Distribution& d) {
  return d.lo > -kNoClip || d.hi < kNoClip;
}

}  // namespace

std::string ExactNumber(double v) {
  const double magnitude = std::fabs(v);
  const bool fixed = magnitude == 0 || (magnitude >= 1e-4 && magnitude < 1e16);
  std::array<char, 400> buffer;  // a fixed 1e16 needs 17 characters, a subnormal 25
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), v,
                    fixed ? std::chars_format::fixed : std::chars_format::scientific);
  return std::string(buffer.data(), result.ptr);
}

double Distribution::Draw(std::mt19937_64& rng) const {
  // always the same four raw outputs, in this order, whatever the kind
  std::array<uint64_t, kRawDraws> raw;
  for (uint64_t& r : raw) r = rng();
  const double component = UnitUniform(raw[0]);
  const double uniform = UnitUniform(raw[1]);
  const double normal = StandardNormal(UnitUniform(raw[2]), UnitUniform(raw[3]));
  if (kind != Kind::kMixture) return DrawSimple(*this, uniform, normal);
  if (components.empty()) return 0;
  double cumulative = 0;
  for (std::size_t i = 0; i + 1 < components.size(); ++i) {
    cumulative += weights[i];
    if (component < cumulative) return DrawSimple(components[i], uniform, normal);
  }
  return DrawSimple(components.back(), uniform, normal);  // the rest of [0, 1)
}

double Distribution::Lowest() const {
  switch (kind) {
    case Kind::kFixed:
      return value;
    case Kind::kUniform:
      return min;
    case Kind::kNormal:
      return sigma > 0 ? lo : std::clamp(mean, lo, hi);
    case Kind::kMixture:
      break;
  }
  double lowest = HUGE_VAL;
  for (const Distribution& c : components) lowest = std::min(lowest, c.Lowest());
  return lowest;
}

double Distribution::Highest() const {
  switch (kind) {
    case Kind::kFixed:
      return value;
    case Kind::kUniform:
      return max;
    case Kind::kNormal:
      return sigma > 0 ? hi : std::clamp(mean, lo, hi);
    case Kind::kMixture:
      break;
  }
  double highest = -HUGE_VAL;
  for (const Distribution& c : components) highest = std::max(highest, c.Highest());
  return highest;
}

std::string Distribution::ToString() const {
  switch (kind) {
    case Kind::kFixed:
      return ExactNumber(value);
    case Kind::kUniform:
      return "U(" + ExactNumber(min) + ", " + ExactNumber(max) + ")";
    case Kind::kNormal: {
      std::string text = "N(" + ExactNumber(mean) + ", " + ExactNumber(sigma) + ")";
      if (Clipped(*this)) text += " in [" + ExactNumber(lo) + ", " + ExactNumber(hi) + "]";
      return text;
    }
    case Kind::kMixture:
      break;
  }
  std::string text;
  for (std::size_t i = 0; i < components.size(); ++i) {
    char percent[32];
    std::snprintf(percent, sizeof percent, "%.4g%% ", 100 * weights[i]);
    text += (i > 0 ? " + " : "") + std::string(percent) + components[i].ToString();
  }
  return text;
}

}  // namespace mend::campaign
