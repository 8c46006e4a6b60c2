// Tests for sim/error_sources.cc: seeded draws, and how each error source shows in feedback.
#include "sim/errors/error_sources.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/truth/ground_truth.h"
#include "sim/units/mujoco_arm.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

TEST(ErrorSourcesTest, SameSeedSameDrawsOtherSeedOtherDraws) {
  ErrorConfig config;
  config.servo_probability = 0.5;
  config.pot_sigma.fill(0.002);
  ErrorSources a(config, 7), b(config, 7), c(config, 8);
  EXPECT_EQ(a.pot_offsets(), b.pot_offsets());
  EXPECT_NE(a.pot_offsets(), c.pot_offsets());
  for (int move = 0; move < 20; ++move) EXPECT_EQ(a.NextServoError(), b.NextServoError());
}

TEST(ErrorSourcesTest, ServoErrorHappensAtTheConfiguredRate) {
  ErrorConfig config;
  config.servo_probability = 0.3;
  ErrorSources sources(config, 1);
  int happened = 0;
  for (int move = 0; move < 2000; ++move) happened += sources.NextServoError()[1] != 0.0;
  EXPECT_NEAR(happened / 2000.0, 0.3, 0.04);
}

TEST(ErrorSourcesTest, NoErrorByDefault) {
  ErrorSources none;
  EXPECT_EQ(none.NextServoError(), (std::array<double, kArm>{}));
  EXPECT_EQ(none.pot_offsets(), (std::array<double, kPotChannels>{}));
}

core::HandFrame Target() {
  core::HandFrame frame;
  frame.approach = {0, 0, -1};
  frame.sliding = {0, 1, 0};
  frame.position = {0.6, 0.0, 0.18};
  return frame;
}

// Runs one MOVETO with `errors`; returns the feedback and the true hand frame.
std::pair<core::ArmFeedback, core::HandFrame> Move(ErrorSources* errors) {
  World world(testing::MjcfPath("pickup.xml"));
  MujocoArm arm(&world, errors);
  core::ArmFeedback feedback = arm.MoveTo(Target());
  return {feedback, TrueHandFrame(world)};
}

TEST(ErrorSourcesTest, PotOffsetShiftsReportedPoseButNotTruePose) {
  ErrorSources clean;
  auto [clean_feedback, clean_truth] = Move(&clean);

  ErrorSources offset;
  std::array<double, kPotChannels> pots{};
  pots[0] = 0.01;  // 10 mrad at the waist
  offset.set_pot_offsets(pots);
  auto [feedback, truth] = Move(&offset);

  // the true pose is what the servos reached: unchanged by a reading error
  EXPECT_LT(PositionDistance(truth, clean_truth), 1e-4);
  // the reading is shifted by exactly the offset...
  EXPECT_NEAR(feedback.joint_angles[0] - clean_feedback.joint_angles[0], 0.01, 1e-4);
  // ...so the reported hand moves sideways by radius * angle (the hand is 0.6 m out)
  double shift = feedback.hand.position[1] - clean_feedback.hand.position[1];
  EXPECT_NEAR(shift, 0.6 * 0.01, 3e-4);
}

TEST(ErrorSourcesTest, TrueAndBelievedPoseDifferExactlyByThePotOffsets) {
  ErrorSources errors;
  std::array<double, kPotChannels> pots{0.004, -0.003, 0.002, 0.01, -0.01, 0.005, 0, 0};
  errors.set_pot_offsets(pots);
  World world(testing::MjcfPath("pickup.xml"));
  MujocoArm arm(&world, &errors);
  core::ArmFeedback feedback = arm.MoveTo(Target());
  ArmJoints truth;
  for (int i = 0; i < kArm; ++i) {
    truth[i] = world.data()->qpos[world.index().qpos[i]];
    EXPECT_NEAR(feedback.joint_angles[i] - truth[i], pots[i], 1e-12) << "joint " << i;
  }
  // the believed frame is the forward kinematics of the readings, the true one of the truth
  EXPECT_LT(PositionDistance(TrueHandFrame(world), arm.HandFrameFor(truth)), 1e-9);
  ArmJoints readings;
  std::copy(feedback.joint_angles.begin(), feedback.joint_angles.end(), readings.begin());
  EXPECT_LT(PositionDistance(feedback.hand, arm.HandFrameFor(readings)), 1e-12);
}

TEST(ErrorSourcesTest, ServoErrorOffsetsTheTrueEndOfTheMove) {
  ErrorSources errors;
  const std::array<double, kArm> servo{0.0, 0.0, 0.02, 0.0, 0.0, 0.0};  // 2 cm of boom
  ErrorSources clean;
  auto [clean_feedback, clean_truth] = Move(&clean);
  errors.InjectServoError(servo);
  auto [feedback, truth] = Move(&errors);
  EXPECT_NEAR(feedback.joint_angles[2] - clean_feedback.joint_angles[2], 0.02, 5e-4);
  EXPECT_EQ(feedback.completion, core::Completion::kToleranceExceeded);
  EXPECT_NEAR(PositionDistance(truth, clean_truth), 0.02, 1e-3);
}

}  // namespace
}  // namespace mend::sim
