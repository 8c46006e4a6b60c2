// APPROACH(object) (thesis 3.4.1 1c): the hand a small distance above the object, e.g. so the
// EYE can locate it relative to the hand.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class Approach : public ActionRoutines {
 public:
  explicit Approach(const ActionTuning& tuning)
      : ActionRoutines("APPROACH", {ParamKind::kObject}, tuning) {}

  // MaxMoves: the approach move.
  int MaxMoves() const override { return 1; }

  // INTERPRET: MOVETO the approach frame above the object's believed location.
  Interpretation Interpret(const ActionCall& call, const WorldModel& world) const override {
    const ObjectDescriptor* object = world.FindObject(Arg(call, 0));
    if (object == nullptr || !object->located) return {{}, "no LOCATION of " + Arg(call, 0)};
    return {{Primitive::MoveTo(ApproachFrame(*object, tuning()))}, std::nullopt};
  }

  // FINISH-UP: the default; nothing beyond the ARM's own tolerance check.

  // FRA-ROUTINE: as MOVE-HAND-TO; the approach point lies above the rock, so a wrong LOCATION
  // is unlikely to make the move itself fail.
  FraResult Fra(const AnalysisInput& input) const override {
    return ServoOrCollision(input,
                            {Reason(FailureKind::kInformation, "LOCATION", {Arg(input.call, 0)})});
  }

 protected:
  // INITIATE: "check that the hand is not holding any object"; the LOCATION must be known.
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "EMPTY-HAND") return JudgeEmptyHand(world, tuning());
    if (condition.what.name == "LOCATION") return JudgeLocationKnown(world, Arg(call, 0));
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeApproach(const ActionTuning& tuning) {
  return std::make_unique<Approach>(tuning);
}

}  // namespace mend::core
