#include "sim/errors/rock_placement.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <random>

#include "render/camera_model.h"
#include "sim/errors/random_stream.h"

namespace mend::sim {
namespace {

// The eight corners of the box of geom `geom` resting at `pose`.
std::array<core::Vec3, 8> Corners(const World& world, int geom, const RockPose& pose) {
  const double* size = world.model()->geom_size + 3 * geom;
  std::array<core::Vec3, 8> corners;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (int k = 0; k < 8; ++k) {
    const double a = (k & 1 ? 1 : -1) * size[0], b = (k & 2 ? 1 : -1) * size[1];
    const double z = (k & 4 ? 2 : 0) * size[2];
    corners[k] = {pose.x + c * a - s * b, pose.y + s * a + c * b, z};
  }
  return corners;
}

bool InView(const World& world, const std::array<core::Vec3, 8>& corners) {
  constexpr int kWidth = 320, kHeight = 240, kMargin = 10;
  for (int camera : {world.index().eye_left, world.index().eye_right}) {
    const render::PinholeCamera pinhole =
        render::CameraFromModel(world.model(), world.data(), camera, kWidth, kHeight);
    for (const core::Vec3& corner : corners) {
      auto pixel = render::Project(pinhole, corner);
      if (!pixel || (*pixel)[0] < kMargin || (*pixel)[0] > kWidth - kMargin ||
          (*pixel)[1] < kMargin || (*pixel)[1] > kHeight - kMargin) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

RockPose SampleVisibleRockPose(const World& world, int body, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int geom = world.model()->body_geomadr[body];
  RockPose pose;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    pose = {UniformReal(rng, 0.40, 0.72), UniformReal(rng, -0.35, 0.25), UniformReal(rng, 0, M_PI)};
    const double reach = std::hypot(pose.x, pose.y);
    if (reach < 0.42 || reach > 0.70) continue;
    if (InView(world, Corners(world, geom, pose))) return pose;
  }
  return RockPose{};
}

bool PlaceRock(World* world, int body, const RockPose& pose, double settle_s) {
  const mjModel* m = world->model();
  mjData* d = world->data();
  const int joint = m->body_jntadr[body];
  const int geom = m->body_geomadr[body];
  double* q = d->qpos + m->jnt_qposadr[joint];
  q[0] = pose.x;
  q[1] = pose.y;
  q[2] = m->geom_size[3 * geom + 2] + 0.0005;
  q[3] = std::cos(pose.yaw / 2);
  q[4] = 0;
  q[5] = 0;
  q[6] = std::sin(pose.yaw / 2);
  for (int i = 0; i < 6; ++i) d->qvel[m->jnt_dofadr[joint] + i] = 0;
  mj_forward(m, d);
  return world->StepFor(settle_s);
}

}  // namespace mend::sim
