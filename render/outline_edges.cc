#include "render/outline_edges.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mend::render {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxWiden = 6;  // the widest extra window (pixels each side) for oblique edges

cv::Vec3d Mean(const cv::Vec3b& a, const cv::Vec3b& b) {
  return 0.5 * (cv::Vec3d(a[0], a[1], a[2]) + cv::Vec3d(b[0], b[1], b[2]));
}

// The fraction of pixel `p` covered by the object, from its colour between `outside` and
// `inside` (a linear mix over the pixel's area).
double Coverage(const cv::Vec3b& p, const cv::Vec3d& outside, const cv::Vec3d& inside) {
  const cv::Vec3d span = inside - outside;
  const double a = (cv::Vec3d(p[0], p[1], p[2]) - outside).dot(span) / span.dot(span);
  return std::clamp(a, 0.0, 1.0);
}

// The sub-pixel column of the edge at the start (`start`) or the end of the run of object
// pixels [first, last] of `row`, summing the coverage over the mask's edge pixel, 2 + `widen`
// pixels outside it and 1 + `widen` inside; NaN when the row does not allow it.
double SubpixelEdge(const cv::Vec3b* row, int width, int first, int last, bool start, int widen,
                    double min_contrast) {
  if (last - first < 5 + 2 * widen) return kNone;
  const int at = start ? first : last;
  const int step = start ? 1 : -1;  // towards the inside
  const int outer = at - (4 + widen) * step;
  if (outer < 0 || outer >= width) return kNone;
  const cv::Vec3d outside = Mean(row[outer], row[outer + step]);
  const cv::Vec3d inside = Mean(row[at + (2 + widen) * step], row[at + (3 + widen) * step]);
  if (cv::norm(inside - outside) < min_contrast) return kNone;
  double covered = 0;
  for (int k = -2 - widen; k <= 1 + widen; ++k) {
    covered += Coverage(row[at + k * step], outside, inside);
  }
  // the object covers [edge, ...) inwards; the window ends 1.5 + widen pixels inside `at`
  const double window_end = 1.5 + widen;
  return start ? first + window_end - covered : last - window_end + covered;
}

// How many columns per row the integer outline `edge` moves at row `v` (infinite at the
// blob's first and last rows, where it is unknown).
double Slope(const std::vector<int>& edge, int v) {
  constexpr double kUnknown = std::numeric_limits<double>::infinity();
  if (v < 1 || v + 1 >= static_cast<int>(edge.size())) return kUnknown;
  if (edge[v - 1] < 0 || edge[v + 1] < 0) return kUnknown;
  return 0.5 * std::abs(edge[v + 1] - edge[v - 1]);
}

}  // namespace

OutlineEdges FindOutlineEdges(const cv::Mat& image, const Blob& blob, double min_contrast) {
  std::vector<int> first(image.rows, -1), last(image.rows, -1);
  for (int v = blob.box.y; v < blob.box.br().y; ++v) {
    const unsigned char* mask = blob.mask.ptr<unsigned char>(v);
    for (int u = blob.box.x; u < blob.box.br().x; ++u) {
      if (mask[u] == 0) continue;
      if (first[v] < 0) first[v] = u;
      last[v] = u;
    }
  }
  OutlineEdges edges;
  edges.start.assign(image.rows, kNone);
  edges.end.assign(image.rows, kNone);
  edges.start_slope.assign(image.rows, 0);
  edges.end_slope.assign(image.rows, 0);
  for (int v = blob.box.y; v < blob.box.br().y; ++v) {
    if (first[v] < 0) continue;
    const cv::Vec3b* row = image.ptr<cv::Vec3b>(v);
    edges.start_slope[v] = Slope(first, v);
    edges.end_slope[v] = Slope(last, v);
    const double widen_start = std::ceil(edges.start_slope[v]);
    const double widen_end = std::ceil(edges.end_slope[v]);
    if (widen_start <= kMaxWiden) {
      edges.start[v] = SubpixelEdge(row, image.cols, first[v], last[v], true,
                                    static_cast<int>(widen_start), min_contrast);
    }
    if (widen_end <= kMaxWiden) {
      edges.end[v] = SubpixelEdge(row, image.cols, first[v], last[v], false,
                                  static_cast<int>(widen_end), min_contrast);
    }
  }
  return edges;
}

}  // namespace mend::render
