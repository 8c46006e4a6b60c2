// Tests for render/stereo_rectifier.cc, render/contour_stereo.cc, render/triangulation.cc and
// render/template_match.cc on synthetic images (no rendering): rectification puts a point on
// one row in both images and its disparity gives it back, outline edges are matched to a
// small fraction of a pixel, and a masked template is found where it was moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "render/colour_segmenter.h"
#include "render/contour_stereo.h"
#include "render/stereo_rectifier.h"
#include "render/template_match.h"
#include "render/triangulation.h"

namespace mend::render {
namespace {

using core::operator+;
using core::operator-;

PinholeCamera Camera(const core::Vec3& eye, const core::Vec3& target) {
  PinholeCamera camera;
  camera.width = 320;
  camera.height = 240;
  camera.fx = camera.fy = 290;
  camera.cx = 159.5;
  camera.cy = 119.5;
  camera.pose = LookAt(eye, target);
  return camera;
}

StereoPair BlankPair(const PinholeCamera& left, const PinholeCamera& right) {
  StereoPair pair;
  for (CameraImage* image : {&pair.left, &pair.right}) {
    image->width = 320;
    image->height = 240;
    image->rgb.assign(320 * 240 * 3, 90);
  }
  pair.left_camera = left;
  pair.right_camera = right;
  return pair;
}

std::array<double, 2> Apply(const cv::Matx33d& h, const std::array<double, 2>& p) {
  const cv::Vec3d q = h * cv::Vec3d(p[0], p[1], 1);
  return {q[0] / q[2], q[1] / q[2]};
}

TEST(StereoRectifierTest, ParallelCamerasAreUsedAsTheyAre) {
  const PinholeCamera left = Camera({0, 0, 1.2}, {0, 1.5, 0});
  const PinholeCamera right = Camera({0.1, 0, 1.2}, {0.1, 1.5, 0});
  const StereoPair pair = BlankPair(left, right);
  const RectifiedPair rectified = Rectify(pair);
  EXPECT_FALSE(rectified.warped);
  EXPECT_EQ(rectified.left.data, pair.left.rgb.data());  // a view, no copy
  EXPECT_NEAR(rectified.baseline, 0.1, 1e-12);
  // a point's disparity gives it back
  const core::Vec3 point{0.03, 1.4, 0.05};
  const auto l = *Project(left, point), r = *Project(right, point);
  EXPECT_NEAR(l[1], r[1], 1e-9);
  const core::Vec3 back = PointFromDisparity(rectified, l[0], l[1], l[0] - r[0]);
  EXPECT_LT(core::Norm(back - point), 1e-9);
}

TEST(StereoRectifierTest, ConvergingCamerasAreWarpedOntoCommonRows) {
  // toed-in and slightly rolled against each other: rows differ before rectification
  const PinholeCamera left = Camera({0, 0, 1.2}, {0.05, 1.5, 0});
  PinholeCamera right = Camera({0.1, 0.01, 1.21}, {0.02, 1.5, 0.03});
  const StereoPair pair = BlankPair(left, right);
  const RectifiedPair rectified = Rectify(pair);
  ASSERT_TRUE(rectified.warped);
  EXPECT_EQ(rectified.left.size(), cv::Size(320, 240));
  double row_gap_before = 0;
  for (const core::Vec3& point : {core::Vec3{0.0, 1.3, 0.0}, core::Vec3{0.15, 1.5, 0.06},
                                  core::Vec3{-0.1, 1.2, 0.1}, core::Vec3{0.08, 1.7, -0.02}}) {
    const auto l = *Project(left, point), r = *Project(right, point);
    row_gap_before = std::max(row_gap_before, std::abs(l[1] - r[1]));
    const auto a = Apply(rectified.left_homography, l), b = Apply(rectified.right_homography, r);
    EXPECT_NEAR(a[1], b[1], 1e-6);
    const core::Vec3 back = PointFromDisparity(rectified, a[0], a[1], a[0] - b[0]);
    EXPECT_LT(core::Norm(back - point), 1e-6);
    // and the ray triangulation of the captured pixels agrees
    EXPECT_LT(core::Norm(Triangulate(left, l, right, r) - point), 1e-9);
  }
  EXPECT_GT(row_gap_before, 1.0);
}

// A rectified pair showing a quadrilateral of colour `object` on `ground`, its left and right
// edges at columns start(v) and end(v) in the left image and `disparity` less in the right;
// each pixel mixes the two colours by the fraction of it the object covers.
RectifiedPair Quadrilateral(double disparity, cv::Vec3b object, cv::Vec3b ground) {
  RectifiedPair rectified;
  rectified.camera = Camera({0, 0, 1.2}, {0, 1.5, 0});
  rectified.baseline = 0.1;
  auto start = [](double v) { return 120.3 + 0.35 * (v - 80); };
  auto end = [](double v) { return 151.8 + 0.1 * (v - 80); };
  for (cv::Mat* image : {&rectified.left, &rectified.right}) {
    const double shift = image == &rectified.left ? 0 : disparity;
    *image = cv::Mat(240, 320, CV_8UC3, ground);
    for (int v = 80; v < 140; ++v) {
      for (int u = 100; u < 180; ++u) {
        const double a = start(v) - shift, b = end(v) - shift;
        const double covered = std::clamp(std::min(b, u + 0.5) - std::max(a, u - 0.5), 0.0, 1.0);
        cv::Vec3b& pixel = image->at<cv::Vec3b>(v, u);
        for (int c = 0; c < 3; ++c) {
          pixel[c] = static_cast<unsigned char>(
              std::lround(covered * object[c] + (1 - covered) * ground[c]));
        }
      }
    }
  }
  return rectified;
}

TEST(ContourStereoTest, OutlineEdgesAreMatchedToATenthOfAPixel) {
  const cv::Vec3b object(210, 80, 25), ground(150, 125, 100);
  const RectifiedPair rectified = Quadrilateral(12.37, object, ground);
  const ColourClass colour = SaturatedColourClass({210 / 255.0, 80 / 255.0, 25 / 255.0});
  const auto left = LargestBlob(SegmentColour(rectified.left, colour), 10);
  const auto right = LargestBlob(SegmentColour(rectified.right, colour), 10);
  ASSERT_TRUE(left && right);
  const std::vector<ContourPoint> points = MatchContours(rectified, *left, *right);
  // both ends of every row but the first and last (their slope is unknown)
  EXPECT_GE(points.size(), 2u * 56);
  int left_ends = 0;
  for (const ContourPoint& p : points) {
    EXPECT_NEAR(p.disparity, 12.37, 0.1) << "row " << p.v;
    const double edge = p.left_end ? 120.3 + 0.35 * (p.v - 80) : 151.8 + 0.1 * (p.v - 80);
    EXPECT_NEAR(p.u, edge, 0.1) << "row " << p.v;
    const double depth = 290 * 0.1 / p.disparity;
    EXPECT_NEAR(ToCameraFrame(rectified.camera.pose, p.world)[2], depth, 1e-9);
    left_ends += p.left_end;
  }
  EXPECT_EQ(2 * left_ends, static_cast<int>(points.size()));
}

TEST(ContourStereoTest, AnEdgeWithoutContrastIsNotMatched) {
  // the object's colour barely differs from the ground's: no edge can be placed
  const RectifiedPair rectified = Quadrilateral(12.37, {210, 80, 25}, {200, 85, 30});
  const ColourClass colour = SaturatedColourClass({210 / 255.0, 80 / 255.0, 25 / 255.0});
  cv::Mat everything(240, 320, CV_8U, cv::Scalar(0));
  everything(cv::Rect(110, 80, 50, 60)).setTo(255);
  const auto left = LargestBlob(everything, 10);
  ASSERT_TRUE(left);
  EXPECT_TRUE(MatchContours(rectified, *left, *left).empty());
}

TEST(TemplateMatchTest, FindsAMovedTemplateToAFractionOfAPixel) {
  // a smooth random texture, and the same moved by (3.4, -2.2) pixels
  cv::Mat noise(240, 320, CV_32F), expected, seen;
  cv::RNG rng(12345);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.5);
  cv::normalize(noise, noise, 20, 235, cv::NORM_MINMAX);
  const cv::Matx23d move(1, 0, 3.4, 0, 1, -2.2);
  cv::Mat moved;
  cv::warpAffine(noise, moved, move, noise.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  noise.convertTo(expected, CV_8U);
  moved.convertTo(seen, CV_8U);
  cv::Mat mask(240, 320, CV_8U, cv::Scalar(0));
  cv::circle(mask, {150, 110}, 25, cv::Scalar(255), cv::FILLED);
  for (int search : {5, 20}) {  // directly, and coarse to fine
    const auto shift = MatchMaskedTemplate(seen, expected, mask, search);
    ASSERT_TRUE(shift.has_value()) << search;
    EXPECT_NEAR(shift->x, 3.4, 0.15) << search;
    EXPECT_NEAR(shift->y, -2.2, 0.15) << search;
  }
  // an empty template matches nothing
  EXPECT_FALSE(MatchMaskedTemplate(seen, expected, cv::Mat::zeros(240, 320, CV_8U), 20));
}

}  // namespace
}  // namespace mend::render
