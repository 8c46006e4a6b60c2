// The ARM operative module as MEND sees it: primitives in, feedback out (thesis 2.5.3).
#ifndef MEND_CORE_OPERATIVE_ARM_UNIT_H_
#define MEND_CORE_OPERATIVE_ARM_UNIT_H_

#include "core/operative/arm_feedback.h"
#include "core/operative/hand_frame.h"

namespace mend::core {

// Implemented by sim::MujocoArm (physics) and by scripted modules in tests.
class ArmUnit {
 public:
  virtual ~ArmUnit() = default;

  // MOVETO(frame): move the hand to `target`; guarded (stops on SATURATION) and checked
  // against the potentiometer-derived pose (TOLERANCE-EXCEEDED).
  virtual ArmFeedback MoveTo(const HandFrame& target) = 0;

  // SEPARATE(width): open or close the fingers to a pad separation of `width` metres.
  virtual ArmFeedback Separate(double width) = 0;

  // SEPARATE specialisation: close until either touch sensor fires (or fully closed).
  virtual ArmFeedback CloseUntilTouch() = 0;

  // SEPARATE specialisation: close until touch, then keep squeezing briefly.
  virtual ArmFeedback Grasp() = 0;

  // Read the feedback without moving.
  virtual ArmFeedback Sense() = 0;

  // The widest finger separation the hand can open to (m).
  virtual double MaxSeparation() const = 0;
};

}  // namespace mend::core

#endif  // MEND_CORE_OPERATIVE_ARM_UNIT_H_
