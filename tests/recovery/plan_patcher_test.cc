// Tests for recovery/plan_patcher.cc.
#include "recovery/plan_patcher.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "recovery/failure_tree_builder.h"
#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using core::Completion;
using ::testing::ElementsAre;

std::vector<std::string> StepTexts(const PatchPlan& plan) {
  std::vector<std::string> texts;
  for (const core::Step& step : plan.steps) texts.push_back(core::CallText(step.name, step.args));
  return texts;
}

// The failure tree of MOVE-HAND-TO-GRASP(ROCK1) at trace node `failed` of `calls`, after a
// bump (SATURATION near the grasp frame, no PESV): LOCATION is all that is left.
struct Bump {
  explicit Bump(const std::vector<core::ActionCall>& calls) {
    const int failed = static_cast<int>(calls.size()) - 1;
    trace = test::MakeTrace(calls, failed, failure);
    replies = {test::MoveReply({0.5, 0, 0.02}, {0.5, 0, 0.06}, Completion::kSaturation)};
    tree = BuildFailureTree(
        {test::ShippedKnowledge().kb, actions, trace, failed, failure, replies, world});
  }
  PatchPlan Patch() const {
    const ExplanationChoice choice = ChooseExplanation(tree);
    EXPECT_TRUE(choice.chosen.has_value());
    return choice.chosen ? PatchFor(tree, *choice.chosen, test::ShippedKnowledge()) : PatchPlan{};
  }

  core::NodeFailure failure{core::FailureSource::kCompletionMessage, Completion::kSaturation,
                            "SATURATION", ""};
  core::ActionLibrary actions = core::ActionLibrary::Jpl();
  core::WorldModel world = test::WorldWithRock("ROCK1", {0.5, 0, 0.02});
  core::ExecutionTrace trace;
  std::vector<core::PrimitiveReply> replies;
  FailureTree tree;
};

const core::ActionCall kLocate{"LOCATE", {"ROCK1"}, ""};
const core::ActionCall kOpen{"OPEN", {}, ""};
const core::ActionCall kMhtg{"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""};

TEST(PlanPatcherTest, InformationErrorIsUndoneReprovidedByTheSourcesCorrectionAndRedone) {
  const PatchPlan plan = Bump({kLocate, kOpen, kMhtg}).Patch();  // 4.6.2, Fig 4.11-4.12
  ASSERT_TRUE(plan.ok) << plan.why;
  EXPECT_THAT(StepTexts(plan), ElementsAre("LOC-ACC(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_THAT(plan.actions, ElementsAre("APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)",
                                        "MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_EQ(plan.why,
            "information LOCATION(ROCK1) of MOVE-HAND-TO-GRASP(ROCK1): UNDO-STEPS NULL-PLAN, "
            "REDO-STEPS MOVE-HAND-TO-GRASP(ROCK1); operational INACCURACY of LOCATE(ROCK1): "
            "TO-CORRECT LOC-ACC(ROCK1)");
}

TEST(PlanPatcherTest, InitialInformationIsFoundAgainByTheActionThatFindsIt) {
  const PatchPlan plan = Bump({kOpen, kMhtg}).Patch();
  ASSERT_TRUE(plan.ok) << plan.why;
  EXPECT_THAT(plan.actions, ElementsAre("LOCATE(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_THAT(plan.why, ::testing::HasSubstr("initial-information LOCATION(ROCK1) again by "
                                             "LOCATE(ROCK1)"));
}

// The patch for G -NAB- `call` -PRFF- one leaf reason `what` of `kind`.
PatchPlan PatchForOneReason(const core::ActionCall& call, core::FailureKind kind,
                            const core::Proposition& what) {
  FailureTree tree;
  FailureNode goal;
  goal.action = 0;
  tree.AddFailure(goal);
  tree.AddAction(ActionNode{0, 4, "NODE-E", call, core::ToString(call)});
  FailureNode leaf;
  leaf.type = FailureTypeOf(kind);
  leaf.kind = kind;
  leaf.what = what;
  leaf.reason = core::ToString(what);
  leaf.action = 0;
  tree.Link(LinkKind::kPrff, tree.AddFailure(leaf), 0);
  return PatchFor(tree, *ChooseExplanation(tree).chosen, test::ShippedKnowledge());
}

TEST(PlanPatcherTest, ConstraintErrorHasNoPatch) {
  const PatchPlan plan = PatchForOneReason({"TRANSPORT", {"ROCK2", "STATION1"}, ""},
                                           core::FailureKind::kConstraint, {"MOVABLE", {"ROCK2"}});
  EXPECT_FALSE(plan.ok);
  EXPECT_TRUE(plan.steps.empty());
  EXPECT_EQ(plan.why,
            "constraint MOVABLE(ROCK2) of TRANSPORT(ROCK2, STATION1) cannot be made "
            "true by MEND");
}

TEST(PlanPatcherTest, AnOperationalErrorOutsideTheModelHasNoPatch) {
  const PatchPlan plan = PatchForOneReason(kLocate, core::FailureKind::kOperational, {"GLARE", {}});
  EXPECT_FALSE(plan.ok);
  EXPECT_EQ(plan.why, "no failure reason model for GLARE of LOCATE(ROCK1)");
}

TEST(PlanPatcherTest, AnOperationalErrorIsCorrectedByItsToCorrectSteps) {
  const PatchPlan plan =
      PatchForOneReason(kMhtg, core::FailureKind::kOperational, {"COLLISION", {}});
  ASSERT_TRUE(plan.ok) << plan.why;
  EXPECT_THAT(StepTexts(plan), ElementsAre("APPROACH(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)"));
}

TEST(PlanPatcherTest, AnExplanationWithoutAReasonHasNoPatch) {
  Explanation goal_only;
  goal_only.chain.resize(1);
  EXPECT_EQ(PatchFor(FailureTree{}, goal_only, test::ShippedKnowledge()).why,
            "the explanation names no reason");
}

// A MOA recovery move `call` (trace node 3, after LOCATE, OPEN and MOVE-HAND-TO-GRASP) whose
// MOVETO answered NOT-REACHABLE: its failure tree, explanation and patch.
struct Unreachable {
  explicit Unreachable(const core::ActionCall& call) {
    trace = test::MakeTrace({kLocate, kOpen, kMhtg, call}, 3, failure);
    world.AddFrame({"FAILURE-HAND-2", core::HandFrame{{0.5, 0, 0.06}, {0, 0, -1}, {0, 1, 0}}});
    replies = {test::MoveReply({0.5, 0, 0.2}, {0.5, 0, 0.2}, Completion::kCompleted),
               test::MoveReply({0.5, 0, 0.2}, {0.5, 0, 0.2}, Completion::kNotReachable)};
    tree =
        BuildFailureTree({test::ShippedKnowledge().kb, actions, trace, 3, failure, replies, world});
    choice = ChooseExplanation(tree);
  }
  PatchPlan Patch() const {
    return choice.chosen ? PatchFor(tree, *choice.chosen, test::ShippedKnowledge()) : PatchPlan{};
  }

  core::NodeFailure failure{core::FailureSource::kCompletionMessage, Completion::kNotReachable,
                            "NOT-REACHABLE", ""};
  core::ActionLibrary actions = core::ActionLibrary::Jpl();
  core::WorldModel world = test::WorldWithRock("ROCK1", {0.5, 0, 0.02});
  core::ExecutionTrace trace;
  std::vector<core::PrimitiveReply> replies;
  FailureTree tree;
  ExplanationChoice choice;
};

TEST(PlanPatcherTest, AnUnreachableQuarterTurnIsCorrectedByTheOtherTurn) {
  const Unreachable perpendicular(
      {"MOVE-HAND-TO-GRASP-PERPENDICULAR", {"ROCK1", "FAILURE-HAND-2"}, ""});
  ASSERT_TRUE(perpendicular.choice.chosen.has_value());
  EXPECT_EQ(ToString(*perpendicular.choice.chosen),
            "goal WITHIN-GRASP(ROCK1) of MOVE-HAND-TO-GRASP-PERPENDICULAR(ROCK1, FAILURE-HAND-2) "
            "<- operational ROLL-LIMIT of MOVE-HAND-TO-GRASP-PERPENDICULAR(ROCK1, FAILURE-HAND-2)");
  const PatchPlan plan = perpendicular.Patch();
  ASSERT_TRUE(plan.ok) << plan.why;
  EXPECT_THAT(plan.actions,
              ElementsAre("MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR(ROCK1, FAILURE-HAND-2)"));
  // the other turn out of reach as well: nothing explains it, no patch (human aid)
  const Unreachable other(
      {"MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR", {"ROCK1", "FAILURE-HAND-2"}, ""});
  EXPECT_FALSE(other.choice.chosen.has_value());
  EXPECT_EQ(other.tree.fra_rationale, "NOT-REACHABLE: neither quarter turn is within reach");
}

TEST(PlanPatcherTest, AnUnreachableSearchPointIsReapproached) {
  const Unreachable search({"SEARCH-LEFT", {"ROCK1", "FAILURE-HAND-2"}, ""});
  ASSERT_TRUE(search.choice.chosen.has_value());
  const PatchPlan plan = search.Patch();
  ASSERT_TRUE(plan.ok) << plan.why;
  // LOCATE's INACCURACY corrected (LOC-ACC), then SEARCH's REDO-STEPS (LOC-ACC again and
  // MOVE-HAND-TO-GRASP), as for a search that bumped (actions.kb)
  EXPECT_THAT(plan.actions,
              ElementsAre("APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)", "APPROACH(ROCK1)",
                          "LOCATE-RELATIVE-TO-HAND(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_THAT(plan.why,
              ::testing::HasSubstr("REDO-STEPS LOC-ACC(ROCK1) MOVE-HAND-TO-GRASP(ROCK1)"));
}

}  // namespace
}  // namespace mend::recovery
