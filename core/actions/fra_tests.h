// The tests the FRA-ROUTINEs make on the manifestation of a failure (thesis 4.5, Fig 4.4):
// SATURATION, NEAR-DESTINATION, PESV, touch, "the hand has not moved". Each reads feedback
// (the failed node's primitive replies) and belief (the world model) only, never truth.
#ifndef MEND_CORE_ACTIONS_FRA_TESTS_H_
#define MEND_CORE_ACTIONS_FRA_TESTS_H_

#include <string>
#include <vector>

#include "core/actions/action_routines.h"
#include "core/actions/action_tuning.h"
#include "core/operative/hand_frame.h"
#include "core/operative/vec3.h"
#include "core/world/descriptors.h"

namespace mend::core {

//----------------------------------------------------------------------------------------------
// Verdicts

// A failure reason of the failed call, instantiated: Reason(kOperational, "SERVO-ERROR"),
// Reason(kInformation, "LOCATION", {"ROCK1"}).
FailureReasonRef Reason(FailureKind kind, std::string name, std::vector<std::string> args = {});

// An implemented FRA-ROUTINE's answer: `possible` stay in the failure tree, `unlikely` are
// pruned as unlikely (Fig 4.4's comments), every other reason of the action is ruled out by
// the manifestation.
FraResult FraVerdict(std::vector<FailureReasonRef> possible, std::vector<FailureReasonRef> unlikely,
                     std::string rationale);

// The FRA-ROUTINE of a plain MOVETO specialisation (MOVE-HAND-TO, APPROACH): TOLERANCE-EXCEEDED
// without SATURATION is SERVO-ERROR, SATURATION is COLLISION (thesis 4.6.1: saturation is the
// collision sensor), NOT-REACHABLE and FINISH-UP failures nothing of the model; `unlikely`
// is reported as unlikely with either.
FraResult ServoOrCollision(const AnalysisInput& input, std::vector<FailureReasonRef> unlikely = {});

//----------------------------------------------------------------------------------------------
// Feedback tests

// The failed primitive's reply: the last of `replies`, or null when none was sent.
const PrimitiveReply* FailedReply(const AnalysisInput& input);

// SATURATION: the ARM answered SATURATION or named an actuator that sat at its force limit.
bool Saturated(const PrimitiveReply& reply);

// The position error (hand minus planned, both from the ARM's feedback) projected on the
// planned sliding vector (m).
double PositionErrorAlongSliding(const ArmFeedback& feedback);

// The angle of the rotation that takes frame `from` to frame `to` (rad, 0 to pi), from the
// approach and sliding vectors and their cross product.
double FrameAngle(const HandFrame& from, const HandFrame& to);

// The angle between the approach vectors of `from` and `to` (rad): how far the fingers point
// away from where they should, whatever the roll about them.
double ApproachTilt(const HandFrame& from, const HandFrame& to);

// The orientation error of the hand (from the ARM's feedback) against the planned frame:
// FrameAngle(planned, hand) (rad).
double OrientationError(const ArmFeedback& feedback);

// PESV (4.6.2, "the position and orientation of the hand"): the position error along the
// sliding vector exceeds tuning.pesv_tolerance, or the orientation error exceeds
// tuning.pesv_orientation_tolerance.
bool Pesv(const ArmFeedback& feedback, const ActionTuning& tuning);

// "position error along the sliding vector 3.0 mm, orientation error 0.012 rad": the numbers
// behind PESV, for a rationale.
std::string DescribePesv(const ArmFeedback& feedback);

// NEAR-DESTINATION (4.6.2: "verifying that the hand is near the object to be grasped"): the
// fingertips within tuning.near_destination_tolerance of the object's believed extent
// (DistanceFromObject), and the approach vector within tuning.near_destination_tilt_tolerance
// of `destination`'s (the grasp frame).
bool NearDestination(const ArmFeedback& feedback, const HandFrame& destination,
                     const ObjectDescriptor& object, const ActionTuning& tuning);

// A touch sensor reading above tuning.touch_threshold.
bool TouchFelt(const ArmFeedback& feedback, const ActionTuning& tuning);

// What a saturated motion of a held object (TRANSPORT, LIFT: 4.6.5) shows: whether the
// object is still felt and whether the hand moved. 4.6.5's "the hand has not moved" asks
// whether the hand carried the object anywhere. CHOICE: a hand that moved no farther than the
// grip can slip along an object that stayed put (until the fingertips pass its believed top;
// at least tuning.unmoved_tolerance) has not shown that it did. In physics a rock too heavy to
// lift lets the hand rise 3-42 mm before the shoulder saturates, the pads sliding up the rock
// (27 LIFT failures of `mend` on standard seeds 1, 2, 31, 47, 53 and 61 at ce8d323); a fixed
// 1 cm called 9 of them COLLISION.
struct HeldMotion {
  bool touch = false;
  bool moved = false;
  // of the hand during the failed primitive: from the end of the action's previous ARM
  // primitive or, for its first, in height from GRASP-HEIGHT (m)
  double displacement = 0;
  double slip_allowance = 0;  // what `moved` is judged against (m)
  // "SATURATION; touch sensors active; the hand has not moved (12.0 mm <= 41.0 mm the grip
  // can slip)".
  std::string Describe() const;
};

// Reads HeldMotion from the failed primitive's `reply` and the hand's history.
HeldMotion ReadHeldMotion(const PrimitiveReply& reply, const AnalysisInput& input,
                          const ActionTuning& tuning);

// "12.0 mm".
std::string Millimetres(double metres);

// "0.123 rad".
std::string Radians(double radians);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_FRA_TESTS_H_
