// Pictures of an outcome for a person: the scene from the overview camera and a close-up of
// the hand and the rock from beside them (the overview shows the rock a few pixels wide).
#ifndef MEND_TOOLS_CAMPAIGN_PICTURES_OUTCOME_PICTURES_H_
#define MEND_TOOLS_CAMPAIGN_PICTURES_OUTCOME_PICTURES_H_

#include <memory>

#include "core/exec/trace_event.h"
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

// An observer that renders the pictures when a replayed trial's failure at `node` is recorded
// (give it the world from the trial's step hook).
class SnapshotAtFailure : public core::ExecutiveObserver {
 public:
  explicit SnapshotAtFailure(int node) : node_(node) {}
  void SetWorld(sim::World* world) { world_ = world; }
  void OnEvent(const core::TraceEvent& event) override {
    if (event.kind != core::EventKind::kFailure || event.node != node_ || taken_ || !world_) return;
    OutcomeCamera camera(*world_);
    pictures_ = camera.Take(world_);
    taken_ = true;
  }
  bool taken() const { return taken_; }
  const OutcomePictures& pictures() const { return pictures_; }

 private:
  int node_;
  sim::World* world_ = nullptr;
  bool taken_ = false;
  OutcomePictures pictures_;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_PICTURES_OUTCOME_PICTURES_H_
