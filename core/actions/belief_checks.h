// Checks of conditions against belief, as the INITIATE-ROUTINEs make them (thesis 3.3, 4.4):
// not a look-up of assertions, but tests on feedback and descriptors that know what they can
// and cannot verify. Several actions share a condition (EMPTY-HAND, IN-HAND), so the tests
// live here; each action's file says which test judges which of its conditions.
#ifndef MEND_CORE_ACTIONS_BELIEF_CHECKS_H_
#define MEND_CORE_ACTIONS_BELIEF_CHECKS_H_

#include <string>

#include "core/actions/action_routines.h"
#include "core/actions/action_tuning.h"
#include "core/world/world_model.h"

namespace mend::core {

// True when either touch sensor is activated.
bool TouchActive(const HandDescriptor& hand, const ActionTuning& tuning);

// OPEN-HAND: verified by the finger separation being at its maximum (4.4).
Judgement JudgeOpenHand(const WorldModel& world, const ActionTuning& tuning);

// EMPTY-HAND: GRASP-STATE empty and no touch sensor activated.
Judgement JudgeEmptyHand(const WorldModel& world, const ActionTuning& tuning);

// IN-HAND(object): ABSTRACT-LOCATION IN-HAND and the touch sensors still feel it.
Judgement JudgeInHand(const WorldModel& world, const std::string& object,
                      const ActionTuning& tuning);

// TOUCHING-HAND(object): the hand holds or touches the object and a touch sensor is active.
Judgement JudgeTouchingHand(const WorldModel& world, const std::string& object,
                            const ActionTuning& tuning);

// GRASPABLE(object): false when wider than the fingers open; true once it has been held;
// otherwise UNVERIFIED (the width is an estimate).
Judgement JudgeGraspable(const WorldModel& world, const std::string& object);

// MOVABLE(object): true once it has been carried; otherwise UNVERIFIED.
Judgement JudgeMovable(const WorldModel& world, const std::string& object);

// LOCATION(object) as needed information: true when a LOCATION is known, else false (to be
// found by an action that FINDS it).
Judgement JudgeLocationKnown(const WorldModel& world, const std::string& object);

// WITHIN-GRASP(object) (3.3): false when the hand is not within a small tolerance of the
// object's known location; true only when, in addition, the touch sensors are activated;
// otherwise UNVERIFIED, because that location may be inaccurate.
Judgement JudgeWithinGrasp(const WorldModel& world, const std::string& object,
                           const ActionTuning& tuning);

// HAND-AT-APPROACH-POINT(object): the hand (from the potentiometers) near the approach point.
Judgement JudgeHandAtApproachPoint(const WorldModel& world, const std::string& object,
                                   const ActionTuning& tuning);

// NOT-AT(?r, station): the station's OCCUPANCY says it is free.
Judgement JudgeStationFree(const WorldModel& world, const std::string& station);

// IN-CONTACT(object, station): false unless the object is in the hand and the hand is where
// TRANSPORT puts it; even then only UNVERIFIED (no sensor feels the station).
Judgement JudgeInContact(const WorldModel& world, const std::string& object,
                         const std::string& station, const ActionTuning& tuning);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_BELIEF_CHECKS_H_
