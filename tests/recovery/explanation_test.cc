// Tests for recovery/explanation.cc.
#include "recovery/explanation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using test::ChainText;
using ::testing::ElementsAre;

// G -NAB- A; A -PRFF- one failure node per entry of `severities` (operational, leaves).
FailureTree FlatTree(const std::vector<int>& severities) {
  FailureTree tree;
  tree.AddFailure(FailureNode{0, FailureType::kGoal, {}, {"DONE", {}}, "DONE", 0, 0, false, ""});
  tree.AddAction(ActionNode{0, 3, "NODE-D", {"ACT", {}, ""}, "ACT"});
  tree.Link(LinkKind::kNab, 0, 0);
  for (int severity : severities) {
    const std::string name = "E" + std::to_string(tree.failures.size());
    const int f = tree.AddFailure(FailureNode{0,
                                              FailureType::kOperational,
                                              core::FailureKind::kOperational,
                                              {name, {}},
                                              name,
                                              0,
                                              severity,
                                              false,
                                              ""});
    tree.Link(LinkKind::kPrff, f, 0);
  }
  return tree;
}

TEST(ExplanationTest, EveryLiveRootToLeafChainIsAnExplanation) {
  FailureTree tree = FlatTree({1, 2, 1});
  tree.failures[2].pruned = true;
  const std::vector<Explanation> explanations = Explanations(tree);
  ASSERT_EQ(explanations.size(), 2u);
  EXPECT_THAT(ChainText(explanations[0]), ElementsAre("goal DONE @ ACT", "operational E1 @ ACT"));
  EXPECT_EQ(explanations[0].chain[1].trace_node, 3);
  EXPECT_EQ(explanations[1].chain[1].reason, "E3");
  EXPECT_EQ(ToString(explanations[1]), "goal DONE of ACT <- operational E3 of ACT");
}

TEST(ExplanationTest, SeverityChoosesAndTheOthersAreKeptInOrder) {  // 4.6.4
  const ExplanationChoice choice = ChooseExplanation(FlatTree({1, 3, 2}));
  ASSERT_TRUE(choice.chosen.has_value());
  EXPECT_EQ(choice.chosen->chain[1].reason, "E2");
  EXPECT_EQ(choice.chosen->severity, 3);
  ASSERT_EQ(choice.alternatives.size(), 2u);
  EXPECT_EQ(choice.alternatives[0].chain[1].reason, "E1");
  EXPECT_EQ(choice.alternatives[1].chain[1].reason, "E3");
}

TEST(ExplanationTest, TiesGoToTheFirstInTreeOrder) {
  const ExplanationChoice choice = ChooseExplanation(FlatTree({2, 2}));
  ASSERT_TRUE(choice.chosen.has_value());
  EXPECT_EQ(choice.chosen->chain[1].reason, "E1");
}

TEST(ExplanationTest, NoReasonsNoExplanation) {
  const ExplanationChoice choice = ChooseExplanation(FlatTree({}));
  EXPECT_FALSE(choice.chosen.has_value());
  EXPECT_TRUE(choice.alternatives.empty());
  EXPECT_TRUE(Explanations(FailureTree{}).empty());
}

}  // namespace
}  // namespace mend::recovery
