// What the ARM tells MEND after a primitive: feedback only, never simulator ground truth.
#ifndef MEND_CORE_OPERATIVE_ARM_FEEDBACK_H_
#define MEND_CORE_OPERATIVE_ARM_FEEDBACK_H_

#include <string>
#include <vector>

#include "core/operative/completion.h"
#include "core/operative/hand_frame.h"

namespace mend::core {

// The six arm joints in order; the names are the MJCF joint names (mjcf/README.md).
inline constexpr int kArmJoints = 6;

struct ArmFeedback {
  Completion completion = Completion::kCompleted;
  // Potentiometer readings of the six arm joints (rad, the boom in m): true angle + pot error.
  std::vector<double> joint_angles;
  // The hand frame computed from those readings: the position in *hand coordinates*.
  HandFrame hand;
  // The destination the primitive was asked to reach (MOVETO) or the current frame (others).
  HandFrame planned;
  // Inner finger pad touch sensors (N). Left = the finger in the sliding-vector direction.
  double left_touch = 0;
  double right_touch = 0;
  // Distance between the inner finger pads, from the finger potentiometers (m).
  double finger_separation = 0;
  // MOVETO only: the end pose from the readings is farther from `planned` than the ARM's
  // tolerance. Set with kToleranceExceeded, and also with kSaturation when a stopped move
  // ended out of tolerance (the thesis's "SATURATION and TOLERANCE-EXCEEDED", 4.6.2).
  bool tolerance_exceeded = false;
  // Actuators that sat at their force limit during the primitive (MJCF actuator names).
  std::vector<std::string> saturated;
  // Free text for traces, e.g. which actuator saturated and for how long.
  std::string detail;
};

}  // namespace mend::core

#endif  // MEND_CORE_OPERATIVE_ARM_FEEDBACK_H_
