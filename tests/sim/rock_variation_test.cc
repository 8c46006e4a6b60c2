// Tests for sim/errors/rock_variation.cc: the rock properties that make tasks fail.
#include "sim/errors/rock_variation.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/truth/ground_truth.h"
#include "sim/units/mujoco_arm.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

class RockVariationTest : public ::testing::Test {
 protected:
  RockVariationTest() : world_(testing::MjcfPath("pickup.xml")) {
    rock_ = RequireBody(world_.model(), "rock1", world_.path());
  }

  // Grasps the rock and lifts the hand 15 cm; returns the true rise of the rock.
  double GraspAndLift(core::ArmFeedback* lift) {
    MujocoArm arm(&world_, &errors_);
    const core::Vec3 start = TrueBodyPosition(world_, rock_);
    core::HandFrame frame;
    frame.approach = {0, 0, -1};
    frame.sliding = {0, 1, 0};
    frame.position = {start[0], start[1], start[2] + 0.15};
    arm.Separate(0.11);
    arm.MoveTo(frame);
    frame.position = start;
    arm.MoveTo(frame);
    arm.Grasp();
    frame.position[2] += 0.15;
    *lift = arm.MoveTo(frame);
    return TrueBodyPosition(world_, rock_)[2] - start[2];
  }

  World world_;
  ErrorSources errors_;
  int rock_;
};

TEST_F(RockVariationTest, HeavierRockStillRestsOnTheGround) {
  RockVariation variation;
  variation.mass = 3.0;
  ApplyRockVariation(&world_, rock_, variation);
  EXPECT_DOUBLE_EQ(world_.model()->body_mass[rock_], 3.0);
  ASSERT_TRUE(world_.StepFor(1.0));
  EXPECT_NEAR(TrueBodyPosition(world_, rock_)[2], 0.03, 1e-3);
}

TEST_F(RockVariationTest, AnAnchoredRockSaturatesTheArmWithTheGripHolding) {
  RockVariation variation;
  variation.anchored = true;
  ApplyRockVariation(&world_, rock_, variation);
  core::ArmFeedback lift;
  const double rise = GraspAndLift(&lift);
  EXPECT_EQ(lift.completion, core::Completion::kSaturation) << lift.detail;
  EXPECT_LT(rise, 0.002);
  EXPECT_GT(lift.left_touch + lift.right_touch, 1.0);  // still held
  EXPECT_LT(lift.hand.position[2] - 0.03, 0.01);       // the hand has hardly moved
}

TEST_F(RockVariationTest, ASlipperyRockSlipsOutAsTheHandRises) {
  RockVariation variation;
  variation.friction = 0.05;
  ApplyRockVariation(&world_, rock_, variation);
  core::ArmFeedback lift;
  const double rise = GraspAndLift(&lift);
  EXPECT_LT(rise, 0.05);
  EXPECT_LT(lift.left_touch + lift.right_touch, 0.5);
}

}  // namespace
}  // namespace mend::sim
