#include "render/object_locator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "render/colour_segmenter.h"

namespace mend::render {

using core::operator+;
using core::operator-;
using core::operator*;
namespace {

using core::Vec3;

std::string Format(const char* format, double a, double b, double c) {
  char text[128];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t k = static_cast<size_t>(q * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// The unit ray from the camera centre through pixel (u, v), in world coordinates.
Vec3 Ray(const PinholeCamera& camera, double u, double v) {
  const Vec3 p = BackProject(camera, u, v, 1.0) - camera.pose.position;
  return (1.0 / core::Norm(p)) * p;
}

// The midpoint of the shortest segment between the two rays: disparity triangulation.
Vec3 Triangulate(const PinholeCamera& left, const cv::Point2d& l, const PinholeCamera& right,
                 const cv::Point2d& r) {
  const Vec3 a = Ray(left, l.x, l.y), b = Ray(right, r.x, r.y);
  const Vec3 w = left.pose.position - right.pose.position;
  const double ab = core::Dot(a, b), aw = core::Dot(a, w), bw = core::Dot(b, w);
  const double den = 1 - ab * ab;
  const double s = den > 1e-12 ? (ab * bw - aw) / den : 0;
  const double t = den > 1e-12 ? (bw - ab * aw) / den : 0;
  return 0.5 * ((left.pose.position + s * a) + (right.pose.position + t * b));
}

// The heights of the ground ring around `blob` (pixels near it that are not of its colour).
void RingHeights(const CameraImage& image, const PinholeCamera& camera, const Blob& blob,
                 const cv::Mat& colour_mask, const LocatorOptions& options,
                 std::vector<double>* heights) {
  auto disc = [](int r) {
    return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  };
  cv::Mat outer, inner;
  cv::dilate(blob.mask, outer, disc(options.ring_outer_px));
  cv::dilate(blob.mask, inner, disc(options.ring_inner_px));
  cv::Mat ring = outer & ~inner & ~colour_mask;
  for (const Vec3& p : MaskPoints(image, camera, ring)) heights->push_back(p[2]);
}

struct Footprint {
  Vec3 centre;  // z unused
  Vec3 long_axis;
  double length = 0, width = 0;
};

// The minimum-area rectangle around the points' horizontal projection, each dimension grown
// by `growth` (pixel centres lie inside the edges).
Footprint FitFootprint(const std::vector<Vec3>& points, double growth) {
  Vec3 mean{0, 0, 0};
  for (const Vec3& p : points) mean = mean + p;
  mean = (1.0 / points.size()) * mean;
  std::vector<cv::Point2f> xy;
  xy.reserve(points.size());
  for (const Vec3& p : points) {
    xy.emplace_back(static_cast<float>((p[0] - mean[0]) * 1000),
                    static_cast<float>((p[1] - mean[1]) * 1000));
  }
  const cv::RotatedRect rect = cv::minAreaRect(xy);
  Footprint footprint;
  footprint.centre = {mean[0] + rect.center.x / 1000.0, mean[1] + rect.center.y / 1000.0, 0};
  double angle = rect.angle * M_PI / 180.0;
  double a = rect.size.width / 1000.0 + growth, b = rect.size.height / 1000.0 + growth;
  if (b > a) {
    std::swap(a, b);
    angle += M_PI / 2;
  }
  Vec3 axis{std::cos(angle), std::sin(angle), 0};
  if (axis[0] < 0 || (axis[0] == 0 && axis[1] < 0)) axis = -1.0 * axis;
  footprint.long_axis = axis;
  footprint.length = a;
  footprint.width = b;
  return footprint;
}

core::LocateResult NotFound(const std::string& detail) {
  core::LocateResult result;
  result.completion = core::Completion::kNotFound;
  result.detail = detail;
  return result;
}

}  // namespace

ObjectEstimate LocateObject(const StereoPair& pair, const ColourClass& colour,
                            const std::string& name, const LocatorOptions& options) {
  ObjectEstimate estimate;
  const CameraImage* images[2] = {&pair.left, &pair.right};
  const PinholeCamera* cameras[2] = {&pair.left_camera, &pair.right_camera};
  const char* sides[2] = {"left", "right"};
  std::optional<Blob> blobs[2];
  cv::Mat masks[2];
  for (int i = 0; i < 2; ++i) {
    masks[i] = SegmentColour(*images[i], colour);
    blobs[i] = LargestBlob(masks[i], options.min_pixels);
    if (!blobs[i]) {
      estimate.result = NotFound(name + " not seen in the " + sides[i] +
                                 " image (no blob of its colour: out of view or occluded)");
      return estimate;
    }
    if (blobs[i]->touches_border) {
      estimate.result = NotFound(name + " is cut by the border of the " + sides[i] +
                                 " image (partly out of view)");
      return estimate;
    }
  }
  estimate.left_pixels = blobs[0]->area;
  estimate.right_pixels = blobs[1]->area;

  std::vector<Vec3> points;
  std::vector<double> ring;
  for (int i = 0; i < 2; ++i) {
    std::vector<Vec3> seen = MaskPoints(*images[i], *cameras[i], blobs[i]->mask);
    points.insert(points.end(), seen.begin(), seen.end());
    RingHeights(*images[i], *cameras[i], *blobs[i], masks[i], options, &ring);
  }
  Vec3 centroid{0, 0, 0};
  for (const Vec3& p : points) centroid = centroid + p;
  centroid = (1.0 / points.size()) * centroid;
  estimate.visible_centroid = centroid;
  estimate.stereo_centroid =
      Triangulate(pair.left_camera, blobs[0]->centroid, pair.right_camera, blobs[1]->centroid);
  if (core::Norm(estimate.stereo_centroid - centroid) > options.max_disagreement) {
    estimate.result = NotFound(name + ": the blobs in the left and right images do not match");
    return estimate;
  }

  std::vector<double> heights;
  for (const Vec3& p : points) heights.push_back(p[2]);
  const double support = ring.empty() ? Quantile(heights, 0.0) : Quantile(ring, 0.25);
  const double top = Quantile(heights, 0.95);
  const double range = core::Norm(centroid - pair.left_camera.pose.position);
  const Footprint footprint =
      FitFootprint(points, options.edge_growth_px * range / pair.left_camera.fy);

  core::LocateResult& result = estimate.result;
  result.completion = core::Completion::kCompleted;
  result.support_level = support;
  result.height = std::max(0.0, top - support);
  result.location = {footprint.centre[0], footprint.centre[1], support + result.height / 2};
  result.orientation = footprint.long_axis;
  result.grasp_direction = {-footprint.long_axis[1], footprint.long_axis[0], 0};
  result.width = footprint.width;
  result.detail =
      name +
      Format(": centre (%.3f, %.3f, %.3f)", result.location[0], result.location[1],
             result.location[2]) +
      Format(" from %.0f+%.0f pixels; visible-surface centroid (%.3f, ", estimate.left_pixels,
             estimate.right_pixels, centroid[0]) +
      Format("%.3f, %.3f)", centroid[1], centroid[2], 0) +
      Format("; %.3f x %.3f x %.3f m", footprint.length, footprint.width, result.height);
  return estimate;
}

}  // namespace mend::render
