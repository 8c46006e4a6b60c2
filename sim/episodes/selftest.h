// The physics self-test: a scripted pick without MEND, to show the robot and its world work.
#ifndef MEND_SIM_EPISODES_SELFTEST_H_
#define MEND_SIM_EPISODES_SELFTEST_H_

#include <ostream>
#include <string>

#include "sim/physics/world.h"

namespace mend::sim {

struct SelftestResult {
  bool lifted = false;
  double lift_height = 0;  // m the rock rose from its resting height (ground truth)
  double left_touch = 0;   // N, touch readings while holding the rock up
  double right_touch = 0;
  std::string failure;  // why it was not lifted, when it was not
};

// Moves over the rock `rock_body`, descends, grasps and lifts it by `lift` metres, with no
// injected error. The rock's pose is read from ground truth: this is a test of the physics,
// not of MEND. Progress lines go to `log`.
SelftestResult RunScriptedPick(World* world, const std::string& rock_body, double lift,
                               std::ostream& log);

}  // namespace mend::sim

#endif  // MEND_SIM_EPISODES_SELFTEST_H_
