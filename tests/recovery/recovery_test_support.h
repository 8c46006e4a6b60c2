// Shared set-up for the recovery tests: the shipped knowledge, and hand-made traces and
// feedback for the builder's unit tests (the scripted scenes are in recovery_scene.h).
#ifndef MEND_TESTS_RECOVERY_RECOVERY_TEST_SUPPORT_H_
#define MEND_TESTS_RECOVERY_RECOVERY_TEST_SUPPORT_H_

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "core/actions/action_library.h"
#include "core/exec/executive.h"
#include "core/knowledge_loader.h"
#include "recovery/explanation.h"
#include "recovery/policy.h"
#include "tests/recovery/recovery_scene.h"

namespace mend::recovery::test {

// The shipped actions.kb and plans; fails the test when they do not load.
inline const core::Knowledge& ShippedKnowledge() {
  static const core::Parsed<core::Knowledge> loaded =
      core::LoadDefaultKnowledge(MEND_TEST_DATA_DIR);
  EXPECT_TRUE(loaded.ok()) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].message);
  static const core::Knowledge empty;
  return loaded.ok() ? *loaded.value : empty;
}

// "type reason @ action" per link, root first: the exact chain a test asserts.
inline std::vector<std::string> ChainText(const Explanation& explanation) {
  std::vector<std::string> links;
  for (const ChainLink& link : explanation.chain) {
    links.push_back(link.type + " " + link.reason + " @ " + link.action);
  }
  return links;
}

//----------------------------------------------------------------------------------------------
// Hand-made traces and feedback for the builder's unit tests

// A trace of `calls` whose first `executed` nodes COMPLETED, the next one FAILED with `failure`.
inline core::ExecutionTrace MakeTrace(const std::vector<core::ActionCall>& calls, int executed,
                                      const core::NodeFailure& failure) {
  core::ExecutionTrace trace;
  trace.Build("TEST", calls);
  for (int i = 0; i < executed; ++i) trace.Find(i)->status = core::NodeStatus::kCompleted;
  trace.RecordFailure(executed, failure);
  return trace;
}

// A MOVETO's reply: planned `planned`, the hand at `hand`, answering `completion`.
inline core::PrimitiveReply MoveReply(const core::Vec3& planned, const core::Vec3& hand,
                                      core::Completion completion, double touch = 0) {
  core::PrimitiveReply reply;
  reply.request = core::Primitive::MoveTo(core::HandFrame{planned, {0, 0, -1}, {0, 1, 0}});
  reply.completion = completion;
  reply.arm.completion = completion;
  reply.arm.planned = reply.request.frame;
  reply.arm.hand = core::HandFrame{hand, {0, 0, -1}, {0, 1, 0}};
  reply.arm.left_touch = reply.arm.right_touch = touch;
  reply.arm.finger_separation = kMaxSeparation;
  if (completion == core::Completion::kSaturation) reply.arm.saturated = {"shoulder_pitch"};
  return reply;
}

// A world model with the hand open and `rock` located at `at` (0.04 m wide and high).
inline core::WorldModel WorldWithRock(const std::string& rock, const core::Vec3& at) {
  core::WorldModel world;
  world.SetMaxSeparation(kMaxSeparation);
  core::ArmFeedback hand;
  hand.finger_separation = kMaxSeparation;
  world.UpdateHand(hand);
  core::LocateResult found;
  found.location = at;
  found.width = 0.04;
  found.height = 0.04;
  found.support_level = at[2] - 0.02;
  world.RecordLocation(rock, found, "LOCATE");
  return world;
}

}  // namespace mend::recovery::test

#endif  // MEND_TESTS_RECOVERY_RECOVERY_TEST_SUPPORT_H_
