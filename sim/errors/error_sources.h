// The ARM's error sources, sampled from a seed: servo error and potentiometer error.
#ifndef MEND_SIM_ERRORS_ERROR_SOURCES_H_
#define MEND_SIM_ERRORS_ERROR_SOURCES_H_

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <random>

#include "sim/physics/robot_index.h"

namespace mend::sim {

// Potentiometer channels: the six arm joints and the two fingers.
inline constexpr int kPotChannels = kServoCount - 2;

struct ErrorConfig {
  // Servo error: with this probability per MOVETO, the executed trajectory ends offset from
  // the commanded end by a per-joint normal offset of the given standard deviation (rad; the
  // boom in m). The ARM does not know of it.
  double servo_probability = 0.0;
  std::array<double, kArm> servo_sigma{0.01, 0.01, 0.01, 0.02, 0.02, 0.02};
  // Potentiometer error: a per-joint reading offset, normal with these standard deviations,
  // drawn once per trial.
  std::array<double, kPotChannels> pot_sigma{};
};

// One trial's draws. The same config and seed give the same offsets, move after move.
class ErrorSources {
 public:
  ErrorSources() : ErrorSources(ErrorConfig{}, 0) {}
  ErrorSources(const ErrorConfig& config, uint64_t seed);

  // Reading offsets added to the true joint positions (fixed for the trial).
  const std::array<double, kPotChannels>& pot_offsets() const { return pot_offsets_; }
  void set_pot_offsets(const std::array<double, kPotChannels>& offsets) { pot_offsets_ = offsets; }

  // The servo error of the next MOVETO: an injected one if set, else a fresh draw.
  std::array<double, kArm> NextServoError();

  // Makes the next MOVETO end offset by exactly `offset` (tests and scenarios).
  void InjectServoError(const std::array<double, kArm>& offset) { injected_ = offset; }

  // Makes MOVETO number `move` of the trial (0 = the first) end offset by exactly `offset`,
  // instead of its random draw (scenarios: the injected error dominates the seed's).
  void InjectServoErrorAtMove(int move, const std::array<double, kArm>& offset) {
    injected_at_[move] = offset;
  }

  // How many MOVETOs have drawn their servo error so far.
  int moves() const { return moves_; }

 private:
  std::array<double, kArm> DrawServoError();

  ErrorConfig config_;
  std::mt19937_64 rng_;
  std::array<double, kPotChannels> pot_offsets_{};
  std::optional<std::array<double, kArm>> injected_;
  std::map<int, std::array<double, kArm>> injected_at_;
  int moves_ = 0;
};

}  // namespace mend::sim

#endif  // MEND_SIM_ERRORS_ERROR_SOURCES_H_
