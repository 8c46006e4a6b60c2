#include "sim/ground_truth.h"

#include <mujoco/mujoco.h>

namespace mend::sim {

core::HandFrame TrueHandFrame(const World& world) {
  const mjData* d = world.data();
  const int site = world.index().grasp_site;
  const double* p = d->site_xpos + 3 * site;
  const double* r = d->site_xmat + 9 * site;
  core::HandFrame frame;
  frame.position = {p[0], p[1], p[2]};
  frame.approach = {r[0], r[3], r[6]};
  frame.sliding = {r[1], r[4], r[7]};
  return frame;
}

core::Vec3 TrueBodyPosition(const World& world, int body) {
  const double* p = world.data()->xpos + 3 * body;
  return {p[0], p[1], p[2]};
}

}  // namespace mend::sim
