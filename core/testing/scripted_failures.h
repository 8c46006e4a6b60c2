// Error sources placed on chosen primitives, around the scripted ARM and EYE: the n-th MOVETO
// fails (through the scripted ARM's own fault, so the hand really ends off target), and
// LOCATE-RELATIVE-TO-HAND can carry an error of its own (thesis 4.6.3's anomaly). What MEND
// sees stays feedback; the truth stays in the scripted world.
#ifndef MEND_CORE_TESTING_SCRIPTED_FAILURES_H_
#define MEND_CORE_TESTING_SCRIPTED_FAILURES_H_

#include <map>
#include <string>
#include <utility>

#include "core/operative/arm_unit.h"
#include "core/operative/eye_unit.h"
#include "core/testing/scripted_arm.h"

namespace mend::core::testing {

// An ArmUnit that forwards to a ScriptedArm and arms its FailNextMove before chosen MOVETOs.
class FaultyArm : public ArmUnit {
 public:
  // Forwards to `arm` (not owned).
  explicit FaultyArm(ScriptedArm* arm) : arm_(arm) {}

  // The `n`-th MOVETO through this arm (1 = the first) ends `offset` from its target and
  // answers `completion`; a bump onto an object still answers SATURATION.
  void FailMove(int n, Completion completion, const Vec3& offset = {0, 0, 0}) {
    faults_[n] = {completion, offset};
  }

  // The ArmUnit primitives, forwarded.
  ArmFeedback MoveTo(const HandFrame& target) override;
  ArmFeedback Separate(double width) override { return arm_->Separate(width); }
  ArmFeedback CloseUntilTouch() override { return arm_->CloseUntilTouch(); }
  ArmFeedback Grasp() override { return arm_->Grasp(); }
  ArmFeedback Sense() override { return arm_->Sense(); }
  double MaxSeparation() const override { return arm_->MaxSeparation(); }

  // MOVETOs forwarded so far.
  int moves() const { return moves_; }

 private:
  ScriptedArm* arm_;
  std::map<int, std::pair<Completion, Vec3>> faults_;
  int moves_ = 0;
};

// An EyeUnit that forwards to another and adds an error to LOCATE-RELATIVE-TO-HAND's answers.
class FaultyEye : public EyeUnit {
 public:
  // Forwards to `eye` (not owned).
  explicit FaultyEye(EyeUnit* eye) : eye_(eye) {}

  // Every LOCATE-RELATIVE-TO-HAND answer is `bias` off (location and support level).
  void SetRelativeToHandBias(const Vec3& bias) { relative_bias_ = bias; }

  // The EyeUnit primitives, forwarded.
  LocateResult Locate(const std::string& object) override { return eye_->Locate(object); }
  LocateResult LocateRelativeToHand(const std::string& object) override;

 private:
  EyeUnit* eye_;
  Vec3 relative_bias_{0, 0, 0};
};

}  // namespace mend::core::testing

#endif  // MEND_CORE_TESTING_SCRIPTED_FAILURES_H_
