// Tests for sim/truth/outcome_labeller.cc: every outcome case that sim/episodes/outcome_setup.cc
// sets up in physics gets its catalogued name, and a knocked-over or pushed-away rock is
// uncatalogued.
#include "sim/truth/outcome_labeller.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <map>

#include "sim/episodes/outcome_setup.h"
#include "sim/errors/error_sources.h"
#include "sim/errors/rock_variation.h"
#include "sim/physics/model_loader.h"
#include "sim/units/mujoco_arm.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

const std::map<OutcomeCase, std::string>& Expected() {
  static const std::map<OutcomeCase, std::string> names = {
      {OutcomeCase::kLeftTouch, "LEFT-TOUCH"},
      {OutcomeCase::kRightTouch, "RIGHT-TOUCH"},
      {OutcomeCase::kDoubleTouch, "DOUBLE-TOUCH"},
      {OutcomeCase::kPalmTouch, "PALM-TOUCH"},
      {OutcomeCase::kInGrasp, "IN-GRASP"},
      {OutcomeCase::kOutsideGrasp, "OUTSIDE-GRASP"},
      {OutcomeCase::kSlideOutPositive, "SLIDE-OUT-POSITIVE"},
      {OutcomeCase::kSlideOutNegative, "SLIDE-OUT-NEGATIVE"}};
  return names;
}

bool IsSlideOut(OutcomeCase outcome) {
  return outcome == OutcomeCase::kSlideOutPositive || outcome == OutcomeCase::kSlideOutNegative;
}

// Sets the free joint of rock1 to `pos`, tilted `tilt` rad about x, and recomputes the scene.
void PoseRock(World* world, const core::Vec3& pos, double tilt) {
  const mjModel* m = world->model();
  const int body = RequireBody(m, "rock1", world->path());
  double* q = world->data()->qpos + m->jnt_qposadr[m->body_jntadr[body]];
  for (int i = 0; i < 3; ++i) q[i] = pos[i];
  q[3] = std::cos(tilt / 2);
  q[4] = std::sin(tilt / 2);
  q[5] = 0;
  q[6] = 0;
  world->Forward();
}

TEST(OutcomeLabellerTest, EverySetUpCaseGetsItsName) {
  World world(testing::MjcfPath("pickup.xml"));
  for (OutcomeCase outcome : AllOutcomeCases()) {
    SCOPED_TRACE(OutcomeName(outcome));
    const OutcomeSetup setup = SetUpOutcome(&world, outcome);
    ASSERT_TRUE(setup.happened) << OutcomeName(outcome) << ": " << setup.evidence;
    const OutcomeLabel label = IsSlideOut(outcome) ? LabelGraspSlideOut(world, setup.rock_before)
                                                   : LabelMoveHandToGrasp(world, setup.rock_before);
    EXPECT_EQ(label.outcome, Expected().at(outcome)) << label.description;
    EXPECT_NE(label.description.find("hand coordinates"), std::string::npos);
  }
}

TEST(OutcomeLabellerTest, TheSignatureSaysWhichPadsRestOnTheRockAndHowFarItReaches) {
  World world(testing::MjcfPath("pickup.xml"));
  const OutcomeSetup double_touch = SetUpOutcome(&world, OutcomeCase::kDoubleTouch);
  const OutcomeLabel both = LabelMoveHandToGrasp(world, double_touch.rock_before);
  ASSERT_EQ(both.outcome, "DOUBLE-TOUCH") << both.description;
  EXPECT_EQ(both.pads, "both");
  EXPECT_GT(both.reach_past_pads, 0) << both.description;  // past both pads' centres
  for (OutcomeCase one : {OutcomeCase::kLeftTouch, OutcomeCase::kRightTouch}) {
    const OutcomeSetup setup = SetUpOutcome(&world, one);
    const OutcomeLabel label = LabelMoveHandToGrasp(world, setup.rock_before);
    EXPECT_EQ(label.pads, one == OutcomeCase::kLeftTouch ? "left" : "right") << label.description;
    EXPECT_LT(label.reach_past_pads, 0) << label.description;  // short of the other pad
  }
  const OutcomeSetup in_grasp = SetUpOutcome(&world, OutcomeCase::kInGrasp);
  EXPECT_EQ(LabelMoveHandToGrasp(world, in_grasp.rock_before).pads, "none");
}

TEST(OutcomeLabellerTest, RockBesideTheClosedFingersThatDidNotMoveIsNoSlideOut) {
  // the pose captured after the GRASP: the rock lies beside the pads but did not move out
  World world(testing::MjcfPath("pickup.xml"));
  SetUpOutcome(&world, OutcomeCase::kSlideOutPositive);
  const OutcomeLabel label = LabelGraspSlideOut(world, CaptureRock(world));
  EXPECT_EQ(label.outcome, "uncatalogued") << label.description;
  EXPECT_NE(label.description.find("did not slide out"), std::string::npos) << label.description;
}

TEST(OutcomeLabellerTest, KnockedOverRockIsUncatalogued) {
  World world(testing::MjcfPath("pickup.xml"));
  const OutcomeSetup setup = SetUpOutcome(&world, OutcomeCase::kOutsideGrasp);
  const RockBefore before = setup.rock_before;
  // on its side, resting on its 6 x 6 cm face: half height 2.5 cm
  PoseRock(&world, {before.position[0], before.position[1], 0.0255}, M_PI / 2);
  for (const OutcomeLabel& label :
       {LabelMoveHandToGrasp(world, before), LabelGraspSlideOut(world, before)}) {
    EXPECT_EQ(label.outcome, "uncatalogued") << label.description;
    EXPECT_NE(label.description.find("knocked over: tilted 90 deg"), std::string::npos)
        << label.description;
  }
}

TEST(OutcomeLabellerTest, PushedAwayRockIsUncatalogued) {
  World world(testing::MjcfPath("pickup.xml"));
  const OutcomeSetup setup = SetUpOutcome(&world, OutcomeCase::kInGrasp);
  const RockBefore before = setup.rock_before;
  // the rock 42 mm along y from where it was placed: the hand left beside it
  PoseRock(&world, {before.position[0], before.position[1] + 0.042, before.position[2]}, 0);
  const OutcomeLabel label = LabelMoveHandToGrasp(world, before);
  EXPECT_EQ(label.outcome, "uncatalogued") << label.description;
  EXPECT_NE(label.description.find("pushed away 42 mm"), std::string::npos) << label.description;
}

TEST(OutcomeLabellerTest, RockHeldBetweenThePadsIsNoSlideOut) {
  World world(testing::MjcfPath("pickup.xml"));
  SetUpOutcome(&world, OutcomeCase::kInGrasp);
  const RockBefore before = CaptureRock(world);
  ErrorSources no_errors;
  MujocoArm arm(&world, &no_errors);
  arm.Grasp();
  world.Forward();
  const OutcomeLabel label = LabelGraspSlideOut(world, before);
  EXPECT_EQ(label.outcome, "uncatalogued") << label.description;
  EXPECT_NE(label.description.find("still between the pads"), std::string::npos)
      << label.description;
}

TEST(OutcomeLabellerTest, PalmOnTheRockBesideThePadsIsOutsideGrasp) {
  World world(testing::MjcfPath("pickup.xml"));
  SetUpOutcome(&world, OutcomeCase::kInGrasp);
  // the hand points down at (0.6, 0, 0.03), its palm face 5.5 cm up and 8 cm wide along y:
  // the rock beyond the left pad's outer face (6.7 cm), its top 1 mm into the palm
  PoseRock(&world, {0.6, 0.095, 0.056}, 0);
  const OutcomeLabel label = LabelMoveHandToGrasp(world, CaptureRock(world));
  EXPECT_EQ(label.outcome, "OUTSIDE-GRASP") << label.description;
  EXPECT_NE(label.description.find("the palm on the rock beside the pads; contacts with the "
                                   "rock: palm"),
            std::string::npos)
      << label.description;
}

TEST(OutcomeLabellerTest, OneFingerOnARockLongerThanTheOpenHandIsTheThesissFigure58) {
  World world(testing::MjcfPath("pickup.xml"));
  // 14 cm along the sliding vector (y), longer than the 13 cm the hand opens to
  RockVariation long_rock;
  long_rock.size = core::Vec3{0.025, 0.07, 0.03};
  ApplyRockVariation(&world, RequireBody(world.model(), "rock1", world.path()), long_rock);
  // the LEFT-TOUCH set-up: the hand 6.1 cm to the right, the left finger on the rock, the
  // hand's centre still over it, the right finger beside it
  const OutcomeSetup setup = SetUpOutcome(&world, OutcomeCase::kLeftTouch);
  const OutcomeLabel label = LabelMoveHandToGrasp(world, setup.rock_before);
  EXPECT_EQ(label.outcome, "uncatalogued") << label.description;
  EXPECT_EQ(label.description.rfind("one finger on a rock longer than the open hand; thesis "
                                    "Fig 5.8; contacts with the rock: left pad",
                                    0),
            0u)
      << label.description;
}

TEST(OutcomeLabellerTest, StillPlacedRockIsNotPushed) {
  World world(testing::MjcfPath("pickup.xml"));
  const OutcomeSetup setup = SetUpOutcome(&world, OutcomeCase::kInGrasp);
  const RockBefore now = CaptureRock(world);
  EXPECT_LT(std::hypot(now.position[0] - setup.rock_before.position[0],
                       now.position[1] - setup.rock_before.position[1]),
            kPushedAway);
  EXPECT_LT(now.tilt, 1.0);
}

TEST(OutcomeLabellerTest, MissingRockFailsClearly) {
  World world(testing::MjcfPath("pickup.xml"));
  try {
    CaptureRock(world, "rock9");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("rock9"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LabelMoveHandToGrasp(world, RockBefore{}, "rock9"), ModelError);
}

}  // namespace
}  // namespace mend::sim
