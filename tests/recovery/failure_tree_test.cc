// Tests for recovery/failure_tree.cc.
#include "recovery/failure_tree.h"

#include <gtest/gtest.h>

namespace mend::recovery {
namespace {

TEST(FailureTreeTest, NamesAreTheThesisVocabulary) {
  EXPECT_EQ(FailureTypeName(FailureType::kGoal), "goal");
  EXPECT_EQ(FailureTypeName(FailureType::kInitialInformation), "initial-information");
  EXPECT_EQ(FailureTypeName(FailureType::kInitialCondition), "initial-condition");
  EXPECT_EQ(FailureTypeName(FailureTypeOf(core::FailureKind::kInformation)), "information");
  EXPECT_EQ(FailureTypeName(FailureTypeOf(core::FailureKind::kPrecondition)), "precondition");
  EXPECT_EQ(FailureTypeName(FailureTypeOf(core::FailureKind::kConstraint)), "constraint");
  EXPECT_EQ(FailureTypeName(FailureTypeOf(core::FailureKind::kOperational)), "operational");
  EXPECT_EQ(LinkKindName(LinkKind::kNab), "NAB");
  EXPECT_EQ(LinkKindName(LinkKind::kIpb), "IPB");
  EXPECT_EQ(LinkKindName(LinkKind::kPrff), "PRFF");
}

TEST(FailureTreeTest, LinksAnswerReasonsAndTheActionAFailureNodePointsTo) {
  FailureTree tree;
  EXPECT_EQ(tree.AddFailure({}), 0);
  EXPECT_EQ(tree.AddAction({}), 0);
  EXPECT_EQ(tree.AddFailure({}), 1);
  EXPECT_EQ(tree.AddFailure({}), 2);
  EXPECT_EQ(tree.AddAction({}), 1);
  tree.Link(LinkKind::kNab, 0, 0);
  tree.Link(LinkKind::kPrff, 1, 0);
  tree.Link(LinkKind::kPrff, 2, 0);
  tree.Link(LinkKind::kIpb, 2, 1);
  EXPECT_EQ(tree.ReasonsOf(0), (std::vector<int>{1, 2}));
  EXPECT_TRUE(tree.ReasonsOf(1).empty());
  EXPECT_EQ(tree.LinkedAction(0), 0);
  EXPECT_FALSE(tree.LinkedAction(1).has_value());
  EXPECT_EQ(tree.LinkedAction(2), 1);
  tree.failures[1].pruned = true;
  EXPECT_EQ(tree.LiveFailureCount(), 2);
}

}  // namespace
}  // namespace mend::recovery
