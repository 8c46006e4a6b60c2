// Tests for sim/units/arm_kinematics.cc: IK reaches random reachable frames and rejects others.
#include "sim/units/arm_kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "sim/physics/world.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

class ArmKinematicsTest : public ::testing::Test {
 protected:
  ArmKinematicsTest()
      : world_(testing::MjcfPath("pickup.xml")), kin_(world_.model(), world_.index()) {}

  ArmJoints Home() const {
    ArmJoints q;
    for (int i = 0; i < kArm; ++i) q[i] = world_.index().home_pose[i];
    return q;
  }

  World world_;
  ArmKinematics kin_;
};

TEST_F(ArmKinematicsTest, ForwardGivesOrthonormalHandAxes) {
  core::HandFrame frame = kin_.Forward(Home());
  EXPECT_NEAR(core::Norm(frame.approach), 1.0, 1e-9);
  EXPECT_NEAR(core::Norm(frame.sliding), 1.0, 1e-9);
  EXPECT_NEAR(core::Dot(frame.approach, frame.sliding), 0.0, 1e-9);
}

TEST_F(ArmKinematicsTest, ReachesFiftyRandomReachableTargetsWithinOneMillimetre) {
  // targets are frames of random configurations in the working part of the joint space, so
  // each is reachable; IK starts from the home pose, not from the configuration
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> waist(-1.5, 1.5), shoulder(-0.3, 1.0), boom(0.05, 0.55),
      roll(-1.5, 1.5), pitch(0.3, 1.6), hand(-1.5, 1.5);
  int reached = 0;
  for (int trial = 0; trial < 50; ++trial) {
    ArmJoints q{waist(rng), shoulder(rng), boom(rng), roll(rng), pitch(rng), hand(rng)};
    core::HandFrame target = kin_.Forward(q);
    IkResult result = kin_.Inverse(target, Home());
    ASSERT_TRUE(result.reached) << "trial " << trial << ": " << result.reason;
    core::HandFrame got = kin_.Forward(result.joints);
    EXPECT_LT(PositionDistance(got, target), 1e-3) << "trial " << trial;
    EXPECT_LT(OrientationDistance(got, target), 5e-3) << "trial " << trial;
    for (int j = 0; j < kArm; ++j) {
      const int joint = world_.index().joint[j];
      EXPECT_GE(result.joints[j], world_.model()->jnt_range[2 * joint]);
      EXPECT_LE(result.joints[j], world_.model()->jnt_range[2 * joint + 1]);
    }
    reached += result.reached;
  }
  EXPECT_EQ(reached, 50);
}

TEST_F(ArmKinematicsTest, RejectsFramesOutOfTheWorkspace) {
  core::HandFrame far;
  far.position = {2.5, 0.0, 0.2};  // 2.5 m: beyond the boom's reach
  IkResult result = kin_.Inverse(far, Home());
  EXPECT_FALSE(result.reached);
  EXPECT_GT(result.position_error, 0.5);
  EXPECT_THAT(result.reason, ::testing::HasSubstr("no joint configuration"));

  core::HandFrame below;
  below.position = {0.6, 0.0, -0.5};  // under the ground is still inside the sphere of reach
  below.approach = {0, 0, 1};         // but pointing up from below the arm base
  EXPECT_FALSE(kin_.Inverse(below, Home()).reached);
}

}  // namespace
}  // namespace mend::sim
