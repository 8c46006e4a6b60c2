#include "render/camera_model.h"

#include <mujoco/mujoco.h>

#include <cmath>

namespace mend::render {

using core::operator+;
using core::operator-;
using core::operator*;

CameraPose CameraPoseOf(const mjData* data, int camera) {
  CameraPose pose;
  for (int i = 0; i < 3; ++i) pose.position[i] = data->cam_xpos[3 * camera + i];
  for (int i = 0; i < 9; ++i) pose.xmat[i] = data->cam_xmat[9 * camera + i];
  return pose;
}

PinholeCamera CameraFromModel(const mjModel* model, const mjData* data, int camera, int width,
                              int height) {
  PinholeCamera result;
  result.width = width;
  result.height = height;
  const double fovy = model->cam_fovy[camera] * M_PI / 180.0;
  result.fy = (height / 2.0) / std::tan(fovy / 2.0);
  result.fx = result.fy;
  result.cx = (width - 1) / 2.0;
  result.cy = (height - 1) / 2.0;
  result.pose = CameraPoseOf(data, camera);
  return result;
}

core::Vec3 ToCameraFrame(const CameraPose& pose, const core::Vec3& point) {
  const core::Vec3 d = point - pose.position;
  const auto& r = pose.xmat;
  // MuJoCo camera axes are the columns of xmat; OpenCV's are (x, -y, -z)
  const double x = d[0] * r[0] + d[1] * r[3] + d[2] * r[6];
  const double y = d[0] * r[1] + d[1] * r[4] + d[2] * r[7];
  const double z = d[0] * r[2] + d[1] * r[5] + d[2] * r[8];
  return {x, -y, -z};
}

core::Vec3 BackProject(const PinholeCamera& camera, double u, double v, double depth) {
  const double x = (u - camera.cx) / camera.fx * depth;
  const double y = (v - camera.cy) / camera.fy * depth;
  // OpenCV (x, y, z) = MuJoCo camera (x, -y, -z): world = pos + R * (x, -y, -depth)
  const auto& r = camera.pose.xmat;
  const core::Vec3 c{x, -y, -depth};
  core::Vec3 world = camera.pose.position;
  for (int i = 0; i < 3; ++i)
    world[i] += r[3 * i] * c[0] + r[3 * i + 1] * c[1] + r[3 * i + 2] * c[2];
  return world;
}

std::optional<std::array<double, 2>> Project(const PinholeCamera& camera, const core::Vec3& point) {
  const core::Vec3 c = ToCameraFrame(camera.pose, point);
  if (c[2] <= 1e-9) return std::nullopt;
  return std::array<double, 2>{camera.cx + camera.fx * c[0] / c[2],
                               camera.cy + camera.fy * c[1] / c[2]};
}

CameraPose LookAt(const core::Vec3& eye, const core::Vec3& target) {
  using core::operator*;
  using core::operator-;
  const core::Vec3 forward = (1.0 / core::Norm(target - eye)) * (target - eye);
  const core::Vec3 z = -1.0 * forward;
  const core::Vec3 side = core::Cross(core::Vec3{0, 0, 1}, z);
  const core::Vec3 x = (1.0 / core::Norm(side)) * side;
  const core::Vec3 y = core::Cross(z, x);
  CameraPose pose;
  pose.position = eye;
  // xmat is row-major with the camera's axes as its columns
  pose.xmat = {x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]};
  return pose;
}

}  // namespace mend::render
