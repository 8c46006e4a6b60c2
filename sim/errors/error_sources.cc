#include "sim/errors/error_sources.h"

namespace mend::sim {

ErrorSources::ErrorSources(const ErrorConfig& config, uint64_t seed) : config_(config), rng_(seed) {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < kPotChannels; ++i) pot_offsets_[i] = config_.pot_sigma[i] * normal(rng_);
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
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  // draw the same numbers whether or not the error happens, so later moves do not depend on it
  bool happens = uniform(rng_) < config_.servo_probability;
  for (int i = 0; i < kArm; ++i) {
    double draw = normal(rng_);
    if (happens) offset[i] = config_.servo_sigma[i] * draw;
  }
  return offset;
}

}  // namespace mend::sim
