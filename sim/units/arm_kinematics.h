// Forward and inverse kinematics of the arm, computed on the nominal model (the ARM's belief).
#ifndef MEND_SIM_UNITS_ARM_KINEMATICS_H_
#define MEND_SIM_UNITS_ARM_KINEMATICS_H_

#include <array>
#include <string>

#include "core/operative/hand_frame.h"
#include "sim/physics/data_pool.h"
#include "sim/physics/robot_index.h"

namespace mend::sim {

using ArmJoints = std::array<double, kArm>;

struct IkResult {
  bool reached = false;
  ArmJoints joints{};
  double position_error = 0;     // m, at the best configuration found
  double orientation_error = 0;  // rad
  std::string reason;            // why not reached, for the completion detail
};

struct IkOptions {
  double position_tolerance = 1e-4;     // m
  double orientation_tolerance = 1e-3;  // rad
  double damping = 0.05;                // lambda of damped least squares
  int max_iterations = 300;
};

// Owns a scratch mjData (from the thread's pool); the model it is given must outlive it. One
// per thread.
class ArmKinematics {
 public:
  ArmKinematics(const mjModel* model, const RobotIndex& index);
  ArmKinematics(const ArmKinematics&) = delete;
  ArmKinematics& operator=(const ArmKinematics&) = delete;

  // The frame of grasp_site for the arm joints `q` (approach = site x, sliding = site y).
  core::HandFrame Forward(const ArmJoints& q);

  // Joint angles that put grasp_site at `target`, by damped least squares on mj_jacSite,
  // restarted from a few seeds (`seed` first). Respects the joint ranges. A target out of the
  // workspace comes back with reached == false and a reason.
  IkResult Inverse(const core::HandFrame& target, const ArmJoints& seed,
                   const IkOptions& options = {});

 private:
  IkResult Solve(const core::HandFrame& target, ArmJoints q, const IkOptions& options);
  void SetJoints(const ArmJoints& q);

  const mjModel* model_;
  RobotIndex index_;
  PooledData data_;
};

// Position and orientation distance between two hand frames (m, rad).
double PositionDistance(const core::HandFrame& a, const core::HandFrame& b);
double OrientationDistance(const core::HandFrame& a, const core::HandFrame& b);

}  // namespace mend::sim

#endif  // MEND_SIM_UNITS_ARM_KINEMATICS_H_
