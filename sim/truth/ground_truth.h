// Simulator ground truth. For driving physics set-ups and for scoring only: nothing here may
// reach MEND's belief (design.md, section 1).
#ifndef MEND_SIM_TRUTH_GROUND_TRUTH_H_
#define MEND_SIM_TRUTH_GROUND_TRUTH_H_

#include <array>

#include "core/operative/hand_frame.h"
#include "sim/physics/world.h"

namespace mend::sim {

// The true frame of grasp_site (from the true joint positions).
core::HandFrame TrueHandFrame(const World& world);

// The true position of body `body` (an id from RequireBody).
core::Vec3 TrueBodyPosition(const World& world, int body);

// A geom's true shape and pose at one moment, kept to measure it later.
struct GeomShape {
  int type = 0;                  // mjtGeom
  std::array<double, 3> size{};  // geom_size
  std::array<double, 9> xmat{};  // orientation, row-major: column i is the geom's axis i
  double rbound = 0;             // bounding-sphere radius
  core::Vec3 centre{0, 0, 0};    // m, robot coordinates

  // The half-extent along unit vector `u` about the centre (the support function): exact for
  // boxes, spheres, ellipsoids, cylinders and capsules, the bounding sphere otherwise.
  double HalfExtent(const core::Vec3& u) const;
};

// Geom `geom` as it is now.
GeomShape TrueGeomShape(const World& world, int geom);

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_GROUND_TRUTH_H_
