#include "core/testing/scripted_failures.h"

namespace mend::core::testing {

ArmFeedback FaultyArm::MoveTo(const HandFrame& target) {
  const auto fault = faults_.find(++moves_);
  if (fault != faults_.end()) arm_->FailNextMove(fault->second.first, fault->second.second);
  return arm_->MoveTo(target);
}

LocateResult FaultyEye::LocateRelativeToHand(const std::string& object) {
  LocateResult result = eye_->LocateRelativeToHand(object);
  if (result.completion == Completion::kCompleted) {
    result.location = result.location + relative_bias_;
    result.support_level += relative_bias_[2];
  }
  return result;
}

}  // namespace mend::core::testing
