// Primitives: what ACTION-INTERPRETER asks the operative modules to do (MOVETO, SEPARATE and
// its specialisations, LOCATE), and what comes back, in the thesis's message notation.
#ifndef MEND_CORE_ACTIONS_PRIMITIVE_H_
#define MEND_CORE_ACTIONS_PRIMITIVE_H_

#include <string>
#include <string_view>

#include "core/operative/arm_feedback.h"
#include "core/operative/arm_unit.h"
#include "core/operative/eye_unit.h"
#include "core/operative/hand_frame.h"

namespace mend::core {

enum class PrimitiveKind {
  kMoveTo,                // ARM MOVETO(frame)
  kSeparate,              // ARM SEPARATE(width)
  kCloseUntilTouch,       // ARM SEPARATE until touch
  kGrasp,                 // ARM SEPARATE until touch, then squeeze
  kSense,                 // ARM read feedback only
  kLocate,                // EYE LOCATE(object)
  kLocateRelativeToHand,  // EYE LOCATE-RELATIVE-TO-HAND(object)
};

struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kSense;
  HandFrame frame;     // kMoveTo
  double width = 0;    // kSeparate (m)
  std::string object;  // kLocate, kLocateRelativeToHand

  // One constructor per primitive kind.
  static Primitive MoveTo(const HandFrame& frame) { return {PrimitiveKind::kMoveTo, frame, 0, {}}; }
  static Primitive Separate(double width) { return {PrimitiveKind::kSeparate, {}, width, {}}; }
  static Primitive CloseUntilTouch() { return {PrimitiveKind::kCloseUntilTouch, {}, 0, {}}; }
  static Primitive Grasp() { return {PrimitiveKind::kGrasp, {}, 0, {}}; }
  static Primitive Sense() { return {PrimitiveKind::kSense, {}, 0, {}}; }
  static Primitive Locate(std::string object) {
    return {PrimitiveKind::kLocate, {}, 0, std::move(object)};
  }
  static Primitive LocateRelativeToHand(std::string object) {
    return {PrimitiveKind::kLocateRelativeToHand, {}, 0, std::move(object)};
  }
};

// The operative module's answer: ARM feedback or an EYE descriptor, with its completion.
struct PrimitiveReply {
  Primitive request;
  ArmFeedback arm;   // for ARM primitives
  LocateResult eye;  // for EYE primitives
  Completion completion = Completion::kCompleted;
};

// "MOVETO", "SEPARATE", "CLOSE-UNTIL-TOUCH", "GRASP", "SENSE", "LOCATE",
// "LOCATE-RELATIVE-TO-HAND".
std::string_view PrimitiveName(PrimitiveKind kind);

// True for the EYE's primitives.
bool IsEyePrimitive(PrimitiveKind kind);

// "(0.500, 0.000, 0.030)".
std::string FormatVec3(const Vec3& v);

// The request as MEND sends it, e.g. "(ARM MOVETO position (0.500, 0.000, 0.030) approach
// (0.000, 0.000, -1.000) sliding (0.000, 1.000, 0.000))" (the thesis's circular brackets).
std::string Describe(const Primitive& primitive);

// The answer as MEND receives it, e.g. "[ARM COMPLETED] hand (…) separation 0.080 touch L 0.0
// R 0.0" (square brackets, sender first).
std::string Describe(const PrimitiveReply& reply);

// Sends `primitive` to the ARM or the EYE and returns its answer.
PrimitiveReply SendPrimitive(const Primitive& primitive, ArmUnit& arm, EyeUnit& eye);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_PRIMITIVE_H_
