// What the robot knows of its own geometry, as MEND's a-priori knowledge (like the stations):
// where its stereo head and its arm's waist axis are, from the model at nominal calibration.
#ifndef MEND_SIM_PHYSICS_ROBOT_GEOMETRY_H_
#define MEND_SIM_PHYSICS_ROBOT_GEOMETRY_H_

#include "core/actions/action_tuning.h"
#include "sim/physics/world.h"

namespace mend::sim {

// `tuning` with eye_position (the midpoint of the stereo pair as the model places it, whatever
// calibration error the renders carry) and waist_position (the waist joint's anchor) from
// `world`'s current kinematics.
core::ActionTuning WithRobotGeometry(const World& world, core::ActionTuning tuning);

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_ROBOT_GEOMETRY_H_
