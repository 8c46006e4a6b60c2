// Simulator ground truth. For driving physics set-ups and for scoring only: nothing here may
// reach MEND's belief (design.md, section 1).
#ifndef MEND_SIM_TRUTH_GROUND_TRUTH_H_
#define MEND_SIM_TRUTH_GROUND_TRUTH_H_

#include "core/operative/hand_frame.h"
#include "sim/physics/world.h"

namespace mend::sim {

// The true frame of grasp_site (from the true joint positions).
core::HandFrame TrueHandFrame(const World& world);

// The true position of body `body` (an id from RequireBody).
core::Vec3 TrueBodyPosition(const World& world, int body);

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_GROUND_TRUTH_H_
