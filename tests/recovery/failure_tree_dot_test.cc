// Tests for recovery/failure_tree_dot.cc.
#include "recovery/failure_tree_dot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mend::recovery {
namespace {

using ::testing::HasSubstr;

// Fig 4.13: G -NAB- MHTG -PRFF- F1 (pruned) -IPB- LOCATE-RELATIVE-TO-HAND.
FailureTree Figure413() {
  FailureTree tree;
  tree.AddFailure(
      FailureNode{0, FailureType::kGoal, {}, {}, "WITHIN-GRASP(ROCK1)", 0, 0, false, ""});
  tree.AddAction(ActionNode{0, 7, "NODE-H", {}, "MOVE-HAND-TO-GRASP(ROCK1)"});
  tree.AddFailure(FailureNode{0,
                              FailureType::kInformation,
                              core::FailureKind::kInformation,
                              {},
                              "LOCATION(\"R\")",
                              0,
                              2,
                              true,
                              "no source"});
  tree.AddAction(ActionNode{0, 6, "NODE-G", {}, "LOCATE-RELATIVE-TO-HAND(ROCK1)"});
  tree.Link(LinkKind::kNab, 0, 0);
  tree.Link(LinkKind::kPrff, 1, 0);
  tree.Link(LinkKind::kIpb, 1, 1);
  return tree;
}

TEST(FailureTreeDotTest, FailureNodesAreEllipsesActionNodesBoxesLinksLabelled) {
  EXPECT_EQ(FailureTreeToDot(Figure413()),
            "digraph failure_tree {\n"
            "  node [fontname=\"Helvetica\"];\n"
            "  f0 [shape=ellipse, label=\"G\\ngoal\\nWITHIN-GRASP(ROCK1)\"];\n"
            "  f1 [shape=ellipse, label=\"F1\\ninformation\\nLOCATION(\\\"R\\\")\", style=dashed, "
            "color=gray50, fontcolor=gray50];\n"
            "  a0 [shape=box, label=\"NODE-H\\nMOVE-HAND-TO-GRASP(ROCK1)\"];\n"
            "  a1 [shape=box, label=\"NODE-G\\nLOCATE-RELATIVE-TO-HAND(ROCK1)\"];\n"
            "  f0 -> a0 [label=\"NAB\"];\n"
            "  a0 -> f1 [label=\"PRFF\"];\n"
            "  f1 -> a1 [label=\"IPB\"];\n"
            "}\n");
}

TEST(FailureTreeDotTest, TheChosenExplanationIsBold) {
  Explanation chosen;
  chosen.chain = {ChainLink{"goal", "WITHIN-GRASP(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)", 7, 0}};
  const std::string dot = FailureTreeToDot(Figure413(), &chosen);
  EXPECT_THAT(dot, HasSubstr("label=\"G\\ngoal\\nWITHIN-GRASP(ROCK1)\", penwidth=2]"));
  EXPECT_THAT(dot, HasSubstr("label=\"NODE-H\\nMOVE-HAND-TO-GRASP(ROCK1)\", penwidth=2]"));
  EXPECT_THAT(dot, HasSubstr("label=\"NODE-G\\nLOCATE-RELATIVE-TO-HAND(ROCK1)\"]"));
}

}  // namespace
}  // namespace mend::recovery
