// The EYE operative module in physics: LOCATE and LOCATE-RELATIVE-TO-HAND from the rendered
// stereo pair only (no ground truth in the estimate).
#ifndef MEND_SIM_UNITS_MUJOCO_EYE_H_
#define MEND_SIM_UNITS_MUJOCO_EYE_H_

#include <memory>
#include <string>

#include "core/operative/eye_unit.h"
#include "render/camera_renderer.h"
#include "render/hand_locator.h"
#include "render/object_locator.h"
#include "render/stereo_capture.h"
#include "sim/errors/camera_calibration_error.h"
#include "sim/physics/world.h"
#include "sim/units/mujoco_arm.h"

namespace mend::sim {

struct EyeConfig {
  int width = 320;  // image size of the stereo pair
  int height = 240;
  render::RenderOptions render;  // shadows and anti-aliasing off: exact depth, fast
  render::LocatorOptions locator;
  render::HandLocatorOptions hand;
};

// Implements core::EyeUnit on a World. LOCATE segments the object by its colour (the
// rgba of geom <object>_geom: the "distinguishing feature" the thesis allows) in both images
// and fits its descriptor from the depth each camera measures, triangulated through the
// nominal calibration. With a CameraCalibrationError the images come from the true
// (displaced) head, so the estimate carries that persistent bias.
// LOCATE-RELATIVE-TO-HAND also renders what the head would see with the arm where its
// potentiometers say (belief, no objects): the hand's 3-D offset between the two views is
// the eye's error at the hand, and the object is placed relative to the hand.
// Uses the GL context current on the constructing thread (made if there is none,
// render::EnsureThreadGlContext); use it on that thread only.
class MujocoEye : public core::EyeUnit {
 public:
  // `world`, `arm` and `calibration` (may be null: no error) must outlive the eye.
  MujocoEye(World* world, MujocoArm* arm, const CameraCalibrationError* calibration = nullptr,
            const EyeConfig& config = {});
  ~MujocoEye() override;
  MujocoEye(const MujocoEye&) = delete;
  MujocoEye& operator=(const MujocoEye&) = delete;

  core::LocateResult Locate(const std::string& object) override;
  core::LocateResult LocateRelativeToHand(const std::string& object) override;

  // LOCATE with what the images showed (visible-surface centroid, pixel counts).
  render::ObjectEstimate LocateDetailed(const std::string& object);

  // The stereo pair as the head sees it now (true head pose, believed calibration).
  render::StereoPair Capture();

  // What the head would see if the arm were where its potentiometers say and no object
  // were in the scene, through the nominal calibration.
  render::StereoPair CaptureBelief();

  void set_calibration_error(const CameraCalibrationError* calibration) {
    calibration_ = calibration;
  }

 private:
  void UpdateBelief();
  // The colour of `object`'s geom, or a reason why it has none.
  bool ObjectColour(const std::string& object, render::ColourClass* colour, std::string* why);

  World* world_;
  MujocoArm* arm_;
  const CameraCalibrationError* calibration_;
  EyeConfig config_;
  render::StereoRig rig_;
  // this thread's renderer of the scene (not owned), bound to this world's model before each use
  render::CameraRenderer* renderer_ = nullptr;
  render::CameraRenderer* Renderer();
  mjData* belief_ = nullptr;  // the model posed as the robot believes
};

}  // namespace mend::sim

#endif  // MEND_SIM_UNITS_MUJOCO_EYE_H_
