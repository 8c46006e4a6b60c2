// Tests for sim/truth/rock_visibility.h: how much of the rock the robot's own body hides from a
// camera, in the shipped pickup scene.
#include "sim/truth/rock_visibility.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/physics/world.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

using core::operator+;
using core::operator-;
using core::operator*;

core::Vec3 CameraPosition(const World& world, int camera) {
  const double* p = world.data()->cam_xpos + 3 * camera;
  return {p[0], p[1], p[2]};
}

// Puts the rock's free body with its centre at `at` (no physics step: the pose alone).
void PlaceRockAt(World* world, const core::Vec3& at) {
  const mjModel* m = world->model();
  const int body = mj_name2id(m, mjOBJ_BODY, "rock1");
  ASSERT_GE(body, 0);
  const int qpos = m->jnt_qposadr[m->body_jntadr[body]];
  for (int i = 0; i < 3; ++i) world->data()->qpos[qpos + i] = at[i];
  mj_forward(m, world->data());
}

class RockVisibilityTest : public ::testing::Test {
 protected:
  RockVisibilityTest() : world_(testing::MjcfPath("pickup.xml")) {
    world_.ResetToHome();
    rock_geom_ = mj_name2id(world_.model(), mjOBJ_GEOM, "rock1_geom");
  }

  double Hidden(int camera) const {
    return HiddenByRobot(world_, TrueGeomShape(world_, rock_geom_), rock_geom_,
                         CameraPosition(world_, camera), camera);
  }

  World world_;
  int rock_geom_ = -1;
};

// In front of the robot at home, in view of both cameras: nothing of the robot is in the way,
// and the head the cameras sit in does not count.
TEST_F(RockVisibilityTest, ARockInFrontOfTheRobotAtHomeIsInFullView) {
  ASSERT_GE(rock_geom_, 0);
  for (const core::Vec3& at : {core::Vec3{0.6, 0.0, 0.03}, core::Vec3{0.5, -0.15, 0.03}}) {
    PlaceRockAt(&world_, at);
    EXPECT_EQ(Hidden(world_.index().eye_left), 0.0) << at[0] << ", " << at[1];
    EXPECT_EQ(Hidden(world_.index().eye_right), 0.0) << at[0] << ", " << at[1];
  }
}

// Behind the mast as the right camera sees it (on the line from the camera through the mast,
// beyond it): the mast hides most of the rock from that camera (as it does in the campaigns'
// LOCATE failures whose head error moved a camera above the mast).
TEST_F(RockVisibilityTest, ARockBehindTheMastIsHiddenFromTheCameraThatLooksThroughIt) {
  const int right = world_.index().eye_right;
  const core::Vec3 camera = CameraPosition(world_, right);
  const core::Vec3 mast{0.05, 0.35, 0.6};  // on the mast's axis (mjcf/jpl_robot.xml)
  PlaceRockAt(&world_, camera + 1.4 * (mast - camera));
  EXPECT_GT(Hidden(right), 0.5);
}

}  // namespace
}  // namespace mend::sim
