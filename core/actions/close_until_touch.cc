// CLOSE-UNTIL-TOUCH(object) (thesis 3.4.1 2b): close the fingers, stopping at the first touch;
// afterwards ABSTRACT-LOCATION says only that the hand touches the object.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class CloseUntilTouch : public ActionRoutines {
 public:
  explicit CloseUntilTouch(const ActionTuning& tuning)
      : ActionRoutines("CLOSE-UNTIL-TOUCH", {ParamKind::kObject}, tuning) {}

  Interpretation Interpret(const ActionCall& /*call*/, const WorldModel& /*world*/) const override {
    return {{Primitive::CloseUntilTouch()}, std::nullopt};
  }

  // FINISH-UP: a touch makes the object TOUCHING-HAND; none is a failed postcondition.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    const std::string& object = Arg(call, 0);
    if (!TouchActive(world->hand(), tuning())) {
      return FinishUpResult::Failed("TOUCHING-HAND(" + object + ")",
                                    "the fingers closed without a touch");
    }
    world->SetAbstractLocation(object, AbstractLocation::TouchingHand());
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE: closing without a touch means the object was not between the fingers.
  FraResult Fra(const AnalysisInput& input) const override {
    return FraVerdict({Reason(FailureKind::kPrecondition, "WITHIN-GRASP", {Arg(input.call, 0)})},
                      {}, "the fingers closed without a touch");
  }

 protected:
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "WITHIN-GRASP")
      return JudgeWithinGrasp(world, Arg(call, 0), tuning());
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeCloseUntilTouch(const ActionTuning& tuning) {
  return std::make_unique<CloseUntilTouch>(tuning);
}

}  // namespace mend::core
