#include "render/hand_locator.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "render/colour_segmenter.h"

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

// Pixels of `image` whose 3-D point lies within `radius` of `centre`.
cv::Mat PixelsNear(const CameraImage& image, const PinholeCamera& camera, const core::Vec3& centre,
                   double radius) {
  cv::Mat mask = cv::Mat::zeros(image.height, image.width, CV_8U);
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const core::Vec3 p = BackProject(camera, col, row, image.depth[row * image.width + col]);
      if (core::Norm(p - centre) < radius) mask.at<unsigned char>(row, col) = 255;
    }
  }
  return mask;
}

// The sub-pixel offset of a minimum at `at` of the score map, by a parabola per axis.
cv::Point2d Refine(const cv::Mat& score, cv::Point at) {
  auto vertex = [](double a, double b, double c) {
    const double den = a - 2 * b + c;
    return std::abs(den) > 1e-12 ? 0.5 * (a - c) / den : 0.0;
  };
  double dx = 0, dy = 0;
  if (at.x > 0 && at.x < score.cols - 1) {
    dx = vertex(score.at<float>(at.y, at.x - 1), score.at<float>(at.y, at.x),
                score.at<float>(at.y, at.x + 1));
  }
  if (at.y > 0 && at.y < score.rows - 1) {
    dy = vertex(score.at<float>(at.y - 1, at.x), score.at<float>(at.y, at.x),
                score.at<float>(at.y + 1, at.x));
  }
  return {at.x + std::clamp(dx, -0.5, 0.5), at.y + std::clamp(dy, -0.5, 0.5)};
}

// The sum of squared grey-level differences between the masked template (`box` of
// `expected`) and `seen` shifted by (dx, dy) in [-s, s]^2; entry (dy + s, dx + s). Computed
// directly: OpenCV's masked TM_SQDIFF loses the minimum to float cancellation.
cv::Mat MaskedSsd(const cv::Mat& seen, const cv::Mat& expected, const cv::Mat& mask,
                  const cv::Rect& box, int s) {
  std::vector<cv::Point> pixels;
  for (int row = box.y; row < box.br().y; ++row) {
    for (int col = box.x; col < box.br().x; ++col) {
      if (mask.at<unsigned char>(row, col) != 0) pixels.emplace_back(col, row);
    }
  }
  cv::Mat score(2 * s + 1, 2 * s + 1, CV_32F);
  for (int dy = -s; dy <= s; ++dy) {
    for (int dx = -s; dx <= s; ++dx) {
      double sum = 0;
      size_t inside = 0;
      for (const cv::Point& p : pixels) {
        const int x = p.x + dx, y = p.y + dy;
        if (x < 0 || y < 0 || x >= seen.cols || y >= seen.rows) continue;
        const double d = static_cast<double>(seen.at<unsigned char>(y, x)) -
                         expected.at<unsigned char>(p.y, p.x);
        sum += d * d;
        ++inside;
      }
      // a shift that pushes most of the hand out of the image is no match
      score.at<float>(dy + s, dx + s) =
          2 * inside < pixels.size() ? FLT_MAX : static_cast<float>(sum / inside);
    }
  }
  return score;
}

// Adds the per-pixel 3-D differences of one image's hand to `offsets`; false if the hand is
// not (fully enough) in view.
bool MatchHand(const CameraImage& seen, const CameraImage& expected, const PinholeCamera& camera,
               const core::Vec3& hand, const HandLocatorOptions& options,
               std::vector<core::Vec3>* offsets) {
  const cv::Mat mask = PixelsNear(expected, camera, hand, options.radius);
  if (cv::countNonZero(mask) < options.min_pixels) return false;
  const cv::Rect box = cv::boundingRect(mask);
  const int s = options.search_px;
  const cv::Mat score = MaskedSsd(Gray(seen), Gray(expected), mask, box, s);
  cv::Point best;
  cv::minMaxLoc(score, nullptr, nullptr, &best, nullptr);
  const cv::Point2d shift = Refine(score, best) - cv::Point2d(s, s);
  for (int row = box.y; row < box.br().y; ++row) {
    for (int col = box.x; col < box.br().x; ++col) {
      if (mask.at<unsigned char>(row, col) == 0) continue;
      const double u = col + shift.x, v = row + shift.y;
      const int c = static_cast<int>(std::lround(u)), r = static_cast<int>(std::lround(v));
      if (c < 0 || r < 0 || c >= seen.width || r >= seen.height) continue;
      const core::Vec3 observed = BackProject(camera, u, v, seen.depth[r * seen.width + c]);
      const core::Vec3 believed =
          BackProject(camera, col, row, expected.depth[row * expected.width + col]);
      offsets->push_back(observed - believed);
    }
  }
  return true;
}

double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

HandOffset MeasureHandOffset(const StereoPair& seen, const StereoPair& expected,
                             const core::Vec3& hand, const HandLocatorOptions& options) {
  HandOffset result;
  std::vector<core::Vec3> offsets;
  if (!MatchHand(seen.left, expected.left, expected.left_camera, hand, options, &offsets) ||
      !MatchHand(seen.right, expected.right, expected.right_camera, hand, options, &offsets)) {
    result.why = "the hand is not (fully) in view of both cameras";
    return result;
  }
  std::vector<double> axis[3];
  for (const core::Vec3& o : offsets) {
    for (int i = 0; i < 3; ++i) axis[i].push_back(o[i]);
  }
  result.seen = true;
  result.pixels = static_cast<int>(offsets.size());
  result.offset = {Median(axis[0]), Median(axis[1]), Median(axis[2])};
  return result;
}

}  // namespace mend::render
