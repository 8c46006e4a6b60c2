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

}  // namespace
}  // namespace mend::recovery
