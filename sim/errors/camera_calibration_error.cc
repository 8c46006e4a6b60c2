#include "sim/errors/camera_calibration_error.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <random>

#include "sim/errors/random_stream.h"

namespace mend::sim {

CalibrationErrorConfig ScaledCalibrationError(double sigma_m) {
  CalibrationErrorConfig config;
  config.position_sigma = sigma_m;
  config.angle_sigma = sigma_m / 0.01 * M_PI / 180.0;
  return config;
}

CameraCalibrationError::CameraCalibrationError(const CalibrationErrorConfig& config,
                                               uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (double& r : rotation_) r = config.angle_sigma * StandardNormal(rng);
  for (double& t : offset_) t = config.position_sigma * StandardNormal(rng);
}

CameraCalibrationError CameraCalibrationError::Fixed(const core::Vec3& rotation,
                                                     const core::Vec3& offset) {
  CameraCalibrationError error;
  error.rotation_ = rotation;
  error.offset_ = offset;
  return error;
}

bool CameraCalibrationError::none() const {
  return rotation_ == core::Vec3{0, 0, 0} && offset_ == core::Vec3{0, 0, 0};
}

std::array<render::CameraPose, 2> CameraCalibrationError::TruePoses(const mjData* data, int left,
                                                                    int right) const {
  std::array<render::CameraPose, 2> poses = {render::CameraPoseOf(data, left),
                                             render::CameraPoseOf(data, right)};
  double centre[3], rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int i = 0; i < 3; ++i) centre[i] = 0.5 * (poses[0].position[i] + poses[1].position[i]);
  const double angle = core::Norm(rotation_);
  if (angle > 0) {
    double axis[3] = {rotation_[0] / angle, rotation_[1] / angle, rotation_[2] / angle};
    double quat[4];
    mju_axisAngle2Quat(quat, axis, angle);
    mju_quat2Mat(rotation, quat);
  }
  for (render::CameraPose& pose : poses) {
    double from_centre[3], moved[3], xmat[9];
    for (int i = 0; i < 3; ++i) from_centre[i] = pose.position[i] - centre[i];
    mju_mulMatVec(moved, rotation, from_centre, 3, 3);
    for (int i = 0; i < 3; ++i) pose.position[i] = centre[i] + moved[i] + offset_[i];
    mju_mulMatMat(xmat, rotation, pose.xmat.data(), 3, 3, 3);
    for (int i = 0; i < 9; ++i) pose.xmat[i] = xmat[i];
  }
  return poses;
}

}  // namespace mend::sim
