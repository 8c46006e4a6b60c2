// Rectification of a stereo pair with the calibration the EYE believes: both images
// re-projected onto one image plane parallel to the baseline, so that a point appears on the
// same row in both and its depth follows from the column difference (the disparity) alone.
#ifndef MEND_RENDER_STEREO_RECTIFIER_H_
#define MEND_RENDER_STEREO_RECTIFIER_H_

#include <opencv2/core.hpp>

#include "core/operative/vec3.h"
#include "render/camera_model.h"
#include "render/stereo_capture.h"

namespace mend::render {

// The rectified pair. Both rectified cameras have `camera`'s intrinsics and orientation; the
// right one sits `baseline` metres along the left one's x axis.
struct RectifiedPair {
  cv::Mat left, right;   // RGB (CV_8UC3); views of the captured pixels when `warped` is false
  PinholeCamera camera;  // the rectified left camera
  double baseline = 0;   // m
  bool warped = false;   // false: the calibrated cameras were parallel already, no resampling
  // captured pixel (column, row, 1) -> rectified pixel, per camera (identity when not warped)
  cv::Matx33d left_homography = cv::Matx33d::eye(), right_homography = cv::Matx33d::eye();
};

// Rectifies `pair` through its calibration (pair.left_camera, pair.right_camera): the common
// rotation has x along the baseline and z the mean of the optical axes, the intrinsics are
// the left camera's. Where the cameras are already parallel (rotations equal to 1e-9) the
// images are used as they are; otherwise each is warped by its rectifying homography
// (bilinear). The pixels of `pair` must outlive the result.
RectifiedPair Rectify(const StereoPair& pair);

// The world point seen at rectified pixel (u, v) of the left image with disparity
// `disparity` (left column minus right column, > 0).
core::Vec3 PointFromDisparity(const RectifiedPair& rectified, double u, double v, double disparity);

}  // namespace mend::render

#endif  // MEND_RENDER_STEREO_RECTIFIER_H_
