// Tests for sim/physics/world.cc's faults: a diverged state is a fault carrying MuJoCo's
// warning, and World::Stop (a trial limit) is a fault that resets do not clear.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/physics/mujoco_errors.h"
#include "sim/physics/world.h"

namespace mend::sim {
namespace {

using ::testing::HasSubstr;

const std::string kPickup = std::string(MEND_TEST_DATA_DIR) + "/mjcf/pickup.xml";

class WorldFaultTest : public ::testing::TestWithParam<int> {};

TEST_P(WorldFaultTest, AHugeVelocityIsAFaultWithMujocosWarning) {
  InstallMujocoHandlers();
  World world(kPickup);
  ASSERT_TRUE(world.StepFor(0.1));
  const int dof = GetParam() % world.model()->nv;
  world.data()->qvel[dof] = 1e30;
  EXPECT_FALSE(world.Step());
  EXPECT_THAT(world.fault(), HasSubstr("simulation became unstable"));
  EXPECT_THAT(world.fault(),
              HasSubstr("MuJoCo: Nan, Inf or huge value in QVEL at DOF " + std::to_string(dof)));
  EXPECT_FALSE(world.Step());  // it stays faulted until a reset
  world.ResetToHome(0.05);
  EXPECT_EQ(world.fault(), "");
  EXPECT_TRUE(world.Step());
}

TEST_P(WorldFaultTest, AStoppedWorldStaysStoppedThroughResets) {
  World world(kPickup);
  ASSERT_TRUE(world.StepFor(0.01 * (GetParam() + 1)));
  world.Stop("timeout: test");
  world.Stop("another reason");  // the first stays
  EXPECT_TRUE(world.stopped());
  EXPECT_FALSE(world.Step());
  world.ResetToHome(0);
  EXPECT_EQ(world.fault(), "timeout: test");
  EXPECT_FALSE(world.StepFor(0.1));
}

INSTANTIATE_TEST_SUITE_P(Dofs, WorldFaultTest, ::testing::Values(0, 3, 7));

}  // namespace
}  // namespace mend::sim
