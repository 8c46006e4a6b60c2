// Stereo capture: RGB (and, for MEND's own predictions, metric depth) from both head cameras, with
// the calibration the EYE believes (intrinsics from the model, extrinsics from the nominal head
// pose).
#ifndef MEND_RENDER_STEREO_CAPTURE_H_
#define MEND_RENDER_STEREO_CAPTURE_H_

#include <array>

#include "render/camera_model.h"
#include "render/camera_renderer.h"

namespace mend::render {

// Which cameras form the pair and at what size.
struct StereoRig {
  int left = -1;  // camera ids
  int right = -1;
  int width = 320;
  int height = 240;
};

// One capture. `left_camera` / `right_camera` are the calibration (what the EYE believes),
// which differs from the pose that rendered the images when the head is miscalibrated.
struct StereoPair {
  CameraImage left;
  CameraImage right;
  PinholeCamera left_camera;
  PinholeCamera right_camera;
};

// Renders both cameras of `rig` in the state of `scene`. The calibration comes from the
// model and `calibration` (mjData posed as the EYE believes: after mj_kinematics, head at
// its commanded angles). With `true_poses`, the images are rendered from those camera poses
// instead (left, right): the physical cameras are not where the calibration says. `frame`
// says what both renders draw and read back (the depth, the bodies left out, the window:
// the same in both images, whose calibrations then describe the window's pixels).
StereoPair CaptureStereo(CameraRenderer* renderer, mjData* scene, const mjData* calibration,
                         const StereoRig& rig,
                         const std::array<CameraPose, 2>* true_poses = nullptr,
                         const FrameOptions& frame = {});

}  // namespace mend::render

#endif  // MEND_RENDER_STEREO_CAPTURE_H_
