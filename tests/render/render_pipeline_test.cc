// Tests for render/camera_renderer.cc, render/stereo_capture.cc and render/camera_model.cc:
// rendering is deterministic, depth is metric and exact on the ground plane, and pixels and
// world points map into each other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "render/camera_model.h"
#include "render/camera_renderer.h"
#include "render/gl_context.h"
#include "render/stereo_capture.h"
#include "sim/physics/world.h"

namespace mend::render {
namespace {

class RenderPipelineTest : public ::testing::Test {
 protected:
  void SetUp() override { EnsureThreadGlContext(); }
  sim::World world_{std::string(MEND_TEST_DATA_DIR) + "/mjcf/pickup.xml"};
};

TEST_F(RenderPipelineTest, SameSceneRendersTheSamePixelsTwice) {
  CameraRenderer renderer(world_.model());
  const StereoRig rig{world_.index().eye_left, world_.index().eye_right, 320, 240};
  const StereoPair a = CaptureStereo(&renderer, world_.data(), world_.data(), rig);
  const StereoPair b = CaptureStereo(&renderer, world_.data(), world_.data(), rig);
  EXPECT_EQ(a.left.rgb, b.left.rgb);
  EXPECT_EQ(a.right.rgb, b.right.rgb);
  EXPECT_EQ(a.left.depth, b.left.depth);
  // and the two eyes do see different images
  EXPECT_NE(a.left.rgb, a.right.rgb);
}

TEST_F(RenderPipelineTest, DepthMatchesTheAnalyticGroundPlane) {
  CameraRenderer renderer(world_.model());
  const int camera = world_.index().eye_left;
  const CameraImage image = renderer.Render(world_.data(), camera, 320, 240);
  const PinholeCamera pinhole = CameraFromModel(world_.model(), world_.data(), camera, 320, 240);
  // the top-left quarter of the view is bare ground (the rock and vehicle are elsewhere)
  int checked = 0;
  double worst = 0;
  for (int row = 0; row < 120; ++row) {
    for (int col = 0; col < 120; ++col) {
      // the depth at which the pixel's ray meets z = 0
      const core::Vec3 at_one = BackProject(pinhole, col, row, 1.0);
      const double dz = at_one[2] - pinhole.pose.position[2];
      ASSERT_LT(dz, 0) << "the ray of pixel " << col << "," << row << " does not go down";
      const double expected = -pinhole.pose.position[2] / dz;
      worst = std::max(worst, std::abs(image.depth[row * 320 + col] - expected));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 120 * 120);
  EXPECT_LT(worst, 0.0005) << "depth off the ground plane by " << worst << " m";
}

TEST_F(RenderPipelineTest, ProjectInvertsBackProject) {
  const PinholeCamera pinhole =
      CameraFromModel(world_.model(), world_.data(), world_.index().eye_right, 320, 240);
  const core::Vec3 point = BackProject(pinhole, 37.5, 201.25, 1.4);
  auto pixel = Project(pinhole, point);
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR((*pixel)[0], 37.5, 1e-9);
  EXPECT_NEAR((*pixel)[1], 201.25, 1e-9);
  EXPECT_NEAR(ToCameraFrame(pinhole.pose, point)[2], 1.4, 1e-9);
}

TEST_F(RenderPipelineTest, PoseOverrideMovesTheImageButNotTheModel) {
  CameraRenderer renderer(world_.model());
  const int camera = world_.index().eye_left;
  const CameraImage nominal = renderer.Render(world_.data(), camera, 320, 240);
  CameraPose moved = CameraPoseOf(world_.data(), camera);
  moved.position[2] += 0.05;
  const CameraImage shifted = renderer.Render(world_.data(), camera, 320, 240, &moved);
  EXPECT_NE(nominal.rgb, shifted.rgb);
  const CameraImage again = renderer.Render(world_.data(), camera, 320, 240);
  EXPECT_EQ(nominal.rgb, again.rgb);
}

TEST_F(RenderPipelineTest, ShadowsChangeThePixels) {
  CameraRenderer renderer(world_.model(), {.shadows = true, .multisamples = -1});
  const CameraImage with = renderer.Render(world_.data(), world_.index().overview, 320, 240);
  renderer.set_shadows(false);
  const CameraImage without = renderer.Render(world_.data(), world_.index().overview, 320, 240);
  EXPECT_NE(with.rgb, without.rgb);
}

}  // namespace
}  // namespace mend::render
