#include "core/testing/scripted_eye.h"

namespace mend::core::testing {

LocateResult ScriptedEye::Describe(const std::string& object, const Vec3& error) {
  ++locates_;
  LocateResult result;
  const ScriptedObject* truth = world_->FindObject(object);
  if (truth == nullptr || hide_next_) {
    hide_next_ = false;
    result.completion = Completion::kNotFound;
    result.detail = object + " is not in view";
    return result;
  }
  result.location = truth->position + error;
  result.grasp_direction = truth->grasp_direction;
  result.orientation = Cross(truth->grasp_direction, {0, 0, 1});
  result.width = truth->width;
  result.height = truth->height;
  result.support_level = truth->bottom() + error[2];
  return result;
}

LocateResult ScriptedEye::Locate(const std::string& object) {
  return Describe(object, bias_);
}

LocateResult ScriptedEye::LocateRelativeToHand(const std::string& object) {
  const ScriptedObject* truth = world_->FindObject(object);
  if (arm_ != nullptr && truth != nullptr &&
      Norm(arm_->true_hand().position - truth->position) > 0.3) {
    LocateResult far;
    far.completion = Completion::kNotFound;
    far.detail = "the hand is not near " + object;
    return far;
  }
  return Describe(object, {0, 0, 0});
}

}  // namespace mend::core::testing
