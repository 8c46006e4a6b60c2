// The numbers the JPL action routines use to judge belief and to compute frames. One struct,
// passed to the action library, so a campaign config can set them and a record can name them.
#ifndef MEND_CORE_ACTIONS_ACTION_TUNING_H_
#define MEND_CORE_ACTIONS_ACTION_TUNING_H_

#include "core/operative/vec3.h"

namespace mend::core {

struct ActionTuning {
  // OPEN-HAND: the finger separation is within this of the maximum (m) (thesis 4.4).
  double open_tolerance = 0.003;
  // A touch sensor reading above this is "activated" (N).
  double touch_threshold = 0.2;
  // A pad of a GRASP (its squeeze is 9 N a pad, mjcf/README.md) that pressed less than this was
  // not bearing the object: the grasp held it by one pad and an edge (N). LIFT's FRA-ROUTINE
  // reads it: an object lost on the way up from a grasp both pads bore slid out of the grip.
  double bearing_pad_force = 1.0;
  // Fingers this close together have closed on nothing (m).
  double closed_separation = 0.004;
  // GRASP's IN-HAND: the fingers stop no more than this narrower than the object's believed
  // width (m); closer, they hold an edge or a corner, or nothing (a touch of 0.8 N on a 37 mm
  // rock with the fingers 8 mm apart). The EYE's p95 width error is 5-13 mm on the rocks of
  // render/README.md.
  double in_hand_width_tolerance = 0.015;
  // WITHIN-GRASP position check (3.3): hand to grasp point across the sliding vector and
  // vertically (m); along the sliding vector the fingers' free play is the limit.
  double within_grasp_tolerance = 0.02;
  // The grasp point is high enough that the fingertips (fingertip_beyond_grasp below it) stay
  // at least this above the object's believed support level (m): lower, they are commanded
  // into the ground, press on it, and close on the rock on the way up. 10 mm is about
  // LOCATE's p95 height error on the scene's rock (render/README.md).
  double fingertip_above_support = 0.01;
  // MOVE-HAND-TO-GRASP's via point: the hand this far above the object's top before it
  // descends (m) (3.4.1 1c).
  double approach_height = 0.08;
  // APPROACH (before LOCATE-RELATIVE-TO-HAND) puts the hand this far above the object's top,
  // this far beyond it as seen from the stereo head, and this far aside of that line toward
  // the arm's waist axis, so that neither the hand nor the boom that carries it hides the
  // object from the cameras (m). Straight beyond the rock, the boom lay across it in the
  // right image (tools/campaign/README.md). The places of the head and of the waist axis are
  // robot knowledge: the trial sets them from the model's nominal calibration.
  double look_height = 0.15;
  double look_beyond = 0.08;
  double look_aside = 0.10;
  Vec3 eye_position{0.05, 0.35, 1.2};
  Vec3 waist_position{0, 0, 0.35};
  // HAND-AT-APPROACH-POINT and the IN-CONTACT station check: within this (m).
  double at_point_tolerance = 0.02;
  // TRANSPORT carries the object this far above the station top and its own height (m).
  double transport_clearance = 0.06;
  // LIFT raises the held object this far (m).
  double lift_height = 0.15;
  // TRANSPORT aims the object's bottom this far above the station top: a gentle bump (m).
  double place_clearance = 0.002;

  // FRA-ROUTINE tests (thesis 4.5, Fig 4.4; core/actions/fra_tests.h).
  // NEAR-DESTINATION (4.6.2, "the hand is near the object to be grasped"): the fingertips
  // (from the potentiometers) within this of the object's believed extent (m). A hand that
  // bumped onto the rock has its fingertips on the rock's top, off the believed top by the
  // EYE's height error; one stopped by an obstacle on its way is off by the rest of the way.
  // (Against the grasp frame, a hand resting on a 10 cm rock stopped 75 mm from it.)
  double near_destination_tolerance = 0.04;
  // NEAR-DESTINATION's orientation part: the approach vector (where the fingers point) within
  // this of the planned one (rad). A hand that ran into something on the way is knocked
  // askew; a servo error of the hand roll turns it about the approach vector and keeps it.
  double near_destination_tilt_tolerance = 0.35;
  // PESV: the position error (hand minus planned) projected on the sliding vector exceeds
  // this (m).
  double pesv_tolerance = 0.01;
  // PESV's orientation part (the thesis's "position and orientation of the hand"): the angle
  // of the rotation from the planned frame to the hand's exceeds this (rad). Turned by 0.1 rad,
  // the pads of the open hand (6.5 cm either side of the grasp centre) move 6.5 mm, within
  // pesv_tolerance; one finger bumping onto a rock tilts the hand by up to 0.05 rad
  // (`mend scenario` moa-left-touch, moa-right-touch, information, seeds 1-20), which is no
  // servo error.
  double pesv_orientation_tolerance = 0.1;
  // NOT-GRASPABLE is unlikely when the EYE's width estimate is at least this much narrower than
  // the open hand (m).
  double graspable_margin = 0.01;
  // "The hand has not moved" (4.6.5): it moved less than this during the failed primitive (m).
  double unmoved_tolerance = 0.01;

  // Hand geometry the MOA-ROUTINEs reason with (robot knowledge; mjcf/jpl_robot.xml): the
  // fingertips lie this far beyond the grasp centre along the approach vector, the palm's
  // inner face this far behind it, and each pad is this thick along the sliding vector (m).
  double fingertip_beyond_grasp = 0.025;
  double palm_behind_grasp = 0.055;
  double pad_thickness = 0.012;
  double pad_half_width = 0.015;  // across the sliding vector (m)

  // MOA feedback tests (thesis 5.2.2, Fig 5.4). HAND-ON-OBJECT / PALM-ON-OBJECT: the
  // fingertips / the palm within this of the object's estimated top; HAND-ON-GROUND: the
  // fingertips within this of its support level (m). The palm's is tighter: a hand that
  // overshot onto the ground beside a 6 cm rock has its palm 2 cm above the rock's top.
  double on_object_tolerance = 0.02;
  double palm_on_object_tolerance = 0.012;
  // PALM-ON-OBJECT also needs the object at least this close to as tall as the fingers (m).
  double finger_span_margin = 0;
  double on_ground_tolerance = 0.015;

  // MOA information-gathering actions (5.2.3, Fig 5.6, 5.11). BUMP-TESTs lift the hand this
  // much before moving over, and a bump counts when the fingertips stop more than
  // bump_above_ground above the support level (m). PISV-BUMP-TEST probes with the closed hand
  // up to pisv_bump_distance each way, coming down every bump_step. VISION looks from the
  // approach point above the failure (look_height, look_beyond, look_aside).
  double bump_lift = 0.03;
  double touch_test_lift = 0.01;  // TOUCH-TEST lifts the hand this much before closing (m)
  double bump_above_ground = 0.02;
  double pisv_bump_distance = 0.15;
  double bump_step = 0.03;  // PISV-BUMP-TEST probes every this far (m)
};

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_ACTION_TUNING_H_
