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
  // Fingers this close together have closed on nothing (m).
  double closed_separation = 0.004;
  // WITHIN-GRASP position check (3.3): hand to grasp point across the sliding vector and
  // vertically (m); along the sliding vector the fingers' free play is the limit.
  double within_grasp_tolerance = 0.02;
  // The grasp point is at least this above the object's support level (m).
  double grasp_above_support = 0.012;
  // MOVE-HAND-TO-GRASP's via point: the hand this far above the object's top before it
  // descends (m) (3.4.1 1c).
  double approach_height = 0.08;
  // APPROACH (before LOCATE-RELATIVE-TO-HAND) puts the hand this far above the object's top
  // and this far beyond it as seen from the stereo head, so the hand does not hide the
  // object from the cameras (m). The head's place is robot knowledge: the trial sets it from
  // the model's nominal calibration.
  double look_height = 0.15;
  double look_beyond = 0.08;
  Vec3 eye_position{0.05, 0.35, 1.2};
  // HAND-AT-APPROACH-POINT and the IN-CONTACT station check: within this (m).
  double at_point_tolerance = 0.02;
  // TRANSPORT carries the object this far above the station top and its own height (m).
  double transport_clearance = 0.06;
  // LIFT raises the held object this far (m).
  double lift_height = 0.15;
  // TRANSPORT aims the object's bottom this far above the station top: a gentle bump (m).
  double place_clearance = 0.002;

  // FRA-ROUTINE tests (thesis 4.5, Fig 4.4; core/actions/fra_tests.h).
  // NEAR-DESTINATION: the hand (from the potentiometers) within this of the grasp frame that
  // MOVE-HAND-TO-GRASP computes from belief (m). A hand that bumped onto the rock stops about
  // half the rock's height plus the fingertip length above that frame.
  double near_destination_tolerance = 0.07;
  // PESV: the position error (hand minus planned) projected on the sliding vector exceeds
  // this (m).
  double pesv_tolerance = 0.01;
  // NOT-GRASPABLE is unlikely when the EYE's width estimate is at least this much narrower than
  // the open hand (m).
  double graspable_margin = 0.01;
  // "The hand has not moved" (4.6.5): it moved less than this during the failed primitive (m).
  double unmoved_tolerance = 0.01;
};

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_ACTION_TUNING_H_
