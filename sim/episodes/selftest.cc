#include "sim/episodes/selftest.h"

#include <mujoco/mujoco.h>

#include <cstdio>

#include "core/operative/completion.h"
#include "sim/truth/ground_truth.h"
#include "sim/units/mujoco_arm.h"

namespace mend::sim {
namespace {

std::string Describe(const char* step, const core::ArmFeedback& feedback) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%-16s %-18s hand (%.3f, %.3f, %.3f)  sep %.1f mm  touch %.1f/%.1f N", step,
                std::string(core::CompletionName(feedback.completion)).c_str(),
                feedback.hand.position[0], feedback.hand.position[1], feedback.hand.position[2],
                feedback.finger_separation * 1000, feedback.left_touch, feedback.right_touch);
  return line;
}

}  // namespace

SelftestResult RunScriptedPick(World* world, const std::string& rock_body, double lift,
                               std::ostream& log) {
  SelftestResult result;
  world->ResetToHome();
  const int rock = RequireRock(world->model(), rock_body, world->path());
  const core::Vec3 rest = TrueBodyPosition(*world, rock);
  ErrorSources no_errors;
  MujocoArm arm(world, &no_errors);

  auto step = [&](const char* name, const core::ArmFeedback& feedback) {
    log << "  " << Describe(name, feedback) << "\n";
    if (feedback.completion != core::Completion::kCompleted) {
      result.failure = std::string(name) + " ended with " +
                       std::string(core::CompletionName(feedback.completion)) +
                       (feedback.detail.empty() ? "" : ": " + feedback.detail);
      return false;
    }
    return true;
  };
  core::HandFrame frame;  // approach straight down, fingers closing along y
  frame.approach = {0, 0, -1};
  frame.sliding = {0, 1, 0};
  frame.position = {rest[0], rest[1], rest[2] + 0.15};
  if (!step("open", arm.Separate(0.11))) return result;
  if (!step("move over rock", arm.MoveTo(frame))) return result;
  frame.position = rest;
  if (!step("descend", arm.MoveTo(frame))) return result;
  if (!step("grasp", arm.Grasp())) return result;
  frame.position = {rest[0], rest[1], rest[2] + lift};
  core::ArmFeedback held = arm.MoveTo(frame);
  if (!step("lift", held)) return result;
  if (!world->StepFor(0.5)) {
    result.failure = world->fault();
    return result;
  }
  held = arm.Sense();
  log << "  " << Describe("hold", held) << "\n";
  result.lift_height = TrueBodyPosition(*world, rock)[2] - rest[2];
  result.left_touch = held.left_touch;
  result.right_touch = held.right_touch;
  result.lifted = result.lift_height > 0.5 * lift;
  if (!result.lifted) result.failure = "the rock did not rise with the hand";
  return result;
}

}  // namespace mend::sim
