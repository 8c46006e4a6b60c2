// The ids of the named model elements that code relies on (mjcf/README.md lists them).
#ifndef MEND_SIM_PHYSICS_ROBOT_INDEX_H_
#define MEND_SIM_PHYSICS_ROBOT_INDEX_H_

#include <array>
#include <string>

#include "core/operative/arm_feedback.h"

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace mend::sim {

// Arm joints in kinematic order, then the two fingers, then the head.
inline constexpr int kArm =
    core::kArmJoints;  // waist shoulder boom wrist_roll wrist_pitch hand_roll
inline constexpr int kFingerLeft = 6;
inline constexpr int kFingerRight = 7;
inline constexpr int kHeadPan = 8;
inline constexpr int kHeadTilt = 9;
inline constexpr int kServoCount = 10;

// MJCF names of the joints (and, with "_servo" / "pot_" affixes, their actuators and
// potentiometers), in the order above.
extern const std::array<const char*, kServoCount> kJointNames;

struct RobotIndex {
  std::array<int, kServoCount> joint{};     // joint ids
  std::array<int, kServoCount> qpos{};      // qpos addresses
  std::array<int, kServoCount> dof{};       // dof addresses
  std::array<int, kServoCount> actuator{};  // actuator ids (position servos)
  std::array<int, kServoCount - 2> pot{};   // sensor ids of the potentiometers (arm + fingers)
  int touch_left = -1, touch_right = -1;    // sensor ids
  int laser_range = -1;
  int grasp_site = -1, palm_site = -1, touch_left_site = -1, touch_right_site = -1;
  int hand_body = -1, finger_left_body = -1, finger_right_body = -1;
  int eye_left = -1, eye_right = -1, overview = -1;  // camera ids
  std::array<double, kServoCount - 2> home_pose{};   // custom numeric "home_pose"
};

// Resolves every documented name in `model`. Throws ModelError naming `model_path` and
// every missing element with what it is for.
RobotIndex ResolveRobotIndex(const mjModel* model, const std::string& model_path);

// The id of body `name` in `model`, or throws ModelError naming the file and the body.
int RequireBody(const mjModel* model, const std::string& name, const std::string& model_path);

// RequireBody for a rock: its first joint must be a free joint (rocks are placed, pushed and
// lifted through it), or throws ModelError naming the file and the body.
int RequireRock(const mjModel* model, const std::string& name, const std::string& model_path);

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_ROBOT_INDEX_H_
