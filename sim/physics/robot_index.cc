#include "sim/physics/robot_index.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <vector>

#include "sim/physics/model_loader.h"

namespace mend::sim {

const std::array<const char*, kServoCount> kJointNames = {
    "waist",     "shoulder",    "boom",         "wrist_roll", "wrist_pitch",
    "hand_roll", "finger_left", "finger_right", "head_pan",   "head_tilt"};

namespace {

// Collects the names that do not resolve, so one error lists them all.
class Resolver {
 public:
  explicit Resolver(const mjModel* model) : model_(model) {}

  int Need(mjtObj type, const std::string& name, const char* kind, const char* role) {
    int id = mj_name2id(model_, type, name.c_str());
    if (id < 0) missing_.push_back(std::string(kind) + " '" + name + "' (" + role + ")");
    return id;
  }

  const std::vector<std::string>& missing() const { return missing_; }

 private:
  const mjModel* model_;
  std::vector<std::string> missing_;
};

}  // namespace

RobotIndex ResolveRobotIndex(const mjModel* model, const std::string& model_path) {
  RobotIndex index;
  Resolver r(model);
  for (int i = 0; i < kServoCount; ++i) {
    std::string joint = kJointNames[i];
    index.joint[i] = r.Need(mjOBJ_JOINT, joint, "joint", "a robot joint");
    index.actuator[i] = r.Need(mjOBJ_ACTUATOR, joint + "_servo", "actuator", "its position servo");
    if (index.joint[i] >= 0) {
      index.qpos[i] = model->jnt_qposadr[index.joint[i]];
      index.dof[i] = model->jnt_dofadr[index.joint[i]];
    }
    if (i < kServoCount - 2) {
      index.pot[i] = r.Need(mjOBJ_SENSOR, "pot_" + joint, "sensor", "its potentiometer");
    }
  }
  index.touch_left = r.Need(mjOBJ_SENSOR, "touch_left", "sensor", "left inner pad touch sensor");
  index.touch_right = r.Need(mjOBJ_SENSOR, "touch_right", "sensor", "right inner pad touch sensor");
  index.laser_range = r.Need(mjOBJ_SENSOR, "laser_range", "sensor", "the laser rangefinder");
  index.grasp_site = r.Need(mjOBJ_SITE, "grasp_site", "site", "the hand site between the pads");
  index.palm_site = r.Need(mjOBJ_SITE, "palm_site", "site", "the inner face of the palm");
  index.touch_left_site = r.Need(mjOBJ_SITE, "touch_left_site", "site", "left touch sensor volume");
  index.touch_right_site =
      r.Need(mjOBJ_SITE, "touch_right_site", "site", "right touch sensor volume");
  index.hand_body = r.Need(mjOBJ_BODY, "hand", "body", "the palm, last wrist link");
  index.finger_left_body = r.Need(mjOBJ_BODY, "finger_left", "body", "the left finger");
  index.finger_right_body = r.Need(mjOBJ_BODY, "finger_right", "body", "the right finger");
  index.eye_left = r.Need(mjOBJ_CAMERA, "eye_left", "camera", "left stereo camera");
  index.eye_right = r.Need(mjOBJ_CAMERA, "eye_right", "camera", "right stereo camera");
  index.overview = r.Need(mjOBJ_CAMERA, "overview", "camera", "the overview camera");
  int home = r.Need(mjOBJ_NUMERIC, "home_pose", "custom numeric", "the arm's home pose");
  if (home >= 0) {
    if (model->numeric_size[home] != static_cast<int>(index.home_pose.size())) {
      throw ModelError(model_path + ": error: custom numeric 'home_pose' has " +
                       std::to_string(model->numeric_size[home]) + " values, expected " +
                       std::to_string(index.home_pose.size()));
    }
    for (size_t i = 0; i < index.home_pose.size(); ++i) {
      index.home_pose[i] = model->numeric_data[model->numeric_adr[home] + i];
    }
  }
  if (!r.missing().empty()) {
    // the first few: a scene that is not a robot scene at all lacks some fifty
    constexpr size_t kShown = 4;
    const std::vector<std::string>& missing = r.missing();
    std::string message = model_path + ": error: the model lacks ";
    for (size_t i = 0; i < std::min(missing.size(), kShown); ++i) {
      message += (i ? "; " : "") + missing[i];
    }
    if (missing.size() > kShown) {
      message += "; and " + std::to_string(missing.size() - kShown) + " more";
    }
    throw ModelError(message + " (names are listed in mjcf/README.md)");
  }
  return index;
}

int RequireBody(const mjModel* model, const std::string& name, const std::string& model_path) {
  int id = mj_name2id(model, mjOBJ_BODY, name.c_str());
  if (id < 0) {
    throw ModelError(model_path + ": error: the model has no body '" + name + "'");
  }
  return id;
}

int RequireRock(const mjModel* model, const std::string& name, const std::string& model_path) {
  const int body = RequireBody(model, name, model_path);
  const int joint = model->body_jntadr[body];
  if (joint < 0 || model->jnt_type[joint] != mjJNT_FREE) {
    throw ModelError(model_path + ": error: the rock body '" + name +
                     "' has no free joint (<freejoint/>; mjcf/README.md)");
  }
  return body;
}

}  // namespace mend::sim
