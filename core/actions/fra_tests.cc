#include "core/actions/fra_tests.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/actions/grasp_geometry.h"

namespace mend::core {

FailureReasonRef Reason(FailureKind kind, std::string name, std::vector<std::string> args) {
  return FailureReasonRef{kind, Proposition{std::move(name), std::move(args)}};
}

FraResult FraVerdict(std::vector<FailureReasonRef> possible, std::vector<FailureReasonRef> unlikely,
                     std::string rationale) {
  FraResult result;
  result.implemented = true;
  result.possible = std::move(possible);
  result.unlikely = std::move(unlikely);
  result.rationale = std::move(rationale);
  return result;
}

FraResult ServoOrCollision(const AnalysisInput& input, std::vector<FailureReasonRef> unlikely) {
  const PrimitiveReply* reply = FailedReply(input);
  if (input.failure.source != FailureSource::kCompletionMessage || reply == nullptr) {
    return FraVerdict({}, {}, "no failure message: nothing in the model explains it");
  }
  if (reply->completion == Completion::kNotReachable) {
    return FraVerdict({}, {}, "NOT-REACHABLE: the frame is out of reach");
  }
  if (Saturated(*reply)) {
    return FraVerdict({Reason(FailureKind::kOperational, "COLLISION")}, std::move(unlikely),
                      "SATURATION: the hand ran into something");
  }
  return FraVerdict({Reason(FailureKind::kOperational, "SERVO-ERROR")}, std::move(unlikely),
                    "TOLERANCE-EXCEEDED without SATURATION: SERVO-ERROR");
}

const PrimitiveReply* FailedReply(const AnalysisInput& input) {
  return LastReply(input.replies);
}

bool Saturated(const PrimitiveReply& reply) {
  return reply.completion == Completion::kSaturation || !reply.arm.saturated.empty();
}

double PositionErrorAlongSliding(const ArmFeedback& feedback) {
  return Dot(feedback.hand.position - feedback.planned.position, feedback.planned.sliding);
}

namespace {

Vec3 Unit(const Vec3& v) {
  const double norm = Norm(v);
  return norm < 1e-12 ? v : (1.0 / norm) * v;
}

double AngleFromCosine(double cosine) {
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

}  // namespace

double FrameAngle(const HandFrame& from, const HandFrame& to) {
  const Vec3 a1 = Unit(from.approach), a2 = Unit(to.approach);
  // tolerate sliding vectors not quite orthogonal to the approach vectors
  const Vec3 s1 = Unit(from.sliding - Dot(from.sliding, a1) * a1);
  const Vec3 s2 = Unit(to.sliding - Dot(to.sliding, a2) * a2);
  const double trace = Dot(a1, a2) + Dot(s1, s2) + Dot(Cross(a1, s1), Cross(a2, s2));
  return AngleFromCosine((trace - 1.0) / 2.0);
}

double ApproachTilt(const HandFrame& from, const HandFrame& to) {
  return AngleFromCosine(Dot(Unit(from.approach), Unit(to.approach)));
}

double OrientationError(const ArmFeedback& feedback) {
  return FrameAngle(feedback.planned, feedback.hand);
}

bool Pesv(const ArmFeedback& feedback, const ActionTuning& tuning) {
  return std::fabs(PositionErrorAlongSliding(feedback)) > tuning.pesv_tolerance ||
         OrientationError(feedback) > tuning.pesv_orientation_tolerance;
}

std::string DescribePesv(const ArmFeedback& feedback) {
  return "position error along the sliding vector " +
         Millimetres(PositionErrorAlongSliding(feedback)) + ", orientation error " +
         Radians(OrientationError(feedback));
}

bool NearDestination(const ArmFeedback& feedback, const HandFrame& destination,
                     const ObjectDescriptor& object, const ActionTuning& tuning) {
  return DistanceFromObject(Fingertips(feedback.hand, tuning), object) <=
             tuning.near_destination_tolerance &&
         ApproachTilt(destination, feedback.hand) <= tuning.near_destination_tilt_tolerance;
}

bool TouchFelt(const ArmFeedback& feedback, const ActionTuning& tuning) {
  return feedback.left_touch > tuning.touch_threshold ||
         feedback.right_touch > tuning.touch_threshold;
}

namespace {

// Where the hand was when the failed primitive began: at the end of the action's previous ARM
// primitive or, for its first, at GRASP-HEIGHT (the carrying actions start where GRASP left
// the hand; only the height is known, so `height_only`).
struct MotionStart {
  Vec3 position{0, 0, 0};
  bool height_only = false;
};

MotionStart StartOfFailedPrimitive(const AnalysisInput& input) {
  for (std::size_t i = input.replies.size() - 1; i-- > 0;) {
    const PrimitiveReply& earlier = input.replies[i];
    if (IsEyePrimitive(earlier.request.kind)) continue;
    return {earlier.arm.hand.position, false};
  }
  return {{0, 0, input.world.hand().grasp_height}, true};
}

double Displacement(const Vec3& end, const MotionStart& start) {
  return start.height_only ? std::fabs(end[2] - start.position[2]) : Norm(end - start.position);
}

// How far the hand can rise from `start` holding an object that stays on its support: the
// pads slide up its sides until the fingertips pass its believed top (m; 0 when they start
// above it or the call names no object).
double GripSlip(const AnalysisInput& input, const MotionStart& start, const ActionTuning& tuning) {
  const ObjectDescriptor* object =
      input.call.args.empty() ? nullptr : input.world.FindObject(input.call.args[0]);
  if (object == nullptr) return 0;
  const double fingertips = start.position[2] - tuning.fingertip_beyond_grasp;
  return std::max(0.0, object->support_level + object->height - fingertips);
}

}  // namespace

std::string Millimetres(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
  return buffer;
}

std::string Radians(double radians) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f rad", radians);
  return buffer;
}

std::string HeldMotion::Describe() const {
  return std::string("SATURATION; touch sensors ") + (touch ? "active" : "inactive") +
         "; the hand " + (moved ? "moved" : "has not moved") + " (" + Millimetres(displacement) +
         (moved ? " > " : " <= ") + Millimetres(slip_allowance) + " the grip can slip)";
}

HeldMotion ReadHeldMotion(const PrimitiveReply& reply, const AnalysisInput& input,
                          const ActionTuning& tuning) {
  const MotionStart start = StartOfFailedPrimitive(input);
  HeldMotion held;
  held.touch = TouchFelt(reply.arm, tuning);
  held.slip_allowance = std::max(tuning.unmoved_tolerance, GripSlip(input, start, tuning));
  held.displacement = Displacement(reply.arm.hand.position, start);
  held.moved = held.displacement > held.slip_allowance;
  return held;
}

}  // namespace mend::core
