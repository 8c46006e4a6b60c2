// Tests for render/gl_context.cc and render/camera_renderer.cc: headless rendering works with
// the compiled backend, and depth comes back in metres with rows top-down.
#include "render/camera_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "render/gl_context.h"
#include "sim/physics/world.h"

namespace mend::render {
namespace {

class CameraRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = new GlContext(); }
  static void TearDownTestSuite() { delete context_; }
  static GlContext* context_;
};
GlContext* CameraRendererTest::context_ = nullptr;

bool IsRockColour(const unsigned char* p) {
  return p[0] > 120 && p[0] > 2 * p[1] && p[0] > 3 * p[2];
}

TEST_F(CameraRendererTest, ContextReportsItsRenderer) {
  EXPECT_THAT(std::string(CompiledGlBackend()), ::testing::AnyOf("OSMesa", "EGL"));
  EXPECT_FALSE(context_->renderer().empty());
}

TEST_F(CameraRendererTest, StereoCameraSeesTheRockAtItsDepth) {
  sim::World world(std::string(MEND_TEST_DATA_DIR) + "/mjcf/pickup.xml");
  // with shadows: the lit faces of the rock stay below saturation, so IsRockColour holds
  CameraRenderer renderer(world.model(), {.shadows = true, .multisamples = -1});
  const int camera = world.index().eye_left;
  CameraImage image = renderer.Render(world.data(), camera, 320, 240);
  ASSERT_EQ(image.rgb.size(), 320u * 240u * 3u);

  // the rock's pixels: some, clustered, nearer than the ground behind them
  int count = 0;
  double row_sum = 0, depth_sum = 0;
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      if (IsRockColour(&image.rgb[(row * image.width + col) * 3])) {
        ++count;
        row_sum += row;
        depth_sum += image.depth[row * image.width + col];
      }
    }
  }
  ASSERT_GT(count, 30) << "the rock is not in the left camera's view";
  // the expected depth of the rock centre along the optical axis
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const double* cam = d->cam_xpos + 3 * camera;
  const double* axes = d->cam_xmat + 9 * camera;
  const double* rock = d->xpos + 3 * mj_name2id(m, mjOBJ_BODY, "rock1");
  double along = 0;
  for (int i = 0; i < 3; ++i) along -= (rock[i] - cam[i]) * axes[3 * i + 2];  // camera looks -z
  EXPECT_NEAR(depth_sum / count, along, 0.04);  // visible surface is within a few cm of the centre
  // the rock is below the image centre row-wise iff it is below the optical axis: check the
  // rows are top-down by the vertical image coordinate of its projection
  double up = 0;
  for (int i = 0; i < 3; ++i) up += (rock[i] - cam[i]) * axes[3 * i + 1];
  const double fy = (image.height / 2.0) / std::tan(m->cam_fovy[camera] * M_PI / 360.0);
  const double expected_row = (image.height - 1) / 2.0 - fy * up / along;
  // the blob sits a few pixels above the centre's projection (you see the top face); rows
  // stored bottom-up would put it near row 239 - 136 = 103
  EXPECT_NEAR(row_sum / count, expected_row, 10.0);
}

TEST_F(CameraRendererTest, RejectsImagesLargerThanTheOffscreenBuffer) {
  sim::World world(std::string(MEND_TEST_DATA_DIR) + "/mjcf/pickup.xml");
  CameraRenderer renderer(world.model());
  try {
    renderer.Render(world.data(), world.index().overview, 4000, 3000);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("exceeds the off-screen buffer 640x480"));
  }
}

// A renderer made without shadows has no shadow map: it renders, and refuses to turn them on;
// one made with shadows turns them off and on again, and its flat image is the other's.
TEST_F(CameraRendererTest, ShadowsNeedARendererMadeWithThem) {
  sim::World world(std::string(MEND_TEST_DATA_DIR) + "/mjcf/pickup.xml");
  const int camera = world.index().eye_left;
  CameraRenderer flat(world.model(), {.shadows = false, .multisamples = 0});
  const CameraImage flat_image = flat.Render(world.data(), camera, 160, 120);
  try {
    flat.set_shadows(true);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("made without shadows"));
  }
  EXPECT_FALSE(flat.options().shadows);
  EXPECT_EQ(flat.Render(world.data(), camera, 160, 120).rgb, flat_image.rgb);

  CameraRenderer shadowed(world.model(), {.shadows = true, .multisamples = 0});
  const CameraImage with_shadows = shadowed.Render(world.data(), camera, 160, 120);
  shadowed.set_shadows(false);
  EXPECT_EQ(shadowed.Render(world.data(), camera, 160, 120).rgb, flat_image.rgb);
  shadowed.set_shadows(true);
  EXPECT_EQ(shadowed.Render(world.data(), camera, 160, 120).rgb, with_shadows.rgb);
  EXPECT_NE(with_shadows.rgb, flat_image.rgb);
}

}  // namespace
}  // namespace mend::render
