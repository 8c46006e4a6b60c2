// Pictures of an outcome for a person: the scene from the overview camera and a close-up of
// the hand and the rock from beside them (the overview shows the rock a few pixels wide).
#ifndef MEND_TOOLS_CAMPAIGN_PICTURES_OUTCOME_PICTURES_H_
#define MEND_TOOLS_CAMPAIGN_PICTURES_OUTCOME_PICTURES_H_

#include <memory>

#include "render/camera_renderer.h"
#include "sim/physics/world.h"

namespace mend::campaign {

struct OutcomePictures {
  render::CameraImage overview;
  render::CameraImage closeup;
};

// Renders both views of `world` now (with shadows), on this thread's GL context.
class OutcomeCamera {
 public:
  explicit OutcomeCamera(const sim::World& world);
  OutcomePictures Take(sim::World* world, int width = 640, int height = 480);

 private:
  std::unique_ptr<render::CameraRenderer> renderer_;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_PICTURES_OUTCOME_PICTURES_H_
