// Tests for sim/errors/camera_calibration_error.cc: seeded draws, and a rigid displacement of the
// whole head.
#include "sim/errors/camera_calibration_error.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "sim/physics/world.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

using core::operator-;

TEST(CameraCalibrationErrorTest, SameSeedSameErrorAndScaledSigma) {
  const CalibrationErrorConfig config = ScaledCalibrationError(0.01);
  EXPECT_NEAR(config.angle_sigma, M_PI / 180, 1e-12);
  const CameraCalibrationError a(config, 7), b(config, 7), c(config, 8);
  EXPECT_EQ(a.rotation(), b.rotation());
  EXPECT_EQ(a.offset(), b.offset());
  EXPECT_NE(a.offset(), c.offset());
  EXPECT_TRUE(CameraCalibrationError(ScaledCalibrationError(0), 7).none());
  EXPECT_FALSE(a.none());
}

TEST(CameraCalibrationErrorTest, MovesBothCamerasRigidly) {
  World world(testing::MjcfPath("pickup.xml"));
  const int left = world.index().eye_left, right = world.index().eye_right;
  const auto error = CameraCalibrationError::Fixed({0, 0, 0.02}, {0.01, 0, 0});
  const auto poses = error.TruePoses(world.data(), left, right);
  const auto nominal_left = render::CameraPoseOf(world.data(), left);
  const auto nominal_right = render::CameraPoseOf(world.data(), right);
  // the baseline keeps its length
  EXPECT_NEAR(core::Norm(poses[0].position - poses[1].position),
              core::Norm(nominal_left.position - nominal_right.position), 1e-12);
  // the midpoint moves by the offset only
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(0.5 * (poses[0].position[i] + poses[1].position[i]),
                0.5 * (nominal_left.position[i] + nominal_right.position[i]) + (i == 0 ? 0.01 : 0),
                1e-12);
  }
  // the optical axis turns by the rotation's angle
  const core::Vec3 before{nominal_left.xmat[2], nominal_left.xmat[5], nominal_left.xmat[8]};
  const core::Vec3 after{poses[0].xmat[2], poses[0].xmat[5], poses[0].xmat[8]};
  const double horizontal_before = std::atan2(before[1], before[0]);
  const double horizontal_after = std::atan2(after[1], after[0]);
  EXPECT_NEAR(horizontal_after - horizontal_before, 0.02, 1e-9);
}

}  // namespace
}  // namespace mend::sim
