#include "render/contour_stereo.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "render/outline_edges.h"

namespace mend::render {
namespace {

// The edge of row `v` if the outline there crosses the rows steeply enough in both images
// to be matched along them.
std::optional<double> Matchable(const OutlineEdges& edges, bool start, int v, double max_slope) {
  const double here = start ? edges.start[v] : edges.end[v];
  const double slope = start ? edges.start_slope[v] : edges.end_slope[v];
  if (std::isnan(here) || slope > max_slope) return std::nullopt;
  return here;
}

// The longest run of `points` (one end, in row order) in which each point's disparity
// follows the previous one's within max_step px plus max_step_per_row px per row between
// them: the outline of one object is continuous in depth, so a run of rows that jumps away
// and back is a mismatch (a face seen edge-on by one camera only) and is left out.
std::vector<ContourPoint> LongestContinuousRun(const std::vector<ContourPoint>& points,
                                               const ContourStereoOptions& options) {
  const int n = static_cast<int>(points.size());
  std::vector<int> length(n, 1), previous(n, -1);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) {
      const double rows = points[i].v - points[j].v;
      const double allowed = options.max_step + options.max_step_per_row * (rows - 1);
      if (std::abs(points[i].disparity - points[j].disparity) > allowed) continue;
      if (length[j] + 1 > length[i]) {
        length[i] = length[j] + 1;
        previous[i] = j;
      }
    }
  }
  std::vector<ContourPoint> run;
  if (n == 0) return run;
  for (int i = static_cast<int>(std::max_element(length.begin(), length.end()) - length.begin());
       i >= 0; i = previous[i]) {
    run.push_back(points[i]);
  }
  std::reverse(run.begin(), run.end());
  return run;
}

// The points of one end (`left_end`) whose rows lie within `half` rows of row `v`.
std::vector<const ContourPoint*> Near(const std::vector<ContourPoint>& points, bool left_end,
                                      double v, int half) {
  std::vector<const ContourPoint*> near;
  for (const ContourPoint& p : points) {
    if (p.left_end == left_end && std::abs(p.v - v) <= half) near.push_back(&p);
  }
  return near;
}

double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// The disparity at row `v` of the straight line fitted to `near` (least squares in the row),
// or their mean when they do not span a line.
double LineAt(const std::vector<const ContourPoint*>& near, double v) {
  double n = 0, sv = 0, sd = 0, svv = 0, svd = 0;
  for (const ContourPoint* p : near) {
    n += 1;
    sv += p->v;
    sd += p->disparity;
    svv += p->v * p->v;
    svd += p->v * p->disparity;
  }
  const double den = n * svv - sv * sv;
  if (n < 3 || den < 1e-9) return sd / n;
  const double slope = (n * svd - sv * sd) / den;
  return (sd - slope * sv) / n + slope * v;
}

// Each point's disparity replaced by the line through its end's neighbours within
// options.smooth_rows rows (an edge's disparity is linear along its image), leaving out the
// neighbours, and the points, more than options.max_outlier px off the median of the end's
// points within twice those rows: a row where one camera saw another edge (a face seen edge-on by
// one camera only, an occlusion). Points without enough consistent neighbours are dropped; the rest
// are triangulated.
std::vector<ContourPoint> Smooth(const RectifiedPair& rectified,
                                 const std::vector<ContourPoint>& points,
                                 const ContourStereoOptions& options) {
  std::vector<ContourPoint> kept;
  for (const ContourPoint& p : points) {
    // the median over twice the smoothing rows: a run of a few wrong rows is outvoted
    std::vector<double> disparities;
    for (const ContourPoint* q : Near(points, p.left_end, p.v, 2 * options.smooth_rows)) {
      disparities.push_back(q->disparity);
    }
    const double median = Median(disparities);
    const std::vector<const ContourPoint*> near =
        Near(points, p.left_end, p.v, options.smooth_rows);
    if (std::abs(p.disparity - median) > options.max_outlier) continue;
    std::vector<const ContourPoint*> consistent;
    for (const ContourPoint* q : near) {
      if (std::abs(q->disparity - median) <= options.max_outlier) consistent.push_back(q);
    }
    if (static_cast<int>(consistent.size()) < options.min_neighbours) continue;
    ContourPoint smooth = p;
    smooth.disparity = LineAt(consistent, p.v);
    if (smooth.disparity <= 0) continue;
    smooth.world = PointFromDisparity(rectified, smooth.u, smooth.v, smooth.disparity);
    kept.push_back(smooth);
  }
  return kept;
}

}  // namespace

std::vector<ContourPoint> MatchContours(const RectifiedPair& rectified, const Blob& left,
                                        const Blob& right, const ContourStereoOptions& options) {
  const OutlineEdges l = FindOutlineEdges(rectified.left, left, options.min_contrast);
  const OutlineEdges r = FindOutlineEdges(rectified.right, right, options.min_contrast);
  std::vector<ContourPoint> kept;
  for (const bool start : {true, false}) {
    std::vector<ContourPoint> end;
    for (int v = 0; v < rectified.left.rows; ++v) {
      const auto a = Matchable(l, start, v, options.max_slope);
      const auto b = Matchable(r, start, v, options.max_slope);
      if (!a || !b || *a - *b <= 0) continue;
      ContourPoint point;
      point.u = *a;
      point.v = v;
      point.disparity = *a - *b;
      point.left_end = start;
      end.push_back(point);
    }
    const std::vector<ContourPoint> run = LongestContinuousRun(end, options);
    kept.insert(kept.end(), run.begin(), run.end());
  }
  return Smooth(rectified, kept, options);
}

}  // namespace mend::render
