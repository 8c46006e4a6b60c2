// MOVE-HAND-TO(frame) (thesis 3.4.1 1b): MOVETO, with nothing in the hand.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class MoveHandTo : public ActionRoutines {
 public:
  explicit MoveHandTo(const ActionTuning& tuning)
      : ActionRoutines("MOVE-HAND-TO", {ParamKind::kFrame}, tuning) {}

  // MaxMoves: the move to the frame.
  int MaxMoves() const override { return 1; }

  // INTERPRET: one MOVETO to the named frame descriptor.
  Interpretation Interpret(const ActionCall& call, const WorldModel& world) const override {
    const FrameDescriptor* frame = world.FindFrame(Arg(call, 0));
    if (frame == nullptr) return {{}, "no frame " + Arg(call, 0)};
    return {{Primitive::MoveTo(frame->frame)}, std::nullopt};
  }

  // FINISH-UP: the default; nothing beyond the ARM's own tolerance check.

  // FRA-ROUTINE: TOLERANCE-EXCEEDED is SERVO-ERROR, SATURATION is COLLISION.
  FraResult Fra(const AnalysisInput& input) const override { return ServoOrCollision(input); }

 protected:
  // INITIATE: "check that there is nothing in the hand".
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "EMPTY-HAND") return JudgeEmptyHand(world, tuning());
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeMoveHandTo(const ActionTuning& tuning) {
  return std::make_unique<MoveHandTo>(tuning);
}

}  // namespace mend::core
