#include "render/triangulation.h"

namespace mend::render {

using core::operator+;
using core::operator-;
using core::operator*;

namespace {

// The unit ray from the camera centre through pixel (u, v), in world coordinates.
core::Vec3 Ray(const PinholeCamera& camera, const std::array<double, 2>& pixel) {
  const core::Vec3 p = BackProject(camera, pixel[0], pixel[1], 1.0) - camera.pose.position;
  return (1.0 / core::Norm(p)) * p;
}

}  // namespace

core::Vec3 Triangulate(const PinholeCamera& left, const std::array<double, 2>& left_pixel,
                       const PinholeCamera& right, const std::array<double, 2>& right_pixel) {
  const core::Vec3 a = Ray(left, left_pixel), b = Ray(right, right_pixel);
  const core::Vec3 w = left.pose.position - right.pose.position;
  const double ab = core::Dot(a, b), aw = core::Dot(a, w), bw = core::Dot(b, w);
  const double den = 1 - ab * ab;
  const double s = den > 1e-12 ? (ab * bw - aw) / den : 0;
  const double t = den > 1e-12 ? (bw - ab * aw) / den : 0;
  return 0.5 * ((left.pose.position + s * a) + (right.pose.position + t * b));
}

}  // namespace mend::render
