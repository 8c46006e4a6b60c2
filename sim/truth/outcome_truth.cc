#include "sim/truth/outcome_truth.h"

#include <mujoco/mujoco.h>

namespace mend::sim {

WorldReady OutcomeTruth::Ready() {
  return [this](World* world, ErrorSources*, const ActionServoInjector* injector,
                const CameraCalibrationError* camera_error) {
    world_ = world;
    injector_ = injector;
    witness_.Start(world, rock_body_, object_, camera_error);
    if (mj_name2id(world->model(), mjOBJ_BODY, rock_body_.c_str()) < 0) return;
    start_ = CaptureRock(*world, rock_body_);
    before_grasp_ = start_;
  };
}

void OutcomeTruth::OnEvent(const core::TraceEvent& event) {
  witness_.OnEvent(event);
  if (world_ == nullptr || event.kind != core::EventKind::kPrimitiveSent) return;
  if (event.text.rfind("(ARM GRASP", 0) != 0) return;
  if (mj_name2id(world_->model(), mjOBJ_BODY, rock_body_.c_str()) < 0) return;
  before_grasp_ = CaptureRock(*world_, rock_body_);
}

core::RecoveryDecision OutcomeTruth::Recover(core::RecoveryContext& context) {
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  if (node != nullptr && world_ != nullptr) {
    FailureFacts facts{context.failed_node, node->call.action, false, {}, std::nullopt};
    facts.witnessed = witness_.AtFailure(context.failed_node);
    facts.touches_obstacle = witness_.TouchesObstacleNow();
    if (const core::ObjectDescriptor* object = context.world.FindObject(object_)) {
      facts.estimate = *object;
    }
    facts_.push_back(std::move(facts));
  }
  const bool known =
      world_ != nullptr && mj_name2id(world_->model(), mjOBJ_BODY, rock_body_.c_str()) >= 0;
  if (node != nullptr && known) {
    // the labels come before recovery acts: information gathering changes the world
    if (node->call.action == "MOVE-HAND-TO-GRASP") {
      outcomes_.push_back({context.failed_node, node->call.action,
                           LabelMoveHandToGrasp(*world_, start_, rock_body_)});
    } else if (node->call.action == "GRASP") {
      outcomes_.push_back({context.failed_node, node->call.action,
                           LabelGraspSlideOut(*world_, before_grasp_, rock_body_)});
    }
  }
  return inner_.Recover(context);
}

const TrueOutcome* FindTrueOutcome(const std::vector<TrueOutcome>& outcomes, int node) {
  for (const TrueOutcome& outcome : outcomes) {
    if (outcome.node == node) return &outcome;
  }
  return nullptr;
}

}  // namespace mend::sim
