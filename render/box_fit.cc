#include "render/box_fit.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mend::render {
namespace {

double Quantile(std::vector<double> values, double q) {
  const size_t k = static_cast<size_t>(q * (values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// The mean of `values` within `window` of the level, from `start` until it settles.
double DenseLevel(const std::vector<double>& values, double start, double window) {
  double level = start;
  for (int iteration = 0; iteration < 20; ++iteration) {
    double sum = 0;
    int count = 0;
    for (double v : values) {
      if (std::abs(v - level) > window) continue;
      sum += v;
      ++count;
    }
    if (count == 0) break;
    const double next = sum / count;
    if (std::abs(next - level) < 1e-6) return next;
    level = next;
  }
  return level;
}

// A rectangle in a frame turned by `angle`: sides at a = lo[0], hi[0] and b = lo[1], hi[1].
struct Rectangle {
  double angle = 0;
  std::array<double, 2> lo{}, hi{};
};

using Projected = std::vector<std::array<double, 2>>;

Projected Turn(const std::vector<core::Vec3>& points, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Projected turned;
  turned.reserve(points.size());
  for (const core::Vec3& p : points) turned.push_back({c * p[0] + s * p[1], -s * p[0] + c * p[1]});
  return turned;
}

// The side (0: a = lo[0], 1: hi[0], 2: lo[1], 3: hi[1]) nearest to `p`, and its distance.
std::pair<int, double> NearestSide(const Rectangle& r, const std::array<double, 2>& p) {
  const double d[4] = {std::abs(p[0] - r.lo[0]), std::abs(p[0] - r.hi[0]), std::abs(p[1] - r.lo[1]),
                       std::abs(p[1] - r.hi[1])};
  const int side = static_cast<int>(std::min_element(d, d + 4) - d);
  return {side, d[side]};
}

// The rectangle at `angle` spanned by the 2% and 98% quantiles, and its cost: the sum of the
// squared distances of the points to their nearest side, each capped at `cap`.
double Cost(const Projected& points, double angle, double cap, Rectangle* rectangle) {
  rectangle->angle = angle;
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> along;
    for (const auto& p : points) along.push_back(p[axis]);
    rectangle->lo[axis] = Quantile(along, 0.02);
    rectangle->hi[axis] = Quantile(along, 0.98);
  }
  double cost = 0;
  for (const auto& p : points)
    cost += std::pow(std::min(NearestSide(*rectangle, p).second, cap), 2);
  return cost;
}

// Moves each side of `r` to the mean of the points nearest it (those within `cap`).
void PlaceSides(const Projected& points, double cap, Rectangle* r) {
  for (int iteration = 0; iteration < 5; ++iteration) {
    std::array<double, 4> sum{};
    std::array<int, 4> count{};
    for (const auto& p : points) {
      const auto [side, distance] = NearestSide(*r, p);
      if (distance > cap) continue;
      sum[side] += p[side / 2];
      ++count[side];
    }
    for (int side = 0; side < 4; ++side) {
      if (count[side] < 2) continue;
      (side % 2 == 0 ? r->lo : r->hi)[side / 2] = sum[side] / count[side];
    }
  }
}

Rectangle FitRectangle(const std::vector<core::Vec3>& points, double cap) {
  Rectangle best, trial;
  double best_cost = -1;
  auto consider = [&](double angle) {
    const double cost = Cost(Turn(points, angle), angle, cap, &trial);
    if (best_cost < 0 || cost < best_cost) {
      best_cost = cost;
      best = trial;
    }
  };
  for (int degree = 0; degree < 90; ++degree) consider(degree * M_PI / 180);
  const double coarse = best.angle;
  for (int tenth = -10; tenth <= 10; ++tenth) consider(coarse + tenth * M_PI / 1800);
  PlaceSides(Turn(points, best.angle), cap, &best);
  return best;
}

}  // namespace

BoxEstimate FitBox(const std::vector<core::Vec3>& points, const BoxFitOptions& options) {
  std::vector<double> heights;
  for (const core::Vec3& p : points) heights.push_back(p[2]);
  BoxEstimate box;
  box.support =
      DenseLevel(heights, Quantile(heights, options.support_quantile), options.level_window);
  box.top = DenseLevel(heights, Quantile(heights, options.top_quantile), options.level_window);

  const Rectangle r = FitRectangle(points, options.max_edge_distance);
  const double a = 0.5 * (r.lo[0] + r.hi[0]), b = 0.5 * (r.lo[1] + r.hi[1]);
  const double c = std::cos(r.angle), s = std::sin(r.angle);
  box.centre = {c * a - s * b, s * a + c * b, 0};
  double length = r.hi[0] - r.lo[0], width = r.hi[1] - r.lo[1];
  double angle = r.angle;
  if (width > length) {
    std::swap(length, width);
    angle += M_PI / 2;
  }
  core::Vec3 axis{std::cos(angle), std::sin(angle), 0};
  if (axis[0] < 0 || (axis[0] == 0 && axis[1] < 0)) axis = {-axis[0], -axis[1], 0};
  box.long_axis = axis;
  box.length = length;
  box.width = width;
  return box;
}

}  // namespace mend::render
