#include "render/hand_locator.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "render/template_match.h"
#include "render/triangulation.h"

namespace mend::render {

using core::operator+;
using core::operator-;
using core::operator*;

namespace {

// The grey levels of `image`, smoothed.
cv::Mat Gray(const CameraImage& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<unsigned char*>(image.rgb.data()));
  cv::Mat gray, smooth;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  // the hand's parts are a few pixels wide: smooth them so that a sub-pixel misalignment
  // does not swamp the score
  cv::GaussianBlur(gray, smooth, cv::Size(0, 0), 1.5);
  return smooth;
}

// Pixels of the predicted image whose 3-D point (from the prediction's own depth) lies within
// `radius` of `centre`, and the mean of those points.
cv::Mat PixelsNear(const CameraImage& expected, const PinholeCamera& camera,
                   const core::Vec3& centre, double radius, core::Vec3* mean) {
  cv::Mat mask = cv::Mat::zeros(expected.height, expected.width, CV_8U);
  core::Vec3 sum{0, 0, 0};
  int count = 0;
  for (int row = 0; row < expected.height; ++row) {
    for (int col = 0; col < expected.width; ++col) {
      const core::Vec3 p =
          BackProject(camera, col, row, expected.depth[row * expected.width + col]);
      if (core::Norm(p - centre) >= radius) continue;
      mask.at<unsigned char>(row, col) = 255;
      sum = sum + p;
      ++count;
    }
  }
  *mean = count > 0 ? (1.0 / count) * sum : centre;
  return mask;
}

// The hand as one image of the prediction shows it: its pixels and their mean 3-D point.
struct Predicted {
  cv::Mat mask;
  core::Vec3 centre{};
  int pixels = 0;
};

}  // namespace

HandOffset MeasureHandOffset(const StereoPair& seen, const StereoPair& expected,
                             const core::Vec3& hand, const HandLocatorOptions& options) {
  HandOffset result;
  const CameraImage* seen_images[2] = {&seen.left, &seen.right};
  const CameraImage* expected_images[2] = {&expected.left, &expected.right};
  const PinholeCamera* cameras[2] = {&expected.left_camera, &expected.right_camera};
  Predicted predicted[2];
  std::array<double, 2> shifts[2];
  for (int i = 0; i < 2; ++i) {
    predicted[i].mask =
        PixelsNear(*expected_images[i], *cameras[i], hand, options.radius, &predicted[i].centre);
    predicted[i].pixels = cv::countNonZero(predicted[i].mask);
    if (predicted[i].pixels < options.min_pixels) {
      result.why = "the hand is not (fully) in view of both cameras";
      return result;
    }
    const int search =
        std::max(2, static_cast<int>(std::ceil(options.search_rad * cameras[i]->fy)));
    const std::optional<cv::Point2d> shift = MatchMaskedTemplate(
        Gray(*seen_images[i]), Gray(*expected_images[i]), predicted[i].mask, search);
    if (!shift) {
      result.why = "the hand is not (fully) in view of both cameras";
      return result;
    }
    shifts[i] = {shift->x, shift->y};
  }
  // one point of the hand (its predicted centre in the left image) as both images show it
  const core::Vec3& centre = predicted[0].centre;
  const auto left = Project(expected.left_camera, centre);
  const auto right = Project(expected.right_camera, centre);
  if (!left || !right) {
    result.why = "the hand is behind the cameras";
    return result;
  }
  const core::Vec3 believed =
      Triangulate(expected.left_camera, *left, expected.right_camera, *right);
  const core::Vec3 observed =
      Triangulate(expected.left_camera, {(*left)[0] + shifts[0][0], (*left)[1] + shifts[0][1]},
                  expected.right_camera, {(*right)[0] + shifts[1][0], (*right)[1] + shifts[1][1]});
  result.seen = true;
  result.pixels = predicted[0].pixels + predicted[1].pixels;
  result.offset = observed - believed;
  result.left_shift = shifts[0];
  result.right_shift = shifts[1];
  return result;
}

}  // namespace mend::render
