// MOVE-OBJECT-TO(object, frame) (thesis 3.4.1 1e): MOVETO with the object in the hand.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class MoveObjectTo : public ActionRoutines {
 public:
  explicit MoveObjectTo(const ActionTuning& tuning)
      : ActionRoutines("MOVE-OBJECT-TO", {ParamKind::kObject, ParamKind::kFrame}, tuning) {}

  // MaxMoves: the move to the frame.
  int MaxMoves() const override { return 1; }

  Interpretation Interpret(const ActionCall& call, const WorldModel& world) const override {
    const FrameDescriptor* frame = world.FindFrame(Arg(call, 1));
    if (frame == nullptr) return {{}, "no frame " + Arg(call, 1)};
    return {{Primitive::MoveTo(frame->frame)}, std::nullopt};
  }

  // FINISH-UP: the object must still be felt; having carried it shows it is MOVABLE.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    const std::string& object = Arg(call, 0);
    if (!TouchActive(world->hand(), tuning())) {
      return FinishUpResult::Failed("IN-HAND(" + object + ")",
                                    "the touch sensors released during the move");
    }
    world->Object(object).known_movable = true;
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE: TOLERANCE-EXCEEDED is SERVO-ERROR; SATURATION is COLLISION, and IN-HAND as
  // well when the touch sensors no longer feel the object; losing the touch (FINISH-UP) is
  // IN-HAND.
  FraResult Fra(const AnalysisInput& input) const override {
    const FailureReasonRef in_hand =
        Reason(FailureKind::kPrecondition, "IN-HAND", {Arg(input.call, 0)});
    if (input.failure.source == FailureSource::kPostcondition) {
      return FraVerdict({in_hand}, {}, "the touch sensors released during the move");
    }
    FraResult result = ServoOrCollision(input);
    const PrimitiveReply* reply = FailedReply(input);
    if (reply != nullptr && Saturated(*reply) && !TouchFelt(reply->arm, tuning())) {
      result.possible.push_back(in_hand);
      result.rationale += "; no touch: the object may have left the hand";
    }
    return result;
  }

 protected:
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "IN-HAND") return JudgeInHand(world, Arg(call, 0), tuning());
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeMoveObjectTo(const ActionTuning& tuning) {
  return std::make_unique<MoveObjectTo>(tuning);
}

}  // namespace mend::core
