// What the MOA recovery actions (SEARCH-LEFT, SEARCH-RIGHT, MOVE-HAND-TO-GRASP-PERPENDICULAR:
// thesis Fig 5.7) share: the hand rises clear of the object, moves over to a new grasp point
// and descends there; afterwards the fingers must surround the object untouched.
#ifndef MEND_CORE_ACTIONS_RECOVERY_MOVES_H_
#define MEND_CORE_ACTIONS_RECOVERY_MOVES_H_

#include <functional>
#include <string>
#include <vector>

#include "core/actions/action_routines.h"
#include "core/actions/action_tuning.h"

namespace mend::core {

// Three MOVETOs: straight up from the hand to tuning.approach_height above the object's top,
// over to `target`'s horizontal position and orientation at that height, down to the grasp
// height of `object` (GraspFrame) there.
std::vector<Primitive> RaiseOverAndDescend(const WorldModel& world, const ObjectDescriptor& object,
                                           const HandFrame& target, const ActionTuning& tuning);

// INTERPRET of those actions: the object (argument 0, located) and the frame of the failure
// (argument 1, FAILURE-HAND-n), then RaiseOverAndDescend to the frame `target` makes of the
// failure's hand frame. No primitives, and why, when either is unknown.
Interpretation MoveFromFailureFrame(const ActionCall& call, const WorldModel& world,
                                    const ActionTuning& tuning,
                                    const std::function<HandFrame(const HandFrame&)>& target);

// FINISH-UP: a touch after the moves fails WITHIN-GRASP(object); otherwise the object's
// LOCATION is taken to be where the hand now is (horizontally), provided by `by`.
FinishUpResult SettleAroundObject(const ActionCall& call,
                                  const std::vector<PrimitiveReply>& replies, const std::string& by,
                                  const ActionTuning& tuning, WorldModel* world);

// FRA-ROUTINE of those actions: TOLERANCE-EXCEEDED without SATURATION is SERVO-ERROR; a
// SATURATION or a touch after the move means the object is not where the recovery assumed,
// LOCATION(object) (SERVO-ERROR unlikely). NOT-REACHABLE is no servo error (the arm did not
// move): `unreachable` are the reasons the action's model gives it (the reachable alternative
// is their correction), none when nothing of the model explains it (as MOVE-HAND-TO-GRASP's).
FraResult SearchFra(const AnalysisInput& input, std::vector<FailureReasonRef> unreachable,
                    const std::string& unreachable_why);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_RECOVERY_MOVES_H_
