// A pinhole camera: intrinsics from MuJoCo's vertical fovy, extrinsics from the camera's world
// pose, and the projections between pixels, depth and world points (platform.md, "Vision
// facts").
#ifndef MEND_RENDER_CAMERA_MODEL_H_
#define MEND_RENDER_CAMERA_MODEL_H_

#include <array>
#include <optional>

#include "core/operative/vec3.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace mend::render {

// A camera's pose in world coordinates, MuJoCo's convention: `xmat` is row-major and its
// columns are the camera's x (right), y (up) and z (backward) axes; the camera looks along -z.
struct CameraPose {
  core::Vec3 position{0, 0, 0};
  std::array<double, 9> xmat{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

// A camera at `eye` looking at `target` with the world's z up in the image (MuJoCo's camera
// axes: x right, y up, looking along -z). `eye` must not be straight above `target`.
CameraPose LookAt(const core::Vec3& eye, const core::Vec3& target);

// Intrinsics (pixels) and extrinsics of one camera at one image size. OpenCV's camera axes
// (x right, y down, z forward) are MuJoCo's camera (x, -y, -z).
struct PinholeCamera {
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  CameraPose pose;
};

// The pose of camera `camera` in `data` (after mj_kinematics).
CameraPose CameraPoseOf(const mjData* data, int camera);

// The camera `camera` of `model` at width x height, posed as in `data`:
// f = (H/2)/tan(fovy/2), cx = (W-1)/2, cy = (H-1)/2.
PinholeCamera CameraFromModel(const mjModel* model, const mjData* data, int camera, int width,
                              int height);

// The world point seen at pixel (u, v) (column, row from the top) at `depth` metres along the
// optical axis.
core::Vec3 BackProject(const PinholeCamera& camera, double u, double v, double depth);

// The pixel (u, v) where world point `point` projects, or nothing if it is behind the camera.
std::optional<std::array<double, 2>> Project(const PinholeCamera& camera, const core::Vec3& point);

// `point` in the camera's OpenCV frame (x right, y down, z forward; metres).
core::Vec3 ToCameraFrame(const CameraPose& pose, const core::Vec3& point);

}  // namespace mend::render

#endif  // MEND_RENDER_CAMERA_MODEL_H_
