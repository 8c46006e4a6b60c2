// The tests of the MOA-ROUTINEs (thesis 5.2.2, 5.2.3, 5.3; the outcome models themselves are
// data in core/knowledge/outcomes/): feedback tests of MOVE-HAND-TO-GRASP (Fig 5.4), its
// information-gathering actions TOUCH-TEST, LEFT-/RIGHT-BUMP-TEST and VISION (Fig 5.6), and
// GRASP's PISV-BUMP-TEST (Fig 5.11). Each reads belief and feedback only, never truth.
#ifndef MEND_CORE_ACTIONS_OUTCOME_TESTS_H_
#define MEND_CORE_ACTIONS_OUTCOME_TESTS_H_

#include <string_view>

#include "core/actions/action_routines.h"
#include "core/actions/action_tuning.h"
#include "core/actions/information_gatherer.h"

namespace mend::core {

// HAND-ON-OBJECT, PALM-ON-OBJECT, HAND-ON-GROUND, LEFT-TOUCH-SENSOR, RIGHT-TOUCH-SENSOR after
// a failed MOVE-HAND-TO-GRASP of the object `input.call` names; Unknown for other names.
TestReading ReadHandToGraspFeedback(std::string_view test, const MoaInput& input,
                                    const WorldModel& world, const ActionTuning& tuning);

// TOUCH-TEST (close, read the touch sensors, reopen), LEFT-BUMP-TEST / RIGHT-BUMP-TEST (up
// bump_lift, along / against the sliding vector by the distance between the pads' centres so
// the other finger comes down where this one was, down: a bump above the ground is positive),
// CENTRE-BUMP-TEST (ours: up, fingers closed, down where the hand was: a bump means the object
// spans the hand, DOUBLE-TOUCH)
// and VISION (the hand lifted out of the view, LOCATE: positive when the object is not between
// where the fingers were at the failure; the new descriptor enters belief).
TestReading RunHandToGraspInformationTest(std::string_view test, const MoaInput& input,
                                          InformationGatherer& gatherer, WorldModel* world,
                                          const ActionTuning& tuning);

// PISV-BUMP-TEST after a GRASP that closed on nothing: fingers kept closed, the hand rises
// and probes beside where it was, every bump_step along +PISV (approach x sliding) up to
// pisv_bump_distance, then along -PISV: down to the support level at each probe; a bump well
// above it is the object. Positive: found on the + side. A bump on either side corrects the
// object's LOCATION in belief: where the fingertips came down on it, plus half its estimated
// width further out.
TestReading RunGraspInformationTest(std::string_view test, const MoaInput& input,
                                    InformationGatherer& gatherer, WorldModel* world,
                                    const ActionTuning& tuning);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_OUTCOME_TESTS_H_
