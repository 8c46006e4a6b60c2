// LOCATE-RELATIVE-TO-HAND sees a hand that a potentiometer offset has displaced, where the
// potentiometer readings say the hand is on target (thesis 2.3: the hand's position error is
// measured with the eye, near the object).
#include <gtest/gtest.h>

#include "sim/errors/rock_placement.h"
#include "sim/truth/ground_truth.h"
#include "sim/units/mujoco_eye.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

using core::operator+;
using core::operator-;

struct Seen {
  core::ArmFeedback move;      // the MOVETO above the rock
  core::Vec3 believed_hand{};  // where the readings put the grasp point
  core::Vec3 true_hand{};      // where it is
  core::Vec3 rock{};           // the rock's true centre
  core::LocateResult relative;
};

// Moves the hand above a rock at `pose` with waist offset `waist` and runs LRTH.
Seen LookAtHand(double waist, const RockPose& pose) {
  World world(testing::MjcfPath("pickup.xml"));
  ErrorSources errors;  // default converters and touch noise
  std::array<double, kPotChannels> pots{};
  pots[0] = waist;
  errors.set_pot_offsets(pots);
  MujocoArm arm(&world, &errors);
  MujocoEye eye(&world, &arm);
  const int rock = RequireBody(world.model(), "rock1", world.path());
  EXPECT_TRUE(PlaceRock(&world, rock, pose));
  Seen seen;
  seen.rock = TrueBodyPosition(world, rock);
  core::HandFrame above;  // APPROACH: above the rock, beyond it from the head
  above.position = seen.rock + core::Vec3{0.05, -0.06, 0.18};
  above.sliding = {0, 1, 0};
  seen.move = arm.MoveTo(above);
  seen.believed_hand = seen.move.hand.position;
  seen.true_hand = TrueHandFrame(world).position;
  seen.relative = eye.LocateRelativeToHand("ROCK1");
  return seen;
}

TEST(PotOffsetEyeTest, RelativeToHandSeesTheDisplacedHandTheReadingsHide) {
  const RockPose poses[] = {{0.6, -0.05, 0.4}, {0.55, 0.05, 1.2}, {0.62, 0.0, 2.0}};
  for (const RockPose& pose : poses) {
    const Seen clean = LookAtHand(0.0, pose);
    const Seen offset = LookAtHand(0.03, pose);  // 30 mrad: about 19 mm at the hand
    ASSERT_EQ(offset.relative.completion, core::Completion::kCompleted) << offset.relative.detail;
    ASSERT_EQ(clean.relative.completion, core::Completion::kCompleted) << clean.relative.detail;

    // the readings report the hand on target in both runs...
    EXPECT_EQ(offset.move.completion, core::Completion::kCompleted) << offset.move.detail;
    EXPECT_LT(core::Norm(offset.believed_hand - clean.believed_hand), 0.002);
    // ...but the true hand is displaced
    const core::Vec3 displacement = offset.believed_hand - offset.true_hand;
    EXPECT_GT(core::Norm(displacement), 0.015);

    // LRTH puts the rock where the arm, by its readings, must go to reach it: the true rock
    // plus the hand's hidden displacement. Without the offset it is the rock itself.
    const core::Vec3 expected = offset.rock + displacement;
    EXPECT_LT(core::Norm(offset.relative.location - expected), 0.006) << offset.relative.detail;
    EXPECT_GT(core::Norm(offset.relative.location - offset.rock), 0.010) << offset.relative.detail;
    EXPECT_LT(core::Norm(clean.relative.location - clean.rock), 0.006) << clean.relative.detail;
  }
}

}  // namespace
}  // namespace mend::sim
