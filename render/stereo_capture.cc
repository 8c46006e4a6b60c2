#include "render/stereo_capture.h"

namespace mend::render {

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
  return pair;
}

}  // namespace mend::render
