// How much of a rock the robot's own body hides from a camera (scoring only: MEND never sees
// it). Rays from the camera to points spread through the rock: a point whose ray meets a
// visible geom of the robot (the arm, the boom, the hand) before the rock is hidden. The head
// that carries the camera is passed through, not counted.
#ifndef MEND_SIM_TRUTH_ROCK_VISIBILITY_H_
#define MEND_SIM_TRUTH_ROCK_VISIBILITY_H_

#include "core/operative/vec3.h"
#include "sim/physics/world.h"
#include "sim/truth/ground_truth.h"

namespace mend::sim {

// The fraction (0-1) of the 27 points of a 3 x 3 x 3 grid through `rock` (at 0, +-80% of its
// half-extents along its axes) whose ray from `camera` meets a geom of the robot first: of the
// body tree that holds camera `camera_id`, except the camera's own body and its parent (the
// head's tilt and pan links). Geoms of groups 0-2, which the renders draw, are counted.
double HiddenByRobot(const World& world, const GeomShape& rock, int rock_geom,
                     const core::Vec3& camera, int camera_id);

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_ROCK_VISIBILITY_H_
