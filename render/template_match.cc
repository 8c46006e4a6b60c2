#include "render/template_match.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace mend::render {
namespace {

constexpr int kCoarseAbove = 8;  // searches wider than this start at half resolution
constexpr int kRefine = 2;       // the full-resolution search around the coarse answer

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

// The mean squared grey-level difference between the masked template of `expected` and
// `seen` shifted by centre + (dx, dy), (dx, dy) in [-s, s]^2; entry (dy + s, dx + s).
// Computed directly: OpenCV's masked TM_SQDIFF loses the minimum to float cancellation.
cv::Mat MaskedSsd(const cv::Mat& seen, const cv::Mat& expected, const cv::Mat& mask,
                  cv::Point centre, int s) {
  std::vector<cv::Point> pixels;
  cv::findNonZero(mask, pixels);
  cv::Mat score(2 * s + 1, 2 * s + 1, CV_32F);
  for (int dy = -s; dy <= s; ++dy) {
    for (int dx = -s; dx <= s; ++dx) {
      double sum = 0;
      size_t inside = 0;
      for (const cv::Point& p : pixels) {
        const int x = p.x + centre.x + dx, y = p.y + centre.y + dy;
        if (x < 0 || y < 0 || x >= seen.cols || y >= seen.rows) continue;
        const double d = static_cast<double>(seen.at<unsigned char>(y, x)) -
                         expected.at<unsigned char>(p.y, p.x);
        sum += d * d;
        ++inside;
      }
      // a shift that pushes most of the template out of the image is no match
      score.at<float>(dy + s, dx + s) =
          2 * inside < pixels.size() ? FLT_MAX : static_cast<float>(sum / inside);
    }
  }
  return score;
}

// The best whole-pixel shift within `s` of `centre`, its score map and place in it.
struct Best {
  cv::Mat score;
  cv::Point at;
  double value = 0;
};

Best Search(const cv::Mat& seen, const cv::Mat& expected, const cv::Mat& mask, cv::Point centre,
            int s) {
  Best best;
  best.score = MaskedSsd(seen, expected, mask, centre, s);
  cv::minMaxLoc(best.score, &best.value, nullptr, &best.at, nullptr);
  return best;
}

}  // namespace

std::optional<cv::Point2d> MatchMaskedTemplate(const cv::Mat& seen, const cv::Mat& expected,
                                               const cv::Mat& mask, int search) {
  if (cv::countNonZero(mask) == 0) return std::nullopt;
  cv::Point centre(0, 0);
  int s = search;
  if (search > kCoarseAbove) {
    cv::Mat seen_half, expected_half, mask_half;
    cv::pyrDown(seen, seen_half);
    cv::pyrDown(expected, expected_half);
    cv::resize(mask, mask_half, seen_half.size(), 0, 0, cv::INTER_NEAREST);
    const int coarse = (search + 1) / 2;
    const Best best = Search(seen_half, expected_half, mask_half, {0, 0}, coarse);
    if (best.value >= FLT_MAX) return std::nullopt;
    centre = 2 * (best.at - cv::Point(coarse, coarse));
    s = kRefine;
  }
  const Best best = Search(seen, expected, mask, centre, s);
  if (best.value >= FLT_MAX) return std::nullopt;
  const cv::Point2d at = Refine(best.score, best.at);
  return cv::Point2d(centre.x + at.x - s, centre.y + at.y - s);
}

}  // namespace mend::render
