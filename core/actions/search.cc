// SEARCH-LEFT(object, frame) and SEARCH-RIGHT(object, frame) (thesis Fig 5.7): the recovery of
// LEFT-TOUCH / RIGHT-TOUCH. `frame` is the hand at the failure (5.2.4: the search starts there,
// whatever information gathering did since). The left (right) finger came down on the object,
// so it lies under that finger: the hand rises, moves over by half the finger spread along
// (against) the sliding vector and descends to the grasp height there. Mirror images, one file.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"
#include "core/actions/jpl_actions.h"
#include "core/actions/recovery_moves.h"

namespace mend::core {
namespace {

class Search : public ActionRoutines {
 public:
  Search(std::string name, int side, const ActionTuning& tuning)
      : ActionRoutines(std::move(name), {ParamKind::kObject, ParamKind::kFrame}, tuning),
        side_(side) {}

  // MaxMoves: up, over, down (MoveFromFailureFrame).
  int MaxMoves() const override { return 3; }

  // INTERPRET: up, over to the point under the touching finger, down to the grasp height.
  Interpretation Interpret(const ActionCall& call, const WorldModel& world) const override {
    const double spread = world.hand().max_separation / 2 + tuning().pad_thickness / 2;
    return MoveFromFailureFrame(call, world, tuning(), [&](const HandFrame& failure) {
      HandFrame target = failure;
      target.position =
          failure.position + (side_ * spread) * HorizontalUnit(failure.sliding, {0, 1, 0});
      return target;
    });
  }

  // FINISH-UP: no touch: the fingers surround the object, whose LOCATION is now the hand's.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& replies,
                          WorldModel* world) const override {
    return SettleAroundObject(call, replies, name(), tuning(), world);
  }

  // FRA-ROUTINE: as MOVE-HAND-TO-GRASP's moves: TOLERANCE-EXCEEDED alone is SERVO-ERROR;
  // SATURATION or a touch after the move means the object is not where the search assumed.
  // NOT-REACHABLE: the hand keeps the orientation it had at the failure, so the search point
  // itself is out of reach: the object is not where the search assumed either, and the
  // correction is LOCATION's, a re-approach (LOC-ACC, MOVE-HAND-TO-GRASP).
  FraResult Fra(const AnalysisInput& input) const override {
    return SearchFra(input, {Reason(FailureKind::kInformation, "LOCATION", {Arg(input.call, 0)})},
                     "the search point, in the orientation of the failure, is out of reach");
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
  int side_;  // +1: along the sliding vector (left), -1: against it (right)
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeSearchLeft(const ActionTuning& tuning) {
  return std::make_unique<Search>("SEARCH-LEFT", +1, tuning);
}

std::unique_ptr<ActionRoutines> MakeSearchRight(const ActionTuning& tuning) {
  return std::make_unique<Search>("SEARCH-RIGHT", -1, tuning);
}

}  // namespace mend::core
