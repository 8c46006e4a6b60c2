#include "tools/campaign/pictures/outcome_pictures.h"

#include <mujoco/mujoco.h>

#include "render/camera_model.h"
#include "render/gl_context.h"

namespace mend::campaign {

OutcomeCamera::OutcomeCamera(const sim::World& world) {
  render::EnsureThreadGlContext();
  renderer_ = std::make_unique<render::CameraRenderer>(
      world.model(), render::RenderOptions{.shadows = true, .multisamples = -1});
}

OutcomePictures OutcomeCamera::Take(sim::World* world, int width, int height) {
  using core::operator*;
  world->Forward();
  OutcomePictures pictures;
  const int overview = world->index().overview;
  pictures.overview = renderer_->Render(world->data(), overview, width, height);
  // the close-up: 35 cm from the grasp point, from the overview's side and above it
  const double* g = world->data()->site_xpos + 3 * world->index().grasp_site;
  const core::Vec3 target{g[0], g[1], g[2] - 0.03};
  const double* o = world->data()->cam_xpos + 3 * overview;
  core::Vec3 away{o[0] - g[0], o[1] - g[1], 0};
  away = (1.0 / core::Norm(away)) * away;
  const core::Vec3 eye{g[0] + 0.28 * away[0], g[1] + 0.28 * away[1], g[2] + 0.2};
  const render::CameraPose pose = render::LookAt(eye, target);
  pictures.closeup = renderer_->Render(world->data(), overview, width, height, &pose);
  return pictures;
}

}  // namespace mend::campaign
