#include "sim/units/arm_kinematics.h"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/physics/site_frame.h"

namespace mend::sim {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

Eigen::Vector3d ToEigen(const core::Vec3& v) {
  return {v[0], v[1], v[2]};
}

// Orientation error as a rotation vector (small-angle), from the frames' three axes.
Eigen::Vector3d OrientationError(const core::HandFrame& current, const core::HandFrame& target) {
  Eigen::Vector3d a = ToEigen(current.approach), s = ToEigen(current.sliding);
  Eigen::Vector3d ad = ToEigen(target.approach).normalized();
  Eigen::Vector3d sd = ToEigen(target.sliding);
  sd = (sd - sd.dot(ad) * ad).normalized();  // tolerate a sliding vector not quite orthogonal
  return 0.5 * (a.cross(ad) + s.cross(sd) + a.cross(s).cross(ad.cross(sd)));
}

}  // namespace

double PositionDistance(const core::HandFrame& a, const core::HandFrame& b) {
  return (ToEigen(a.position) - ToEigen(b.position)).norm();
}

double OrientationDistance(const core::HandFrame& a, const core::HandFrame& b) {
  // angle of the relative rotation R_a^T R_b, from its trace
  Eigen::Matrix3d ra, rb;
  ra.col(0) = ToEigen(a.approach).normalized();
  ra.col(1) = ToEigen(a.sliding).normalized();
  ra.col(2) = ra.col(0).cross(ra.col(1));
  rb.col(0) = ToEigen(b.approach).normalized();
  rb.col(1) = ToEigen(b.sliding).normalized();
  rb.col(2) = rb.col(0).cross(rb.col(1));
  double c = std::clamp(((ra.transpose() * rb).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

ArmKinematics::ArmKinematics(const mjModel* model, const RobotIndex& index)
    : model_(model), index_(index), data_(TakePooledData(model)) {
  ResetKinematicInputs(model, data_.get());  // only kinematics and Jacobians run on it
  for (int i = 0; i < kServoCount; ++i) {
    if (i >= kArm) data_->qpos[index_.qpos[i]] = 0;
  }
}

void ArmKinematics::SetJoints(const ArmJoints& q) {
  for (int i = 0; i < kArm; ++i) data_->qpos[index_.qpos[i]] = q[i];
  mj_kinematics(model_, data_.get());
  mj_comPos(model_, data_.get());
}

core::HandFrame ArmKinematics::Forward(const ArmJoints& q) {
  SetJoints(q);
  return SiteFrame(data_.get(), index_.grasp_site);
}

IkResult ArmKinematics::Solve(const core::HandFrame& target, ArmJoints q,
                              const IkOptions& options) {
  std::vector<double> jacp(3 * model_->nv), jacr(3 * model_->nv);
  IkResult result;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    core::HandFrame frame = Forward(q);
    Vec6 error;
    error.head<3>() = ToEigen(target.position) - ToEigen(frame.position);
    error.tail<3>() = OrientationError(frame, target);
    result.joints = q;
    result.position_error = error.head<3>().norm();
    result.orientation_error = error.tail<3>().norm();
    if (result.position_error < options.position_tolerance &&
        result.orientation_error < options.orientation_tolerance) {
      result.reached = true;
      return result;
    }
    mj_jacSite(model_, data_.get(), jacp.data(), jacr.data(), index_.grasp_site);
    Eigen::Matrix<double, 6, kArm> jacobian;
    for (int j = 0; j < kArm; ++j) {
      int dof = index_.dof[j];
      for (int r = 0; r < 3; ++r) {
        jacobian(r, j) = jacp[r * model_->nv + dof];
        jacobian(3 + r, j) = jacr[r * model_->nv + dof];
      }
    }
    const double lambda2 = options.damping * options.damping;
    Mat6 jjt = jacobian * jacobian.transpose() + lambda2 * Mat6::Identity();
    Eigen::Matrix<double, kArm, 1> dq = jacobian.transpose() * jjt.ldlt().solve(error);
    double largest = dq.cwiseAbs().maxCoeff();
    if (largest > 0.3) dq *= 0.3 / largest;  // keep steps in the linear regime
    for (int j = 0; j < kArm; ++j) {
      int joint = index_.joint[j];
      q[j] =
          std::clamp(q[j] + dq[j], model_->jnt_range[2 * joint], model_->jnt_range[2 * joint + 1]);
    }
  }
  return result;
}

IkResult ArmKinematics::Inverse(const core::HandFrame& target, const ArmJoints& seed,
                                const IkOptions& options) {
  // seeds: the caller's, then the home pose, then the waist turned toward the target
  std::vector<ArmJoints> seeds{seed};
  ArmJoints home;
  for (int i = 0; i < kArm; ++i) home[i] = index_.home_pose[i];
  seeds.push_back(home);
  ArmJoints toward = home;
  toward[0] = std::atan2(target.position[1], target.position[0]);
  for (double pitch : {0.6, 0.0, -0.6}) {
    toward[1] = pitch;
    toward[2] = 0.3;
    toward[4] = 0.9;
    seeds.push_back(toward);
  }
  IkResult best;
  best.position_error = INFINITY;
  for (const ArmJoints& start : seeds) {
    IkResult result = Solve(target, start, options);
    if (result.reached) return result;
    if (result.position_error + 0.1 * result.orientation_error <
        best.position_error + 0.1 * best.orientation_error) {
      best = result;
    }
  }
  best.reason = "no joint configuration within the joint ranges reaches the frame (closest: " +
                std::to_string(best.position_error * 1000.0).substr(0, 6) + " mm, " +
                std::to_string(best.orientation_error).substr(0, 5) + " rad)";
  return best;
}

}  // namespace mend::sim
