// Tests for sim/mujoco_eye.cc (with render/object_locator.cc and render/hand_locator.cc):
// LOCATE from the rendered pair is within the accuracy target, a calibration error biases it
// and LOCATE-RELATIVE-TO-HAND cancels that bias, and an object it cannot see is NOT-FOUND.
#include "sim/units/mujoco_eye.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim/errors/rock_placement.h"
#include "sim/truth/ground_truth.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

using core::operator+;
using core::operator-;
using ::testing::HasSubstr;

class MujocoEyeTest : public ::testing::Test {
 protected:
  World world_{testing::MjcfPath("pickup.xml")};
  ErrorSources no_errors_;
  MujocoArm arm_{&world_, &no_errors_};
  int rock_ = RequireBody(world_.model(), "rock1", world_.path());
};

TEST_F(MujocoEyeTest, LocateOnFixedPlacementsIsWithinTheTarget) {
  MujocoEye eye(&world_, &arm_);
  const RockPose placements[] = {{0.6, 0, 0}, {0.5, -0.2, 0.7}, {0.65, 0.15, 2.2}};
  for (const RockPose& pose : placements) {
    ASSERT_TRUE(PlaceRock(&world_, rock_, pose));
    const core::LocateResult located = eye.Locate("ROCK1");
    ASSERT_EQ(located.completion, core::Completion::kCompleted) << located.detail;
    const core::Vec3 truth = TrueBodyPosition(world_, rock_);
    EXPECT_LT(core::Norm(located.location - truth), 0.010) << located.detail;
    // 6 x 5 x 6 cm: the fingers close across the 5 cm side, the long axis is the 6 cm one
    EXPECT_NEAR(located.width, 0.05, 0.005);
    EXPECT_NEAR(located.height, 0.06, 0.005);
    EXPECT_NEAR(located.support_level, 0.0, 0.005);
    const double long_axis = std::atan2(located.orientation[1], located.orientation[0]);
    const double off = std::remainder(long_axis - pose.yaw, M_PI);
    EXPECT_LT(std::abs(off), 0.15) << "orientation " << long_axis << " for yaw " << pose.yaw;
    EXPECT_NEAR(core::Dot(located.orientation, located.grasp_direction), 0.0, 1e-9);
  }
}

TEST_F(MujocoEyeTest, VisibleSurfaceBiasIsCorrected) {
  MujocoEye eye(&world_, &arm_);
  ASSERT_TRUE(PlaceRock(&world_, rock_, {0.6, 0, 0.3}));
  const render::ObjectEstimate estimate = eye.LocateDetailed("ROCK1");
  const core::Vec3 truth = TrueBodyPosition(world_, rock_);
  // the centroid of what is visible (the top and the near sides) is well off the centre
  EXPECT_GT(core::Norm(estimate.visible_centroid - truth), 0.012);
  EXPECT_LT(core::Norm(estimate.result.location - truth), 0.005);
}

TEST_F(MujocoEyeTest, RelativeToHandCancelsAKnownCalibrationOffset) {
  // the head is 1 degree off in pitch and yaw and 1 cm off sideways
  const CameraCalibrationError calibration =
      CameraCalibrationError::Fixed({0, 0.0175, 0.0175}, {0, 0.01, 0});
  MujocoEye eye(&world_, &arm_, &calibration);
  ASSERT_TRUE(PlaceRock(&world_, rock_, {0.6, -0.05, 0.4}));
  const core::Vec3 truth = TrueBodyPosition(world_, rock_);
  const core::LocateResult located = eye.Locate("ROCK1");
  ASSERT_EQ(located.completion, core::Completion::kCompleted) << located.detail;
  const double locate_error = core::Norm(located.location - truth);
  EXPECT_GT(locate_error, 0.02) << "the calibration error should bias LOCATE";

  core::HandFrame above;  // APPROACH: above the located rock, beyond it from the head
  above.position = located.location + core::Vec3{0.05, -0.06, 0.18};
  above.sliding = located.grasp_direction;
  ASSERT_EQ(arm_.MoveTo(above).completion, core::Completion::kCompleted);
  const core::LocateResult relative = eye.LocateRelativeToHand("ROCK1");
  ASSERT_EQ(relative.completion, core::Completion::kCompleted) << relative.detail;
  const double lrth_error = core::Norm(relative.location - TrueBodyPosition(world_, rock_));
  EXPECT_LT(lrth_error, locate_error / 3) << relative.detail;
  EXPECT_LT(lrth_error, 0.012) << relative.detail;
}

TEST_F(MujocoEyeTest, RelativeToHandNeedsTheHandInView) {
  MujocoEye eye(&world_, &arm_);  // the home pose is swung out of the head's view
  const core::LocateResult result = eye.LocateRelativeToHand("ROCK1");
  EXPECT_EQ(result.completion, core::Completion::kNotFound);
  EXPECT_THAT(result.detail, HasSubstr("the hand is not"));
}

TEST_F(MujocoEyeTest, RockOutOfViewIsNotFound) {
  MujocoEye eye(&world_, &arm_);
  ASSERT_TRUE(PlaceRock(&world_, rock_, {-1.5, 0, 0}));  // behind the vehicle
  const core::LocateResult result = eye.Locate("ROCK1");
  EXPECT_EQ(result.completion, core::Completion::kNotFound);
  EXPECT_THAT(result.detail, HasSubstr("ROCK1 not seen in the left image"));
}

TEST_F(MujocoEyeTest, UnknownObjectIsNotFound) {
  MujocoEye eye(&world_, &arm_);
  const core::LocateResult result = eye.Locate("ROCK9");
  EXPECT_EQ(result.completion, core::Completion::kNotFound);
  EXPECT_THAT(result.detail, HasSubstr("no geom 'rock9_geom'"));
}

TEST(MujocoEyeOcclusionTest, OccludedRockIsNotFound) {
  World world(testing::TestDataPath("occluded_rock.xml"));
  ErrorSources no_errors;
  MujocoArm arm(&world, &no_errors);
  MujocoEye eye(&world, &arm);
  const core::LocateResult result = eye.Locate("ROCK1");
  EXPECT_EQ(result.completion, core::Completion::kNotFound);
  EXPECT_THAT(result.detail, HasSubstr("out of view or occluded"));
}

TEST_F(MujocoEyeTest, SameSceneGivesTheSameEstimateByteForByte) {
  MujocoEye eye(&world_, &arm_);
  const core::LocateResult a = eye.Locate("ROCK1");
  const core::LocateResult b = eye.Locate("ROCK1");
  EXPECT_EQ(a.location, b.location);
  EXPECT_EQ(a.detail, b.detail);
}

}  // namespace
}  // namespace mend::sim
