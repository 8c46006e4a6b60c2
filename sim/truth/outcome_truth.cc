#include "sim/truth/outcome_truth.h"

#include <mujoco/mujoco.h>

namespace mend::sim {

WorldReady OutcomeTruth::Ready() {
  return [this](World* world, ErrorSources*) {
    world_ = world;
    if (mj_name2id(world->model(), mjOBJ_BODY, rock_body_.c_str()) < 0) return;
    start_ = CaptureRock(*world, rock_body_);
    before_grasp_ = start_;
  };
}

void OutcomeTruth::OnEvent(const core::TraceEvent& event) {
  if (world_ == nullptr || event.kind != core::EventKind::kPrimitiveSent) return;
  if (event.text.rfind("(ARM GRASP", 0) != 0) return;
  if (mj_name2id(world_->model(), mjOBJ_BODY, rock_body_.c_str()) < 0) return;
  before_grasp_ = CaptureRock(*world_, rock_body_);
}

namespace {

// Whether any robot geom touches body `obstacle` (not the ground, not the rock).
bool RobotTouches(const World& world, int obstacle, int rock) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  for (int i = 0; i < d->ncon; ++i) {
    const int a = m->geom_bodyid[d->contact[i].geom1];
    const int b = m->geom_bodyid[d->contact[i].geom2];
    const int other = a == obstacle ? b : b == obstacle ? a : -1;
    if (other > 0 && other != rock) return true;
  }
  return false;
}

}  // namespace

core::RecoveryDecision OutcomeTruth::Recover(core::RecoveryContext& context) {
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  if (node != nullptr && world_ != nullptr) {
    FailureFacts facts{context.failed_node, node->call.action, false};
    const int obstacle = mj_name2id(world_->model(), mjOBJ_BODY, "obstacle1");
    const int rock = mj_name2id(world_->model(), mjOBJ_BODY, rock_body_.c_str());
    if (obstacle >= 0) facts.touches_obstacle = RobotTouches(*world_, obstacle, rock);
    facts_.push_back(facts);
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
