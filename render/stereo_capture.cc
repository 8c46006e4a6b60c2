#include "render/stereo_capture.h"

namespace mend::render {
namespace {

// The camera whose image is `window` of `camera`'s: the same focal lengths, the principal
// point moved with the window's corner.
PinholeCamera Windowed(PinholeCamera camera, const PixelWindow& window) {
  camera.width = window.width;
  camera.height = window.height;
  camera.cx -= window.x;
  camera.cy -= window.y;
  return camera;
}

}  // namespace

StereoPair CaptureStereo(CameraRenderer* renderer, mjData* scene, const mjData* calibration,
                         const StereoRig& rig, const std::array<CameraPose, 2>* true_poses,
                         const FrameOptions& frame) {
  StereoPair pair;
  pair.left = renderer->Render(scene, rig.left, rig.width, rig.height,
                               true_poses ? &(*true_poses)[0] : nullptr, frame);
  pair.right = renderer->Render(scene, rig.right, rig.width, rig.height,
                                true_poses ? &(*true_poses)[1] : nullptr, frame);
  pair.left_camera =
      CameraFromModel(renderer->model(), calibration, rig.left, rig.width, rig.height);
  pair.right_camera =
      CameraFromModel(renderer->model(), calibration, rig.right, rig.width, rig.height);
  if (frame.window) {
    pair.left_camera = Windowed(pair.left_camera, *frame.window);
    pair.right_camera = Windowed(pair.right_camera, *frame.window);
  }
  return pair;
}

}  // namespace mend::render
