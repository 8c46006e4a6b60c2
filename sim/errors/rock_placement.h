// Placing a rock for a set-up (evaluation, outcome snapshots): a pose on the ground, and a
// random one that is reachable and in view of both head cameras. Set-up only: uses truth.
#ifndef MEND_SIM_ERRORS_ROCK_PLACEMENT_H_
#define MEND_SIM_ERRORS_ROCK_PLACEMENT_H_

#include <cstdint>

#include "sim/physics/world.h"

namespace mend::sim {

// A rock resting upright on the ground: centre (x, y), yaw about z (rad).
struct RockPose {
  double x = 0.6, y = 0, yaw = 0;
};

// A pose drawn from `seed`: within the arm's reach (0.42-0.70 m from the waist axis, in
// front of the vehicle) with every corner of the rock's box inside both head images (a
// margin of 10 pixels) at the current head pose.
RockPose SampleVisibleRockPose(const World& world, int body, uint64_t seed);

// Puts free body `body` at `pose`, resting on the ground (its box's half height above
// z = 0), at rest, and lets the scene settle for `settle_s`. False on a simulation fault.
bool PlaceRock(World* world, int body, const RockPose& pose, double settle_s = 0.3);

}  // namespace mend::sim

#endif  // MEND_SIM_ERRORS_ROCK_PLACEMENT_H_
