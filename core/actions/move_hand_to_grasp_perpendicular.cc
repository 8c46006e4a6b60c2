// MOVE-HAND-TO-GRASP-PERPENDICULAR(object, frame) (thesis Fig 5.7, "attempt grasp along the
// perpendicular direction"): the recovery of DOUBLE-TOUCH, where both fingers came down on an
// object too wide in that orientation. From `frame`, the hand at the failure, the hand rises,
// turns its sliding vector a quarter turn about the approach vector and descends again.
// MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR(object, frame) turns it a quarter turn the other way:
// the same grasp with the hand rolled a half turn (the jaw is symmetric), the reachable
// alternative when the first turn asks more of the wrist than its joint ranges allow. Twins,
// one file.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"
#include "core/actions/jpl_actions.h"
#include "core/actions/recovery_moves.h"

namespace mend::core {
namespace {

class MoveHandToGraspPerpendicular : public ActionRoutines {
 public:
  MoveHandToGraspPerpendicular(std::string name, int turn, const ActionTuning& tuning)
      : ActionRoutines(std::move(name), {ParamKind::kObject, ParamKind::kFrame}, tuning),
        turn_(turn) {}

  // MaxMoves: up, turn, down (MoveFromFailureFrame).
  int MaxMoves() const override { return 3; }

  // INTERPRET: up, turn the sliding vector to approach x sliding (times turn_), down at the
  // same place.
  Interpretation Interpret(const ActionCall& call, const WorldModel& world) const override {
    return MoveFromFailureFrame(call, world, tuning(), [&](const HandFrame& failure) {
      HandFrame target = failure;
      target.sliding = HorizontalUnit(
          static_cast<double>(turn_) * Cross(failure.approach, failure.sliding), {1, 0, 0});
      return target;
    });
  }

  // FINISH-UP: no touch: the fingers surround the object across its narrow side; belief takes
  // the new grasp direction and the hand's place as the object's.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& replies,
                          WorldModel* world) const override {
    FinishUpResult result = SettleAroundObject(call, replies, name(), tuning(), world);
    if (result.ok()) world->Object(Arg(call, 0)).grasp_direction = world->hand().frame.sliding;
    return result;
  }

  // FRA-ROUTINE: as SEARCH's. NOT-REACHABLE: the position was reached at the failure, so it is
  // the turn that is out of reach: ROLL-LIMIT, corrected by the other turn (actions.kb); the
  // other turn has no alternative left, and nothing of its model explains it.
  FraResult Fra(const AnalysisInput& input) const override {
    if (turn_ > 0) {
      return SearchFra(input, {Reason(FailureKind::kOperational, "ROLL-LIMIT")},
                       "the quarter turn asks more of the wrist than its ranges allow");
    }
    return SearchFra(input, {}, "neither quarter turn is within reach");
  }

 protected:
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "EMPTY-HAND") return JudgeEmptyHand(world, tuning());
    if (condition.what.name == "OPEN-HAND") return JudgeOpenHand(world, tuning());
    if (condition.what.name == "LOCATION") return JudgeLocationKnown(world, Arg(call, 0));
    return ActionRoutines::CheckCondition(condition, call, world);
  }

 private:
  int turn_;  // +1: sliding := approach x sliding; -1: sliding x approach
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeMoveHandToGraspPerpendicular(const ActionTuning& tuning) {
  return std::make_unique<MoveHandToGraspPerpendicular>("MOVE-HAND-TO-GRASP-PERPENDICULAR", +1,
                                                        tuning);
}

std::unique_ptr<ActionRoutines> MakeMoveHandToGraspOtherPerpendicular(const ActionTuning& tuning) {
  return std::make_unique<MoveHandToGraspPerpendicular>("MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR",
                                                        -1, tuning);
}

}  // namespace mend::core
