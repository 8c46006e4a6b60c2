// The JPL action library (thesis 3.4): a factory per action. Each lives in its own file,
// named after the action, holding its INITIATE, INTERPRET and FINISH-UP routines.
#ifndef MEND_CORE_ACTIONS_JPL_ACTIONS_H_
#define MEND_CORE_ACTIONS_JPL_ACTIONS_H_

#include <memory>

#include "core/actions/action_routines.h"
#include "core/actions/action_tuning.h"

namespace mend::core {

// EYE actions (3.4.2)
std::unique_ptr<ActionRoutines> MakeLocate(const ActionTuning& tuning);  // locate.cc
std::unique_ptr<ActionRoutines> MakeLocateRelativeToHand(
    const ActionTuning& tuning);  // locate_relative_to_hand.cc
// ARM actions, specialisations of MOVETO (3.4.1 1)
std::unique_ptr<ActionRoutines> MakeMoveHandTo(const ActionTuning& tuning);    // move_hand_to.cc
std::unique_ptr<ActionRoutines> MakeMoveObjectTo(const ActionTuning& tuning);  // move_object_to.cc
std::unique_ptr<ActionRoutines> MakeApproach(const ActionTuning& tuning);      // approach.cc
std::unique_ptr<ActionRoutines> MakeMoveHandToGrasp(
    const ActionTuning& tuning);                                            // move_hand_to_grasp.cc
std::unique_ptr<ActionRoutines> MakeTransport(const ActionTuning& tuning);  // transport.cc
std::unique_ptr<ActionRoutines> MakeLift(const ActionTuning& tuning);       // lift.cc (ours)
// ARM actions of multiple outcome analysis's recoveries (thesis Fig 5.7)
std::unique_ptr<ActionRoutines> MakeSearchLeft(const ActionTuning& tuning);   // search.cc
std::unique_ptr<ActionRoutines> MakeSearchRight(const ActionTuning& tuning);  // search.cc
std::unique_ptr<ActionRoutines> MakeMoveHandToGraspPerpendicular(
    const ActionTuning& tuning);  // move_hand_to_grasp_perpendicular.cc
std::unique_ptr<ActionRoutines> MakeMoveHandToGraspOtherPerpendicular(
    const ActionTuning& tuning);  // move_hand_to_grasp_perpendicular.cc
// ARM actions, specialisations of SEPARATE (3.4.1 2)
std::unique_ptr<ActionRoutines> MakeCloseUntilTouch(
    const ActionTuning& tuning);                                        // close_until_touch.cc
std::unique_ptr<ActionRoutines> MakeGrasp(const ActionTuning& tuning);  // grasp.cc
std::unique_ptr<ActionRoutines> MakeOpen(const ActionTuning& tuning);   // open.cc
std::unique_ptr<ActionRoutines> MakeLetgo(const ActionTuning& tuning);  // letgo.cc

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_JPL_ACTIONS_H_
