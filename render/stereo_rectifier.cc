#include "render/stereo_rectifier.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mend::render {

using core::operator+;
using core::operator-;
using core::operator*;

namespace {

// OpenCV's camera axes (x right, y down, z forward) in world coordinates, as the columns of
// the returned world-from-camera rotation.
cv::Matx33d OpenCvRotation(const CameraPose& pose) {
  const auto& r = pose.xmat;
  return {r[0], -r[1], -r[2], r[3], -r[4], -r[5], r[6], -r[7], -r[8]};
}

cv::Matx33d Intrinsics(const PinholeCamera& camera) {
  return {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
}

cv::Vec3d Column(const cv::Matx33d& m, int j) {
  return {m(0, j), m(1, j), m(2, j)};
}

bool NearIdentity(const cv::Matx33d& m) {
  return cv::norm(m - cv::Matx33d::eye(), cv::NORM_INF) < 1e-9;
}

bool SameIntrinsics(const PinholeCamera& a, const PinholeCamera& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy;
}

cv::Mat Wrap(const CameraImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<unsigned char*>(image.rgb.data()));
}

}  // namespace

RectifiedPair Rectify(const StereoPair& pair) {
  const PinholeCamera& left = pair.left_camera;
  const PinholeCamera& right = pair.right_camera;
  const core::Vec3 base = right.pose.position - left.pose.position;
  RectifiedPair rectified;
  rectified.baseline = core::Norm(base);
  const cv::Matx33d rotation_left = OpenCvRotation(left.pose);
  const cv::Matx33d rotation_right = OpenCvRotation(right.pose);
  // the common frame: x along the baseline, z the mean optical axis made orthogonal to it
  const cv::Vec3d x = cv::Vec3d(base[0], base[1], base[2]) / rectified.baseline;
  cv::Vec3d z = Column(rotation_left, 2) + Column(rotation_right, 2);
  z = cv::normalize(z - z.dot(x) * x);
  const cv::Vec3d y = z.cross(x);
  const cv::Matx33d common(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);

  rectified.camera = left;
  rectified.camera.pose.xmat = {x[0], -y[0], -z[0], x[1], -y[1], -z[1], x[2], -y[2], -z[2]};
  const cv::Matx33d to_left = common.t() * rotation_left;
  const cv::Matx33d to_right = common.t() * rotation_right;
  if (NearIdentity(to_left) && NearIdentity(to_right) && SameIntrinsics(left, right)) {
    rectified.left = Wrap(pair.left);
    rectified.right = Wrap(pair.right);
    return rectified;
  }
  // pixel of a camera -> its ray -> the common frame -> the rectified pixel
  const cv::Matx33d k = Intrinsics(left);
  const cv::Size size(left.width, left.height);
  rectified.warped = true;
  rectified.left_homography = k * to_left * Intrinsics(left).inv();
  rectified.right_homography = k * to_right * Intrinsics(right).inv();
  cv::warpPerspective(Wrap(pair.left), rectified.left, rectified.left_homography, size,
                      cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::warpPerspective(Wrap(pair.right), rectified.right, rectified.right_homography, size,
                      cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return rectified;
}

core::Vec3 PointFromDisparity(const RectifiedPair& rectified, double u, double v,
                              double disparity) {
  return BackProject(rectified.camera, u, v, rectified.camera.fx * rectified.baseline / disparity);
}

}  // namespace mend::render
