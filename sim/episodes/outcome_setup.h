// The outcome cases of MOVE-HAND-TO-GRASP (Fig 5.2) and GRASP SLIDE-OUT (Fig 5.9-5.11) set up
// in physics: the rock placed and the hand driven so that the case really happens, checked
// with the contacts. For snapshots and outcome tests; uses truth (set-up only).
#ifndef MEND_SIM_EPISODES_OUTCOME_SETUP_H_
#define MEND_SIM_EPISODES_OUTCOME_SETUP_H_

#include <string>
#include <vector>

#include "sim/physics/world.h"
#include "sim/truth/outcome_labeller.h"

namespace mend::sim {

enum class OutcomeCase {
  kLeftTouch,         // the left finger (+sliding) came down on the rock
  kRightTouch,        // the right finger came down on the rock
  kDoubleTouch,       // both fingers came down on the rock
  kPalmTouch,         // the rock is between the fingers, against the palm
  kInGrasp,           // the hand reached the ground level with the rock between the fingers
  kOutsideGrasp,      // the hand reached the ground level beside the rock
  kSlideOutPositive,  // GRASP squeezed the rock out along +(approach x sliding)
  kSlideOutNegative,  // ... along -(approach x sliding)
};

// All eight, in the order above.
const std::vector<OutcomeCase>& AllOutcomeCases();

// The file-name form, e.g. "left-touch", "slide-out-positive".
std::string OutcomeName(OutcomeCase outcome);

// A caption: the thesis's name and what the set-up did.
std::string OutcomeCaption(OutcomeCase outcome);

struct OutcomeSetup {
  bool happened = false;   // the contacts (and rock motion) show the case
  std::string evidence;    // which contacts, where the rock went
  RockBefore rock_before;  // the rock before the labelled action: as placed for the
                           // MOVE-HAND-TO-GRASP cases, as the GRASP began for SLIDE-OUT
};

// Resets `world` to home, places `rock_body` and drives the hand (sim::MujocoArm, no
// injected error) so that `outcome` happens, then lets the scene settle.
OutcomeSetup SetUpOutcome(World* world, OutcomeCase outcome,
                          const std::string& rock_body = "rock1");

}  // namespace mend::sim

#endif  // MEND_SIM_EPISODES_OUTCOME_SETUP_H_
