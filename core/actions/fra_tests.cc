#include "core/actions/fra_tests.h"

#include <cmath>
#include <cstdio>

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

bool Pesv(const ArmFeedback& feedback, const ActionTuning& tuning) {
  return std::fabs(PositionErrorAlongSliding(feedback)) > tuning.pesv_tolerance;
}

bool NearDestination(const ArmFeedback& feedback, const Vec3& destination,
                     const ActionTuning& tuning) {
  return Norm(feedback.hand.position - destination) <= tuning.near_destination_tolerance;
}

bool TouchFelt(const ArmFeedback& feedback, const ActionTuning& tuning) {
  return feedback.left_touch > tuning.touch_threshold ||
         feedback.right_touch > tuning.touch_threshold;
}

bool HandMoved(const AnalysisInput& input, const ActionTuning& tuning) {
  const PrimitiveReply* failed = FailedReply(input);
  if (failed == nullptr) return false;
  const Vec3& end = failed->arm.hand.position;
  for (std::size_t i = input.replies.size() - 1; i-- > 0;) {
    const PrimitiveReply& earlier = input.replies[i];
    if (IsEyePrimitive(earlier.request.kind)) continue;
    return Norm(end - earlier.arm.hand.position) > tuning.unmoved_tolerance;
  }
  return std::fabs(end[2] - input.world.hand().grasp_height) > tuning.unmoved_tolerance;
}

std::string Millimetres(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
  return buffer;
}

std::string HeldMotion::Describe() const {
  return std::string("SATURATION; touch sensors ") + (touch ? "active" : "inactive") +
         "; the hand " + (moved ? "moved" : "has not moved");
}

HeldMotion ReadHeldMotion(const PrimitiveReply& reply, const AnalysisInput& input,
                          const ActionTuning& tuning) {
  return {TouchFelt(reply.arm, tuning), HandMoved(input, tuning)};
}

}  // namespace mend::core
