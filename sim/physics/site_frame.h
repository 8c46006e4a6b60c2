// Reading a site's frame out of mjData as a hand frame (x = approach, y = sliding).
#ifndef MEND_SIM_PHYSICS_SITE_FRAME_H_
#define MEND_SIM_PHYSICS_SITE_FRAME_H_

#include <mujoco/mujoco.h>

#include "core/operative/hand_frame.h"

namespace mend::sim {

// The frame of site `site` after mj_kinematics: its position, its x axis as the approach
// vector and its y axis as the sliding vector (site_xmat is row-major).
inline core::HandFrame SiteFrame(const mjData* data, int site) {
  const double* p = data->site_xpos + 3 * site;
  const double* r = data->site_xmat + 9 * site;
  core::HandFrame frame;
  frame.position = {p[0], p[1], p[2]};
  frame.approach = {r[0], r[3], r[6]};
  frame.sliding = {r[1], r[4], r[7]};
  return frame;
}

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_SITE_FRAME_H_
