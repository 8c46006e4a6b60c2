// LOCATE-RELATIVE-TO-HAND(object) (thesis 3.4.2 2): with the hand brought near the object, the
// EYE measures the object relative to the hand, avoiding the hand-eye calibration error.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class LocateRelativeToHand : public ActionRoutines {
 public:
  explicit LocateRelativeToHand(const ActionTuning& tuning)
      : ActionRoutines("LOCATE-RELATIVE-TO-HAND", {ParamKind::kObject}, tuning) {}

  Interpretation Interpret(const ActionCall& call, const WorldModel& /*world*/) const override {
    return {{Primitive::LocateRelativeToHand(Arg(call, 0))}, std::nullopt};
  }

  // FINISH-UP: as LOCATE, the object's descriptor is updated.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& replies,
                          WorldModel* world) const override {
    return RecordLocateReply(call, replies, name(), world);
  }

  // FRA-ROUTINE: NOT-FOUND means the hand is not near the object: either it is not at the
  // approach point or that point came from a wrong LOCATION.
  FraResult Fra(const AnalysisInput& input) const override {
    const std::string& rock = Arg(input.call, 0);
    return FraVerdict({Reason(FailureKind::kPrecondition, "HAND-AT-APPROACH-POINT", {rock}),
                       Reason(FailureKind::kInformation, "LOCATION", {rock})},
                      {}, "the EYE did not find " + rock + " near the hand");
  }

 protected:
  // INITIATE: the hand must be at the approach point; the rough LOCATION must be known.
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "HAND-AT-APPROACH-POINT") {
      return JudgeHandAtApproachPoint(world, Arg(call, 0), tuning());
    }
    if (condition.what.name == "LOCATION") return JudgeLocationKnown(world, Arg(call, 0));
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeLocateRelativeToHand(const ActionTuning& tuning) {
  return std::make_unique<LocateRelativeToHand>(tuning);
}

}  // namespace mend::core
