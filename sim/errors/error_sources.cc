#include "sim/errors/error_sources.h"

#include <algorithm>
#include <cmath>

#include "sim/errors/random_stream.h"

namespace mend::sim {

ErrorSources::ErrorSources(const ErrorConfig& config, uint64_t seed)
    : config_(config), rng_(seed), touch_rng_(StreamSeed(seed, RandomStream::kTouchNoise)) {
  for (int i = 0; i < kPotChannels; ++i)
    pot_offsets_[i] = config_.pot_sigma[i] * StandardNormal(rng_);
}

std::array<double, kArm> ErrorSources::NextServoError() {
  const int move = moves_++;
  if (auto at = injected_at_.find(move); at != injected_at_.end()) {
    DrawServoError();  // keep the random stream aligned with an uninjected trial
    return at->second;
  }
  if (injected_) {
    std::array<double, kArm> offset = *injected_;
    injected_.reset();
    return offset;
  }
  return DrawServoError();
}

std::array<double, kArm> ErrorSources::DrawServoError() {
  std::array<double, kArm> offset{};
  // draw the same numbers whether or not the error happens, so later moves do not depend on it
  const double uniform = static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1)
  const bool happens = uniform < config_.servo_probability;
  for (int i = 0; i < kArm; ++i) {
    const double draw = StandardNormal(rng_);
    if (happens) offset[i] = config_.servo_sigma[i] * draw;
  }
  return offset;
}

}  // namespace mend::sim

namespace mend::sim {

double ErrorSources::PotReading(int channel, double joint) const {
  const double reading = joint + pot_offsets_[channel];
  const double step = config_.pot_resolution[channel];
  return step > 0 ? step * std::round(reading / step) : reading;
}

double ErrorSources::TouchReading(double force) {
  const double noise = StandardNormal(touch_rng_);
  return std::max(0.0, force + config_.touch_sigma * noise);
}

}  // namespace mend::sim
