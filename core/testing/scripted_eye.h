// A scripted EYE: LOCATE reports the true pose plus a configurable calibration bias;
// LOCATE-RELATIVE-TO-HAND is accurate when the hand is near the object (thesis 3.4.2).
#ifndef MEND_CORE_TESTING_SCRIPTED_EYE_H_
#define MEND_CORE_TESTING_SCRIPTED_EYE_H_

#include "core/operative/eye_unit.h"
#include "core/testing/scripted_arm.h"
#include "core/testing/scripted_world.h"

namespace mend::core::testing {

class ScriptedEye : public EyeUnit {
 public:
  // Sees `world`; `arm` (optional) tells where the hand is for LOCATE-RELATIVE-TO-HAND.
  explicit ScriptedEye(const ScriptedWorld* world, const ScriptedArm* arm = nullptr)
      : world_(world), arm_(arm) {}

  // The EyeUnit primitives (see core/operative/eye_unit.h).
  LocateResult Locate(const std::string& object) override;
  LocateResult LocateRelativeToHand(const std::string& object) override;

  // LOCATE's location error (camera calibration); LOCATE-RELATIVE-TO-HAND does not have it.
  void SetBias(const Vec3& bias) { bias_ = bias; }
  // The next LOCATE answers NOT-FOUND.
  void HideNext() { hide_next_ = true; }

  int locates() const { return locates_; }

 private:
  LocateResult Describe(const std::string& object, const Vec3& error);

  const ScriptedWorld* world_;
  const ScriptedArm* arm_;
  Vec3 bias_{0, 0, 0};
  bool hide_next_ = false;
  int locates_ = 0;
};

}  // namespace mend::core::testing

#endif  // MEND_CORE_TESTING_SCRIPTED_EYE_H_
