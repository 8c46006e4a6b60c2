// Tests for core/testing/scripted_arm.cc and scripted_eye.cc: the scripted operative module
// behaves believably enough to test MEND with.
#include "core/testing/scripted_arm.h"

#include <gtest/gtest.h>

#include "core/testing/scripted_eye.h"

namespace mend::core::testing {
namespace {

class ScriptedArmTest : public ::testing::Test {
 protected:
  ScriptedArmTest() : arm_(&world_, HandFrame{{0.5, 0, 0.2}, {0, 0, -1}, {0, 1, 0}}, 0.08) {
    ScriptedObject rock;
    rock.name = "ROCK1";
    rock.position = {0.5, 0, 0.02};
    world_.AddObject(rock);
  }
  ScriptedWorld world_;
  ScriptedArm arm_;
};

TEST_F(ScriptedArmTest, FingersStopOnAnObjectBetweenThemAndTouchFires) {
  arm_.MoveTo({{0.5, 0, 0.02}, {0, 0, -1}, {0, 1, 0}});
  const ArmFeedback closed = arm_.CloseUntilTouch();
  EXPECT_DOUBLE_EQ(closed.finger_separation, 0.04);
  EXPECT_GT(closed.left_touch, 0);
  EXPECT_FALSE(world_.FindObject("ROCK1")->held);
  const ArmFeedback grasped = arm_.Grasp();
  EXPECT_GT(grasped.right_touch, closed.right_touch);
  EXPECT_TRUE(world_.FindObject("ROCK1")->held);
  arm_.MoveTo({{0.4, 0.1, 0.2}, {0, 0, -1}, {0, 1, 0}});
  EXPECT_EQ(world_.FindObject("ROCK1")->position, (Vec3{0.4, 0.1, 0.2}));
  const ArmFeedback opened = arm_.Separate(0.08);
  EXPECT_EQ(opened.left_touch, 0);
  EXPECT_DOUBLE_EQ(world_.FindObject("ROCK1")->position[2], 0.02);  // dropped to the ground
}

TEST_F(ScriptedArmTest, ClosingOnNothingClosesFully) {
  const ArmFeedback closed = arm_.Grasp();
  EXPECT_DOUBLE_EQ(closed.finger_separation, 0);
  EXPECT_EQ(closed.left_touch, 0);
}

TEST_F(ScriptedArmTest, ComingDownOnTheObjectSaturates) {
  const ArmFeedback bumped = arm_.MoveTo({{0.5, 0.04, 0.02}, {0, 0, -1}, {0, 1, 0}});
  EXPECT_EQ(bumped.completion, Completion::kSaturation);
  EXPECT_DOUBLE_EQ(bumped.hand.position[2], 0.04 + 0.02);  // fingertip on the rock's top
  EXPECT_EQ(bumped.saturated.size(), 1u);
}

TEST_F(ScriptedArmTest, ScriptedFaultsAndEyeBias) {
  arm_.FailNextMove(Completion::kToleranceExceeded, {0, 0.01, 0});
  const ArmFeedback moved = arm_.MoveTo({{0.3, 0, 0.2}, {0, 0, -1}, {0, 1, 0}});
  EXPECT_EQ(moved.completion, Completion::kToleranceExceeded);
  EXPECT_EQ(moved.hand.position, (Vec3{0.3, 0.01, 0.2}));
  EXPECT_EQ(moved.planned.position, (Vec3{0.3, 0, 0.2}));
  EXPECT_EQ(arm_.MoveTo({{0.3, 0, 0.2}, {0, 0, -1}, {0, 1, 0}}).completion, Completion::kCompleted);
  ScriptedEye eye(&world_, &arm_);
  eye.SetBias({0.02, 0, 0});
  EXPECT_EQ(eye.Locate("ROCK1").location, (Vec3{0.52, 0, 0.02}));
  EXPECT_EQ(eye.LocateRelativeToHand("ROCK1").location, (Vec3{0.5, 0, 0.02}));
  EXPECT_EQ(eye.Locate("ROCK9").completion, Completion::kNotFound);
}

TEST_F(ScriptedArmTest, ADroppedObjectFallsOutOfTheHandOnTheNextCarry) {
  arm_.DropOnNextCarry();
  arm_.MoveTo({{0.5, 0, 0.02}, {0, 0, -1}, {0, 1, 0}});  // nothing held yet: nothing dropped
  EXPECT_GT(arm_.Grasp().left_touch, 0);
  const ArmFeedback lifted = arm_.MoveTo({{0.5, 0, 0.17}, {0, 0, -1}, {0, 1, 0}});
  EXPECT_EQ(lifted.completion, Completion::kCompleted);
  EXPECT_EQ(lifted.left_touch, 0);
  EXPECT_EQ(lifted.right_touch, 0);
  EXPECT_DOUBLE_EQ(lifted.finger_separation, 0);
  EXPECT_FALSE(world_.FindObject("ROCK1")->held);
  EXPECT_DOUBLE_EQ(world_.FindObject("ROCK1")->position[2], 0.02);  // back on the ground
}

}  // namespace
}  // namespace mend::core::testing
