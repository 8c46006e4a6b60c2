// The ground-truth outcome of an action, from contacts and geometry in hand coordinates:
// which of the thesis's catalogued outcomes of MOVE-HAND-TO-GRASP (Fig 5.2) and of GRASP after
// a SLIDE-OUT (Fig 5.9) really occurred. For scoring only: MEND never sees it (uses truth).
//
// The definitions are the thesis's (5.2), and the rules below implement them; they are not
// tuned to any campaign's figures:
//   LEFT-TOUCH / RIGHT-TOUCH: one finger (left: the one in the direction of the sliding
//     vector) is in contact with the object.
//   DOUBLE-TOUCH: both fingers contact an object wider than the maximum finger separation.
//   PALM-TOUCH: the palm touches an object taller than the fingers are long, the object
//     between them.
//   IN-GRASP: the object is within the grasp; the hand bumped into the ground by overshoot.
//   OUTSIDE-GRASP: "a catchall which captures all cases where the object is not within grasp".
//   Anything the figure does not draw (a knocked-over or pushed rock, another arm part on it,
//   one finger on a rock longer than the open hand, Fig 5.8) is "uncatalogued": an anomaly.
#ifndef MEND_SIM_TRUTH_OUTCOME_LABELLER_H_
#define MEND_SIM_TRUTH_OUTCOME_LABELLER_H_

#include <array>
#include <string>

#include "core/operative/vec3.h"
#include "sim/physics/world.h"

namespace mend::sim {

// A rock tilted more than this from its pose before the action was knocked over (deg).
inline constexpr double kKnockedOverDeg = 25;
// A rock whose centre moved more than this horizontally during MOVE-HAND-TO-GRASP was pushed
// away (m). The set-ups of sim/episodes/outcome_setup.h move it at most 2 mm (PALM-TOUCH).
inline constexpr double kPushedAway = 0.025;
// The rock must reach this far beyond the fingertips to be between the fingers; a pad resting
// within kRestingGap of its top counts as on it (m). Both from outcome discovery: a pad on the
// rock's top edge read as a touch, and a guarded stop leaves a resting pad without contact,
// sprung back up to 7 mm above a long rock it jammed on.
inline constexpr double kReachPast = 0.005;
inline constexpr double kRestingGap = 0.008;
// Slack when fitting the rock between the pads' inner faces (contact penetration, m).
inline constexpr double kFitSlack = 0.004;
// A SLIDE-OUT moved the rock at least this far to the side it went out to (m); how far it
// goes on depends on the friction (the slippery set-up's rock slides on some 12 cm).
inline constexpr double kSlideOutMinMove = 0.005;

// What really happened.
struct OutcomeLabel {
  std::string outcome;      // "LEFT-TOUCH", ..., "SLIDE-OUT-NEGATIVE", or "uncatalogued"
  std::string description;  // the evidence: contacts, the rock in hand coordinates (mm), and
                            // for "uncatalogued" what happened instead
  // The physical signature of a MOVE-HAND-TO-GRASP state, by which outcome discovery clusters
  // the uncatalogued ones: the pads resting on the rock ("both", "left", "right", "none"; ""
  // for other labels), and along the sliding vector how far the rock reaches beyond the centre
  // of the pad it reaches least (m; negative: it ends short of that pad's centre).
  std::string pads;
  double reach_past_pads = 0;
};

// The rock's pose captured before an action, to tell pushed and knocked-over rocks.
struct RockBefore {
  core::Vec3 position{0, 0, 0};            // centre, robot coordinates (m)
  std::array<double, 4> quat{1, 0, 0, 0};  // orientation (w, x, y, z)
  double tilt = 0;                         // its z axis from the vertical (deg)
};

// The current pose of free body `rock_body`. Throws ModelError if the model lacks it.
RockBefore CaptureRock(const World& world, const std::string& rock_body = "rock1");

// At the end of MOVE-HAND-TO-GRASP: which Fig 5.2 outcome occurred, `before` captured before
// the move. In order: knocked over, pushed away or touched by another arm part ->
// "uncatalogued"; the rock between the fingers (within the pads' inner faces along sliding,
// overlapping the pads along PISV, and along the approach reaching kReachPast beyond the
// fingertips) -> PALM-TOUCH with a palm contact, else IN-GRASP; the palm on it otherwise ->
// OUTSIDE-GRASP (the palm is wider than the pads: outcome discovery found it); then pads on it
// (OnRock) -> DOUBLE-TOUCH when both are and the rock is wider than the open hand along the
// sliding vector (5.2.1: "both fingers contact an object which is wider than the maximum finger
// separation"; both on a narrower one -> "uncatalogued"), LEFT-, RIGHT-TOUCH, except one finger
// on a rock under the hand's centre longer than the open hand -> "uncatalogued" (thesis Fig
// 5.8); none -> OUTSIDE-GRASP. IN-GRASP does not require the hand on the ground (outcome_
// labeller.cc says why). Reads
// the current contacts (after a step or Forward); does not step. Throws ModelError if the model
// lacks the rock, the pads or the palm.
OutcomeLabel LabelMoveHandToGrasp(const World& world, const RockBefore& before,
                                  const std::string& rock_body = "rock1");

// At the end of a GRASP whose fingers closed on nothing: SLIDE-OUT-POSITIVE or -NEGATIVE
// (the rock, at the pads as the GRASP began, moved out to the +-PISV side, PISV = approach x
// sliding, and lies beside the pads, not between them) or "uncatalogued". `before_grasp`
// captured before the GRASP. Same reading and errors as LabelMoveHandToGrasp.
OutcomeLabel LabelGraspSlideOut(const World& world, const RockBefore& before_grasp,
                                const std::string& rock_body = "rock1");

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_OUTCOME_LABELLER_H_
