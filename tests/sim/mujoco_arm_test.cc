// Tests for sim/units/mujoco_arm.cc: MOVETO and SEPARATE in physics, and what their feedback says.
#include "sim/units/mujoco_arm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/truth/ground_truth.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

using core::Completion;

class MujocoArmTest : public ::testing::Test {
 protected:
  explicit MujocoArmTest(const char* scene = "pickup.xml")
      : world_(testing::MjcfPath(scene)), arm_(&world_, &errors_) {
    rock_ = RequireBody(world_.model(), "rock1", world_.path());
    rest_ = TrueBodyPosition(world_, rock_);
  }

  core::HandFrame Above(double height) const {
    core::HandFrame frame;
    frame.approach = {0, 0, -1};
    frame.sliding = {0, 1, 0};
    frame.position = {rest_[0], rest_[1], rest_[2] + height};
    return frame;
  }

  World world_;
  ErrorSources errors_;
  MujocoArm arm_;
  int rock_;
  core::Vec3 rest_;
};

TEST_F(MujocoArmTest, MoveToWithoutErrorCompletesWithinTolerance) {
  core::ArmFeedback feedback = arm_.MoveTo(Above(0.15));
  EXPECT_EQ(feedback.completion, Completion::kCompleted) << feedback.detail;
  EXPECT_LT(PositionDistance(feedback.hand, Above(0.15)), arm_.config().position_tolerance);
  EXPECT_LT(PositionDistance(TrueHandFrame(world_), Above(0.15)), 0.003);
  EXPECT_TRUE(feedback.saturated.empty());
  EXPECT_FALSE(feedback.tolerance_exceeded);
  EXPECT_EQ(feedback.joint_angles.size(), 6u);
}

TEST_F(MujocoArmTest, ServoErrorAboveToleranceReportsToleranceExceeded) {
  ASSERT_EQ(arm_.MoveTo(Above(0.15)).completion, Completion::kCompleted);
  errors_.InjectServoError({0.0, 0.04, 0.0, 0.0, 0.0, 0.0});  // 0.04 rad at the shoulder
  core::ArmFeedback feedback = arm_.MoveTo(Above(0.10));
  EXPECT_EQ(feedback.completion, Completion::kToleranceExceeded);
  EXPECT_TRUE(feedback.tolerance_exceeded);
  EXPECT_GT(PositionDistance(feedback.hand, Above(0.10)), arm_.config().position_tolerance);
  EXPECT_THAT(feedback.detail, ::testing::HasSubstr("mm"));
}

TEST_F(MujocoArmTest, ServoErrorBelowToleranceGoesUnnoticed) {
  errors_.InjectServoError({0.0, 0.004, 0.0, 0.0, 0.0, 0.0});
  core::ArmFeedback feedback = arm_.MoveTo(Above(0.15));
  EXPECT_EQ(feedback.completion, Completion::kCompleted);
  double miss = PositionDistance(TrueHandFrame(world_), Above(0.15));
  EXPECT_GT(miss, 0.001);
  EXPECT_LT(miss, arm_.config().position_tolerance);
}

TEST_F(MujocoArmTest, DescendingOntoTheRockTopSaturates) {
  ASSERT_EQ(arm_.Separate(0.01).completion, Completion::kCompleted);
  ASSERT_EQ(arm_.MoveTo(Above(0.15)).completion, Completion::kCompleted);
  core::ArmFeedback feedback = arm_.MoveTo(Above(0.0));  // closed fingers meet the rock's top
  EXPECT_EQ(feedback.completion, Completion::kSaturation) << feedback.detail;
  EXPECT_FALSE(feedback.saturated.empty());
  EXPECT_THAT(feedback.detail, ::testing::HasSubstr("force limit"));
  // stopped far above its destination: also out of tolerance (thesis 4.6.2's two triggers)
  EXPECT_TRUE(feedback.tolerance_exceeded);
  EXPECT_THAT(feedback.detail, ::testing::HasSubstr("TOLERANCE-EXCEEDED"));
  // stopped well above the planned frame: the fingertips rest on the rock
  EXPECT_GT(feedback.hand.position[2], rest_[2] + 0.04);
}

TEST_F(MujocoArmTest, TouchReadsOnlyNoiseWhenEmptyAndForceOnAGraspedRock) {
  core::ArmFeedback empty = arm_.Grasp();  // closing on nothing: noise, well under threshold
  EXPECT_GE(empty.left_touch, 0.0);
  EXPECT_GE(empty.right_touch, 0.0);
  EXPECT_LT(empty.left_touch, arm_.config().touch_threshold / 2);
  EXPECT_LT(empty.right_touch, arm_.config().touch_threshold / 2);
  EXPECT_LT(empty.finger_separation, 0.01);

  ASSERT_EQ(arm_.Separate(0.11).completion, Completion::kCompleted);
  EXPECT_NEAR(arm_.Sense().finger_separation, 0.11, 0.002);
  ASSERT_EQ(arm_.MoveTo(Above(0.15)).completion, Completion::kCompleted);
  ASSERT_EQ(arm_.MoveTo(Above(0.0)).completion, Completion::kCompleted);
  core::ArmFeedback held = arm_.Grasp();
  EXPECT_GT(held.left_touch, 1.0);
  EXPECT_GT(held.right_touch, 1.0);
  EXPECT_NEAR(held.finger_separation, 0.05, 0.003);  // the rock is 5 cm along y
  ASSERT_EQ(arm_.MoveTo(Above(0.2)).completion, Completion::kCompleted);
  EXPECT_GT(TrueBodyPosition(world_, rock_)[2] - rest_[2], 0.15);
  EXPECT_GT(arm_.Sense().left_touch, 1.0);
}

TEST_F(MujocoArmTest, CloseUntilTouchStopsAtTheRock) {
  ASSERT_EQ(arm_.Separate(0.11).completion, Completion::kCompleted);
  ASSERT_EQ(arm_.MoveTo(Above(0.15)).completion, Completion::kCompleted);
  ASSERT_EQ(arm_.MoveTo(Above(0.0)).completion, Completion::kCompleted);
  core::ArmFeedback feedback = arm_.CloseUntilTouch();
  EXPECT_GT(std::max(feedback.left_touch, feedback.right_touch), arm_.config().touch_threshold);
  EXPECT_GT(feedback.finger_separation, 0.045);
}

TEST_F(MujocoArmTest, UnreachableFrameIsReportedWithoutMoving) {
  core::HandFrame far = Above(0.0);
  far.position = {2.5, 0, 0.1};
  core::HandFrame before = TrueHandFrame(world_);
  core::ArmFeedback feedback = arm_.MoveTo(far);
  EXPECT_EQ(feedback.completion, Completion::kNotReachable);
  EXPECT_THAT(feedback.detail, ::testing::HasSubstr("no joint configuration"));
  EXPECT_LT(PositionDistance(TrueHandFrame(world_), before), 1e-4);
}

class ClutterTest : public MujocoArmTest {
 protected:
  ClutterTest() : MujocoArmTest("clutter.xml") {}
};

TEST_F(ClutterTest, TheObstacleStopsTheMoveFromHome) {
  core::ArmFeedback feedback = arm_.MoveTo(Above(0.15));
  EXPECT_EQ(feedback.completion, Completion::kSaturation) << feedback.detail;
}

}  // namespace
}  // namespace mend::sim
