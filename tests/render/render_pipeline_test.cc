// Tests for render/camera_renderer.cc, render/stereo_capture.cc and render/camera_model.cc:
// rendering is deterministic, depth is metric and exact on the ground plane, and pixels and
// world points map into each other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <utility>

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

// The share of the window's pixels that differ from the full image's by more than `levels`
// in some channel, and the largest difference.
std::pair<double, int> WindowDifference(const CameraImage& full, const CameraImage& window,
                                        const PixelWindow& at, int levels) {
  int differing = 0, worst = 0;
  for (int row = 0; row < window.height; ++row) {
    for (int col = 0; col < window.width; ++col) {
      int pixel_worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int a = window.rgb[(row * window.width + col) * 3 + c];
        const int b = full.rgb[((row + at.y) * full.width + col + at.x) * 3 + c];
        pixel_worst = std::max(pixel_worst, std::abs(a - b));
      }
      differing += pixel_worst > levels;
      worst = std::max(worst, pixel_worst);
    }
  }
  return {static_cast<double>(differing) / (window.width * window.height), worst};
}

TEST_F(RenderPipelineTest, AWindowRendersTheFullImagesPixelsThere) {
  // the rock, the vehicle's edge and the ground's checker lie in these windows of the view
  const PixelWindow windows[] = {
      {203, 151, 100, 80}, {0, 0, 64, 48}, {517, 390, 123, 90}, {300, 200, 41, 37}};
  for (int samples : {0, 4}) {
    CameraRenderer renderer(world_.model(), {.shadows = false, .multisamples = samples});
    const int camera = world_.index().eye_left;
    const CameraImage full = renderer.Render(world_.data(), camera, 640, 480);
    for (const PixelWindow& at : windows) {
      FrameOptions frame;
      frame.window = at;
      const CameraImage window = renderer.Render(world_.data(), camera, 640, 480, nullptr, frame);
      ASSERT_EQ(window.width, at.width);
      ASSERT_EQ(window.height, at.height);
      ASSERT_EQ(window.depth.size(), static_cast<size_t>(at.width * at.height));
      // the same pixels, up to the rasteriser's rounding on a few edge pixels
      const auto [share, worst] = WindowDifference(full, window, at, 8);
      EXPECT_LT(share, 0.01) << samples << " samples, window at " << at.x << "," << at.y
                             << ": worst " << worst;
      for (int row = 0; row < at.height; row += 7) {
        for (int col = 0; col < at.width; col += 7) {
          EXPECT_NEAR(window.depth[row * at.width + col],
                      full.depth[(row + at.y) * 640 + col + at.x], 0.002);
        }
      }
    }
  }
}

TEST_F(RenderPipelineTest, AWindowsCalibrationProjectsToTheWindowsPixels) {
  CameraRenderer renderer(world_.model());
  const StereoRig rig{world_.index().eye_left, world_.index().eye_right, 640, 480};
  FrameOptions frame;
  frame.window = PixelWindow{120, 90, 200, 150};
  const StereoPair pair =
      CaptureStereo(&renderer, world_.data(), world_.data(), rig, nullptr, frame);
  const StereoPair whole = CaptureStereo(&renderer, world_.data(), world_.data(), rig);
  ASSERT_EQ(pair.right.width, 200);
  const core::Vec3 point = BackProject(whole.right_camera, 250.25, 101.5, 1.3);
  const auto pixel = Project(pair.right_camera, point);
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR((*pixel)[0], 130.25, 1e-9);
  EXPECT_NEAR((*pixel)[1], 11.5, 1e-9);
}

TEST_F(RenderPipelineTest, AWindowOutsideTheImageIsRefused) {
  CameraRenderer renderer(world_.model());
  FrameOptions frame;
  for (const PixelWindow& bad : {PixelWindow{600, 0, 41, 10}, PixelWindow{-1, 0, 10, 10},
                                 PixelWindow{0, 0, 0, 10}, PixelWindow{0, 470, 10, 11}}) {
    frame.window = bad;
    try {
      renderer.Render(world_.data(), world_.index().eye_left, 640, 480, nullptr, frame);
      ADD_FAILURE() << "window at " << bad.x << "," << bad.y << " was rendered";
    } catch (const RenderError& error) {
      EXPECT_THAT(error.what(), ::testing::HasSubstr("is not inside the 640x480 image"));
    }
  }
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
