#include "sim/physics/servo.h"

#include <mujoco/mujoco.h>

#include <cmath>

namespace mend::sim {

void ApplyServo(const mjModel* model, const RobotIndex& index, const ServoSetPoints& set_points,
                mjData* data) {
  for (int i = 0; i < kServoCount; ++i) {
    int actuator = index.actuator[i];
    int dof = index.dof[i];
    double kp = model->actuator_gainprm[actuator * mjNGAIN];
    double feedforward = data->qfrc_bias[dof] + model->dof_damping[dof] * set_points.velocity[i];
    const double joint_target = set_points.position[i] - set_points.pot_offset[i];
    data->ctrl[actuator] = joint_target + feedforward / kp;
  }
}

bool AtForceLimit(const mjModel* model, const RobotIndex& index, const mjData* data, int servo,
                  double fraction) {
  int actuator = index.actuator[servo];
  if (!model->actuator_forcelimited[actuator]) return false;
  double force = data->actuator_force[actuator];
  double low = model->actuator_forcerange[2 * actuator];
  double high = model->actuator_forcerange[2 * actuator + 1];
  return force >= fraction * high || force <= fraction * low;
}

}  // namespace mend::sim
