#include "sim/physics/robot_geometry.h"

#include <mujoco/mujoco.h>

namespace mend::sim {

core::ActionTuning WithRobotGeometry(const World& world, core::ActionTuning tuning) {
  const mjData* data = world.data();
  const double* left = data->cam_xpos + 3 * world.index().eye_left;
  const double* right = data->cam_xpos + 3 * world.index().eye_right;
  const double* waist = data->xanchor + 3 * world.index().joint[0];
  for (int i = 0; i < 3; ++i) {
    tuning.eye_position[i] = 0.5 * (left[i] + right[i]);
    tuning.waist_position[i] = waist[i];
  }
  return tuning;
}

}  // namespace mend::sim
