#include "sim/episodes/outcome_setup.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>

#include "sim/errors/rock_placement.h"
#include "sim/physics/contacts.h"
#include "sim/truth/ground_truth.h"
#include "sim/units/mujoco_arm.h"

namespace mend::sim {
namespace {

using core::operator+;

constexpr double kRockX = 0.6;      // where the rock is put (on the x axis, yaw 0)
constexpr double kSlippery = 0.05;  // sliding friction of the SLIDE-OUT set-up

struct Geoms {
  HandGeoms hand;
  int rock, ground;
};

Geoms FindGeoms(const World& world, const std::string& rock_body) {
  const mjModel* m = world.model();
  const int body = RequireBody(m, rock_body, world.path());
  return {RequireHandGeoms(world), m->body_geomadr[body], mj_name2id(m, mjOBJ_GEOM, "ground")};
}

// Opens to `separation`, moves 15 cm above `target` and then down to it (vertical approach,
// fingers closing along y unless `frame` says otherwise).
void DriveHand(MujocoArm* arm, double separation, core::HandFrame frame) {
  arm->Separate(separation);
  const core::Vec3 target = frame.position;
  frame.position = target + core::Vec3{-0.15 * frame.approach[0], -0.15 * frame.approach[1],
                                       -0.15 * frame.approach[2]};
  arm->MoveTo(frame);
  frame.position = target;
  arm->MoveTo(frame);
}

core::HandFrame Down(double x, double y, double z) {
  core::HandFrame frame;
  frame.position = {x, y, z};
  frame.approach = {0, 0, -1};
  frame.sliding = {0, 1, 0};
  return frame;
}

std::string ContactEvidence(const World& world, const Geoms& g) {
  const HandContacts c = RockContacts(world, g.hand, world.model()->geom_bodyid[g.rock]);
  return DescribeContacts({c.left, c.right, c.palm, ""});
}

}  // namespace

const std::vector<OutcomeCase>& AllOutcomeCases() {
  static const std::vector<OutcomeCase> all = {
      OutcomeCase::kLeftTouch,        OutcomeCase::kRightTouch,      OutcomeCase::kDoubleTouch,
      OutcomeCase::kPalmTouch,        OutcomeCase::kInGrasp,         OutcomeCase::kOutsideGrasp,
      OutcomeCase::kSlideOutPositive, OutcomeCase::kSlideOutNegative};
  return all;
}

std::string OutcomeName(OutcomeCase outcome) {
  switch (outcome) {
    case OutcomeCase::kLeftTouch:
      return "left-touch";
    case OutcomeCase::kRightTouch:
      return "right-touch";
    case OutcomeCase::kDoubleTouch:
      return "double-touch";
    case OutcomeCase::kPalmTouch:
      return "palm-touch";
    case OutcomeCase::kInGrasp:
      return "in-grasp";
    case OutcomeCase::kOutsideGrasp:
      return "outside-grasp";
    case OutcomeCase::kSlideOutPositive:
      return "slide-out-positive";
    case OutcomeCase::kSlideOutNegative:
      return "slide-out-negative";
  }
  return "unknown";
}

std::string OutcomeCaption(OutcomeCase outcome) {
  switch (outcome) {
    case OutcomeCase::kLeftTouch:
      return "MOVE-HAND-TO-GRASP LEFT-TOUCH: the hand came down 6 cm to the right of the rock; "
             "the left finger (+sliding) landed on it and the move saturated";
    case OutcomeCase::kRightTouch:
      return "MOVE-HAND-TO-GRASP RIGHT-TOUCH: the hand came down 6 cm to the left of the rock; "
             "the right finger landed on it";
    case OutcomeCase::kDoubleTouch:
      return "MOVE-HAND-TO-GRASP DOUBLE-TOUCH: fingers opened to 3 cm, narrower than the 5 cm "
             "rock; both landed on its top";
    case OutcomeCase::kPalmTouch:
      return "MOVE-HAND-TO-GRASP PALM-TOUCH: a horizontal approach along x; the rock between "
             "the fingers, against the palm";
    case OutcomeCase::kInGrasp:
      return "MOVE-HAND-TO-GRASP IN-GRASP: the hand reached the grasp point with the rock "
             "between the open fingers, touching nothing";
    case OutcomeCase::kOutsideGrasp:
      return "MOVE-HAND-TO-GRASP OUTSIDE-GRASP: the hand reached the ground level 10 cm beyond "
             "the rock (along x), touching nothing";
    case OutcomeCase::kSlideOutPositive:
      return "GRASP SLIDE-OUT (+x side): the rock, turned 45 degrees and caught near a corner, "
             "was squeezed out of the closing fingers along +x";
    case OutcomeCase::kSlideOutNegative:
      return "GRASP SLIDE-OUT (-x side): mirror of the above, squeezed out along -x";
  }
  return "";
}

namespace {

// The GRASP SLIDE-OUT set-up: a slippery rock turned 45 degrees, the hand down with its
// centre `side` * 3.4 cm from the rock's along x (the pads catch it near a corner), GRASP.
OutcomeSetup SlideOut(World* world, MujocoArm* arm, const Geoms& g, int body,
                      const std::string& rock_body, double side) {
  // a slippery rock, pads and ground: MuJoCo takes the larger friction of two geoms
  mjModel* m = world->mutable_model();
  const int slippery[4] = {g.rock, g.hand.pad_left, g.hand.pad_right, g.ground};
  double saved[4];
  for (int i = 0; i < 4; ++i) {
    if (slippery[i] < 0) continue;
    saved[i] = m->geom_friction[3 * slippery[i]];
    m->geom_friction[3 * slippery[i]] = kSlippery;
  }
  PlaceRock(world, body, {kRockX, 0, M_PI / 4});
  DriveHand(arm, 0.11, Down(kRockX - side * 0.034, 0, 0.035));
  const core::Vec3 before = TrueBodyPosition(*world, body);
  const RockBefore rock_before = CaptureRock(*world, rock_body);
  const core::ArmFeedback grasped = arm->Grasp();
  world->StepFor(0.5);
  const core::Vec3 after = TrueBodyPosition(*world, body);
  for (int i = 0; i < 4; ++i) {
    if (slippery[i] >= 0) m->geom_friction[3 * slippery[i]] = saved[i];
  }
  OutcomeSetup setup;
  setup.rock_before = rock_before;
  const double moved = side * (after[0] - before[0]);
  const bool held =
      InContact(*world, g.hand.pad_left, g.rock) && InContact(*world, g.hand.pad_right, g.rock);
  setup.happened = moved > 0.01 && !held && grasped.finger_separation < 0.045;
  char text[200];
  std::snprintf(text, sizeof text,
                "the rock moved %.1f mm along %sx during GRASP; fingers closed to %.1f mm; ",
                moved * 1000, side > 0 ? "+" : "-", grasped.finger_separation * 1000);
  setup.evidence = text + ContactEvidence(*world, g);
  return setup;
}

}  // namespace

// Whether `outcome` shows in the contacts and where the rock and hand are.
OutcomeSetup Judge(const World& world, const Geoms& g, int body, OutcomeCase outcome);

OutcomeSetup SetUpOutcome(World* world, OutcomeCase outcome, const std::string& rock_body) {
  world->ResetToHome();
  const Geoms g = FindGeoms(*world, rock_body);
  const int body = RequireRock(world->model(), rock_body, world->path());
  ErrorSources no_errors;
  MujocoArm arm(world, &no_errors);
  if (outcome == OutcomeCase::kSlideOutPositive)
    return SlideOut(world, &arm, g, body, rock_body, +1);
  if (outcome == OutcomeCase::kSlideOutNegative)
    return SlideOut(world, &arm, g, body, rock_body, -1);
  PlaceRock(world, body, {kRockX, 0, 0});
  const RockBefore placed = CaptureRock(*world, rock_body);
  OutcomeSetup setup;
  // the rock's centre is 3 cm up; the left pad's centre is 6.1 cm from the hand axis at 11 cm
  switch (outcome) {
    case OutcomeCase::kLeftTouch:
      DriveHand(&arm, 0.11, Down(kRockX, -0.061, 0.03));
      break;
    case OutcomeCase::kRightTouch:
      DriveHand(&arm, 0.11, Down(kRockX, 0.061, 0.03));
      break;
    case OutcomeCase::kDoubleTouch:
      DriveHand(&arm, 0.03, Down(kRockX, 0, 0.03));
      break;
    case OutcomeCase::kInGrasp:
      DriveHand(&arm, 0.11, Down(kRockX, 0, 0.03));
      break;
    case OutcomeCase::kOutsideGrasp:
      DriveHand(&arm, 0.11, Down(kRockX + 0.10, 0, 0.03));
      break;
    case OutcomeCase::kPalmTouch: {
      core::HandFrame frame;
      // approach 60 degrees from the vertical: the palm presses on the rock's near top edge,
      // forward and down, 5 mm past it
      const double push = 0.054 + 0.005;
      frame.approach = {std::sqrt(0.75), 0, -0.5};
      frame.position = {kRockX - 0.03 + push * frame.approach[0], 0,
                        0.06 + push * frame.approach[2]};
      frame.sliding = {0, 1, 0};
      DriveHand(&arm, 0.11, frame);
      world->Forward();  // judged as the push ends: the rock slides on after the palm stops
      setup = Judge(*world, g, body, outcome);
      setup.rock_before = placed;
      return setup;
    }
    default:
      break;
  }
  world->StepFor(0.3);
  world->Forward();
  setup = Judge(*world, g, body, outcome);
  setup.rock_before = placed;
  return setup;
}

OutcomeSetup Judge(const World& world, const Geoms& g, int body, OutcomeCase outcome) {
  OutcomeSetup setup;
  const bool l = InContact(world, g.hand.pad_left, g.rock),
             r = InContact(world, g.hand.pad_right, g.rock),
             p = InContact(world, g.hand.palm, g.rock);
  const core::Vec3 rock = TrueBodyPosition(world, body);
  const core::HandFrame hand = TrueHandFrame(world);
  const double across = std::abs(rock[1] - hand.position[1]);  // along the sliding vector
  const double along = std::abs(rock[0] - hand.position[0]);   // perpendicular to it
  const bool between = across < 0.03 && along < 0.03;
  switch (outcome) {
    case OutcomeCase::kLeftTouch:
      setup.happened = l && !r && !p;
      break;
    case OutcomeCase::kRightTouch:
      setup.happened = r && !l && !p;
      break;
    case OutcomeCase::kDoubleTouch:
      setup.happened = l && r && !p;
      break;
    case OutcomeCase::kPalmTouch:
      setup.happened = p && std::abs(rock[1] - hand.position[1]) < 0.03;
      break;
    case OutcomeCase::kInGrasp:
      setup.happened = !l && !r && !p && between;
      break;
    case OutcomeCase::kOutsideGrasp:
      setup.happened = !l && !r && !p && !between;
      break;
    default:
      break;
  }
  char text[160];
  std::snprintf(text, sizeof text, "; hand at (%.3f, %.3f, %.3f), rock at (%.3f, %.3f, %.3f)",
                hand.position[0], hand.position[1], hand.position[2], rock[0], rock[1], rock[2]);
  setup.evidence = ContactEvidence(world, g) + text;
  return setup;
}

}  // namespace mend::sim
