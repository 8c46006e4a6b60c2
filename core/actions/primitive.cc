#include "core/actions/primitive.h"

#include <cstdio>

namespace mend::core {
namespace {

std::string Fixed(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  return buffer;
}

std::string FormatFrame(const HandFrame& frame) {
  return "position " + FormatVec3(frame.position) + " approach " + FormatVec3(frame.approach) +
         " sliding " + FormatVec3(frame.sliding);
}

}  // namespace

std::string_view PrimitiveName(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::kMoveTo:
      return "MOVETO";
    case PrimitiveKind::kSeparate:
      return "SEPARATE";
    case PrimitiveKind::kCloseUntilTouch:
      return "CLOSE-UNTIL-TOUCH";
    case PrimitiveKind::kGrasp:
      return "GRASP";
    case PrimitiveKind::kSense:
      return "SENSE";
    case PrimitiveKind::kLocate:
      return "LOCATE";
    case PrimitiveKind::kLocateRelativeToHand:
      return "LOCATE-RELATIVE-TO-HAND";
  }
  return "SENSE";
}

bool IsEyePrimitive(PrimitiveKind kind) {
  return kind == PrimitiveKind::kLocate || kind == PrimitiveKind::kLocateRelativeToHand;
}

std::string FormatVec3(const Vec3& v) {
  return "(" + Fixed(v[0]) + ", " + Fixed(v[1]) + ", " + Fixed(v[2]) + ")";
}

std::string Describe(const Primitive& primitive) {
  std::string text = IsEyePrimitive(primitive.kind) ? "(EYE " : "(ARM ";
  text += PrimitiveName(primitive.kind);
  if (primitive.kind == PrimitiveKind::kMoveTo) text += " " + FormatFrame(primitive.frame);
  if (primitive.kind == PrimitiveKind::kSeparate) text += " " + Fixed(primitive.width);
  if (IsEyePrimitive(primitive.kind)) text += " " + primitive.object;
  return text + ")";
}

std::string Describe(const PrimitiveReply& reply) {
  const bool eye = IsEyePrimitive(reply.request.kind);
  std::string text = eye ? "[EYE " : "[ARM ";
  text += std::string(CompletionName(reply.completion)) + "]";
  if (eye) {
    const LocateResult& r = reply.eye;
    text += " " + reply.request.object + " location " + FormatVec3(r.location) + " width " +
            Fixed(r.width) + " height " + Fixed(r.height) + " support " + Fixed(r.support_level);
    if (!r.detail.empty()) text += " (" + r.detail + ")";
    return text;
  }
  const ArmFeedback& f = reply.arm;
  text += " hand " + FormatVec3(f.hand.position) + " separation " + Fixed(f.finger_separation) +
          " touch L " + Fixed(f.left_touch) + " R " + Fixed(f.right_touch);
  for (const std::string& name : f.saturated) text += " saturated " + name;
  if (!f.detail.empty()) text += " (" + f.detail + ")";
  return text;
}

PrimitiveReply SendPrimitive(const Primitive& primitive, ArmUnit& arm, EyeUnit& eye) {
  PrimitiveReply reply;
  reply.request = primitive;
  switch (primitive.kind) {
    case PrimitiveKind::kMoveTo:
      reply.arm = arm.MoveTo(primitive.frame);
      break;
    case PrimitiveKind::kSeparate:
      reply.arm = arm.Separate(primitive.width);
      break;
    case PrimitiveKind::kCloseUntilTouch:
      reply.arm = arm.CloseUntilTouch();
      break;
    case PrimitiveKind::kGrasp:
      reply.arm = arm.Grasp();
      break;
    case PrimitiveKind::kSense:
      reply.arm = arm.Sense();
      break;
    case PrimitiveKind::kLocate:
      reply.eye = eye.Locate(primitive.object);
      break;
    case PrimitiveKind::kLocateRelativeToHand:
      reply.eye = eye.LocateRelativeToHand(primitive.object);
      break;
  }
  reply.completion = IsEyePrimitive(primitive.kind) ? reply.eye.completion : reply.arm.completion;
  return reply;
}

}  // namespace mend::core
