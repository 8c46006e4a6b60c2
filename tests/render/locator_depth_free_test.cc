// Tests for render/object_locator.cc and render/hand_locator.cc on rendered pairs: neither
// reads the observed pair's depth (overwriting it with garbage changes nothing), so LOCATE
// and LOCATE-RELATIVE-TO-HAND see depth only through stereo.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <limits>
#include <random>

#include "render/camera_renderer.h"
#include "render/gl_context.h"
#include "render/hand_locator.h"
#include "render/image_noise.h"
#include "render/object_locator.h"
#include "render/stereo_capture.h"
#include "sim/errors/camera_calibration_error.h"
#include "sim/errors/rock_placement.h"
#include "sim/physics/world.h"
#include "sim/truth/ground_truth.h"
#include "sim/units/mujoco_arm.h"
#include "sim/units/mujoco_eye.h"

namespace mend::render {
namespace {

using core::operator+;
using core::operator-;

// Replaces both depth buffers of `pair` with nonsense: random distances and NaNs.
void GarbleDepth(StereoPair* pair, uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (CameraImage* image : {&pair->left, &pair->right}) {
    image->depth.resize(image->width * image->height);
    for (float& d : image->depth) {
      const uint64_t bits = rng();
      d = bits % 7 == 0 ? std::numeric_limits<float>::quiet_NaN()
                        : static_cast<float>(0.05 + (bits >> 40) * 1e-6);
    }
  }
}

class LocatorDepthFreeTest : public ::testing::Test {
 protected:
  void SetUp() override { EnsureThreadGlContext(); }
  sim::World world_{std::string(MEND_TEST_DATA_DIR) + "/mjcf/pickup.xml"};
  int rock_ = sim::RequireBody(world_.model(), "rock1", world_.path());
  ColourClass colour_ = SaturatedColourClass({0.85, 0.32, 0.1});
};

TEST_F(LocatorDepthFreeTest, LocateDoesNotReadTheObservedDepth) {
  ASSERT_TRUE(sim::PlaceRock(&world_, rock_, {0.55, -0.1, 0.9}));
  mj_kinematics(world_.model(), world_.data());
  mj_camlight(world_.model(), world_.data());
  CameraRenderer renderer(world_.model(), {.shadows = false, .multisamples = 4});
  const StereoRig rig{world_.index().eye_left, world_.index().eye_right, 640, 480};
  StereoPair pair = CaptureStereo(&renderer, world_.data(), world_.data(), rig);
  ASSERT_EQ(pair.left.depth.size(), 640u * 480u);  // rendered with its depth, to garble it
  AddImageNoise(&pair.left, 2.0, 11);
  AddImageNoise(&pair.right, 2.0, 12);
  const ObjectEstimate before = LocateObject(pair, colour_, "ROCK1");
  ASSERT_EQ(before.result.completion, core::Completion::kCompleted) << before.result.detail;
  const core::Vec3 truth = sim::TrueBodyPosition(world_, rock_);
  EXPECT_LT(core::Norm(before.result.location - truth), 0.010) << before.result.detail;

  GarbleDepth(&pair, 5);
  const ObjectEstimate garbled = LocateObject(pair, colour_, "ROCK1");
  EXPECT_EQ(garbled.result.location, before.result.location);
  EXPECT_EQ(garbled.result.width, before.result.width);
  EXPECT_EQ(garbled.result.detail, before.result.detail);
  pair.left.depth.clear();
  pair.right.depth.clear();
  EXPECT_EQ(LocateObject(pair, colour_, "ROCK1").result.detail, before.result.detail);
}

TEST_F(LocatorDepthFreeTest, HandOffsetDoesNotReadTheObservedDepth) {
  sim::ErrorSources no_errors;
  sim::MujocoArm arm(&world_, &no_errors);
  core::HandFrame above;
  above.position = {0.65, -0.06, 0.22};
  ASSERT_EQ(arm.MoveTo(above).completion, core::Completion::kCompleted);
  const auto calibration = sim::CameraCalibrationError::Fixed({0, 0.0175, 0.0}, {0, 0.01, 0});
  sim::MujocoEye eye(&world_, &arm, &calibration);
  StereoPair seen = eye.Capture();
  EXPECT_TRUE(seen.left.depth.empty());  // the EYE's cameras give no depth at all
  const StereoPair expected = eye.CaptureBelief();
  const core::Vec3 hand = arm.Sense().hand.position;
  const HandOffset before = MeasureHandOffset(seen, expected, hand);
  ASSERT_TRUE(before.seen) << before.why;
  // the head is 1 degree and 1 cm off: the eye sees the hand a few centimetres away
  EXPECT_GT(core::Norm(before.offset), 0.01);
  GarbleDepth(&seen, 9);
  const HandOffset garbled = MeasureHandOffset(seen, expected, hand);
  ASSERT_TRUE(garbled.seen);
  EXPECT_EQ(garbled.offset, before.offset);
}

}  // namespace
}  // namespace mend::render
