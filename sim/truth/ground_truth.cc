#include "sim/truth/ground_truth.h"

#include <mujoco/mujoco.h>

#include "sim/physics/site_frame.h"

namespace mend::sim {

core::HandFrame TrueHandFrame(const World& world) {
  return SiteFrame(world.data(), world.index().grasp_site);
}

core::Vec3 TrueBodyPosition(const World& world, int body) {
  const double* p = world.data()->xpos + 3 * body;
  return {p[0], p[1], p[2]};
}

}  // namespace mend::sim
