// The true outcome of each failure a trial's recovery handles, for scoring only (MEND never
// sees it): wraps the trial's RecoveryHandler and, as each failure reaches it, labels the
// world with the outcome labeller (sim/truth/outcome_labeller.h) — MOVE-HAND-TO-GRASP failures by
// Fig 5.2, GRASP failures by the SLIDE-OUT cases of Fig 5.9 — then hands over unchanged.
#ifndef MEND_SIM_TRUTH_OUTCOME_TRUTH_H_
#define MEND_SIM_TRUTH_OUTCOME_TRUTH_H_

#include <optional>
#include <string>
#include <vector>

#include "core/exec/recovery_handler.h"
#include "core/exec/trace_event.h"
#include "core/world/descriptors.h"
#include "sim/episodes/trial.h"
#include "sim/truth/failure_witness.h"
#include "sim/truth/outcome_labeller.h"

namespace mend::sim {

// What really happened at one failure.
struct TrueOutcome {
  int node = -1;       // the failed node
  std::string action;  // its action, e.g. "MOVE-HAND-TO-GRASP"
  OutcomeLabel label;
};

// Physical facts at one failure that the true causes of a campaign record are derived from.
struct FailureFacts {
  int node = -1;
  std::string action;             // e.g. "APPROACH"
  bool touches_obstacle = false;  // the robot touches the boulder (body "obstacle1") now
  WitnessedFailure witnessed;     // what physics did up to the failure (failure_witness.h)
  // MEND's descriptor of the rock at the failure, when it has one: the estimate the failed
  // action used, to hold against witnessed.rock_at_last_look.
  std::optional<core::ObjectDescriptor> estimate;
};

class OutcomeTruth : public core::RecoveryHandler, public core::ExecutiveObserver {
 public:
  // Labels for `inner`'s failures of the first argument's rock body `rock_body`, which MEND
  // calls `object` (e.g. "rock1", "ROCK1").
  OutcomeTruth(core::RecoveryHandler& inner, std::string rock_body, std::string object = "")
      : inner_(inner), rock_body_(std::move(rock_body)), object_(std::move(object)) {}

  // For RunTrial's world_ready: remembers the world and the rock's starting pose.
  WorldReady Ready();

  std::vector<core::Step> AchievePrecondition(const core::PreconditionContext& context) override {
    return inner_.AchievePrecondition(context);
  }
  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

  // Captures the rock as each GRASP begins (the SLIDE-OUT labels compare with it).
  void OnEvent(const core::TraceEvent& event) override;

  // For RunTrial's step hook: lets the witness see every physics step.
  void OnStep() { witness_.OnStep(); }

  // The labels, one per labelled failure, in order.
  const std::vector<TrueOutcome>& outcomes() const { return outcomes_; }

  // The facts of every failure, in order.
  const std::vector<FailureFacts>& facts() const { return facts_; }

  // The action servo injections fired so far (none before Ready has run).
  std::vector<FiredInjection> fired() const {
    return injector_ == nullptr ? std::vector<FiredInjection>{} : injector_->fired();
  }

 private:
  core::RecoveryHandler& inner_;
  std::string rock_body_;
  std::string object_;
  const World* world_ = nullptr;
  const ActionServoInjector* injector_ = nullptr;
  FailureWitness witness_;
  RockBefore start_;
  RockBefore before_grasp_;
  std::vector<TrueOutcome> outcomes_;
  std::vector<FailureFacts> facts_;
};

// The label for node `node`, or null.
const TrueOutcome* FindTrueOutcome(const std::vector<TrueOutcome>& outcomes, int node);

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_OUTCOME_TRUTH_H_
