#include "sim/truth/ground_truth.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "sim/physics/site_frame.h"

namespace mend::sim {

core::HandFrame TrueHandFrame(const World& world) {
  return SiteFrame(world.data(), world.index().grasp_site);
}

core::Vec3 TrueBodyPosition(const World& world, int body) {
  const double* p = world.data()->xpos + 3 * body;
  return {p[0], p[1], p[2]};
}

GeomShape TrueGeomShape(const World& world, int geom) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  GeomShape shape;
  shape.type = m->geom_type[geom];
  for (int i = 0; i < 3; ++i) shape.size[i] = m->geom_size[3 * geom + i];
  for (int i = 0; i < 9; ++i) shape.xmat[i] = d->geom_xmat[9 * geom + i];
  shape.rbound = m->geom_rbound[geom];
  shape.centre = {d->geom_xpos[3 * geom], d->geom_xpos[3 * geom + 1], d->geom_xpos[3 * geom + 2]};
  return shape;
}

double GeomShape::HalfExtent(const core::Vec3& u) const {
  const std::array<double, 3>& s = size;
  const std::array<double, 9>& r = xmat;
  double c[3];
  for (int i = 0; i < 3; ++i) c[i] = std::abs(r[i] * u[0] + r[3 + i] * u[1] + r[6 + i] * u[2]);
  switch (type) {
    case mjGEOM_BOX:
      return s[0] * c[0] + s[1] * c[1] + s[2] * c[2];
    case mjGEOM_SPHERE:
      return s[0];
    case mjGEOM_ELLIPSOID:
      return std::sqrt(s[0] * s[0] * c[0] * c[0] + s[1] * s[1] * c[1] * c[1] +
                       s[2] * s[2] * c[2] * c[2]);
    case mjGEOM_CYLINDER:
      return s[0] * std::sqrt(std::max(0.0, 1 - c[2] * c[2])) + s[1] * c[2];
    case mjGEOM_CAPSULE:
      return s[0] + s[1] * c[2];
    default:
      return rbound;
  }
}

}  // namespace mend::sim
