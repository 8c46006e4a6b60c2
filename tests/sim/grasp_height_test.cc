// Tests for core/actions/grasp_geometry.cc in physics (sim/episodes/trial.cc): on low rocks the
// fingertips clear the ground. The grasp centre used to be at least 12 mm above the support
// level, with the fingertips 25 mm below it: under a rock about 5.6 cm tall they were commanded
// into the ground, pressed on it (25-112 N), stopped apart, and closed on the rock on the way
// up while MEND believed the hand empty.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>

#include "core/exec/recovery_handler.h"
#include "sim/episodes/trial.h"
#include "sim/physics/world.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

class GraspHeightTest : public ::testing::TestWithParam<core::Vec3> {
 protected:
  core::AbortRecoveryHandler recovery_;
};

// The largest normal force of a contact between a finger pad and the ground in `world` now.
double PadOnGroundForce(const World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  const int left = mj_name2id(m, mjOBJ_GEOM, "pad_left");
  const int right = mj_name2id(m, mjOBJ_GEOM, "pad_right");
  double largest = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    const bool pad = contact.geom1 == left || contact.geom1 == right || contact.geom2 == left ||
                     contact.geom2 == right;
    if (!pad || (contact.geom1 != ground && contact.geom2 != ground)) continue;
    mjtNum force[6];
    mj_contactForce(m, d, i, force);
    largest = std::max(largest, force[0]);
  }
  return largest;
}

// Rocks of 4 and 5 cm, lower than the 5.6 cm under which the old grasp height jammed the
// fingers, on four seeds of the image noise (each LOCATE a different estimate).
TEST_P(GraspHeightTest, TheFingertipsClearTheGroundAndTheRockIsLifted) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    TrialConfig config;
    config.scene = testing::MjcfPath("pickup.xml");
    config.plan = "PICKUP";
    config.args = {"ROCK1"};
    config.seed = seed;
    config.rock.size = GetParam();
    double pressed = 0;
    const TrialResult result =
        RunTrial(config, testing::ShippedKnowledge(), recovery_, {},
                 [&](World& world) { pressed = std::max(pressed, PadOnGroundForce(world)); });
    EXPECT_EQ(result.run.status, core::RunStatus::kAchieved)
        << "seed " << seed << ": " << result.run.report;
    EXPECT_TRUE(result.score.success) << "seed " << seed << ": " << result.score.verdict;
    EXPECT_LT(pressed, 1.0) << "seed " << seed << ": a pad pressed the ground with " << pressed
                            << " N";
  }
}

INSTANTIATE_TEST_SUITE_P(LowRocks, GraspHeightTest,
                         ::testing::Values(core::Vec3{0.03, 0.025, 0.02},
                                           core::Vec3{0.025, 0.02, 0.025}));

}  // namespace
}  // namespace mend::sim
