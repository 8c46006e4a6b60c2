// Tests for core/trace/execution_trace.cc.
#include "core/trace/execution_trace.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/core/test_support.h"

namespace mend::core {
namespace {

std::vector<std::string> Labels(const ExecutionTrace& trace) {
  std::vector<std::string> labels;
  for (const TraceNode& node : trace.nodes())
    labels.push_back(node.label + " " + ToString(node.call));
  return labels;
}

ExecutionTrace Pickup() {
  ExecutionTrace trace;
  trace.Build("PICKUP(ROCK1)", {{"LOCATE", {"ROCK1"}, "PICKUP"},
                                {"MOVE-HAND-TO-GRASP", {"ROCK1"}, "PICKUP"},
                                {"GRASP", {"ROCK1"}, "PICKUP"}});
  return trace;
}

void Complete(ExecutionTrace* trace, int id) {
  trace->Find(id)->status = NodeStatus::kCompleted;
  trace->AdvancePast(id);
}

TEST(ExecutionTraceTest, PlanInitiatorStringsNodesTogether) {  // Fig 3.7
  const ExecutionTrace trace = Pickup();
  EXPECT_THAT(Labels(trace),
              ::testing::ElementsAre("NODE-A LOCATE(ROCK1)", "NODE-B MOVE-HAND-TO-GRASP(ROCK1)",
                                     "NODE-C GRASP(ROCK1)"));
  EXPECT_EQ(trace.next(), 0);
  EXPECT_EQ(trace.plan(), "PICKUP(ROCK1)");
}

TEST(ExecutionTraceTest, RecoveryIsSplicedAfterTheFailedNode) {  // Fig 3.7 -> 3.8
  ExecutionTrace trace = Pickup();
  Complete(&trace, 0);
  trace.RecordFailure(1, NodeFailure{FailureSource::kCompletionMessage,
                                     Completion::kToleranceExceeded, "TOLERANCE-EXCEEDED", ""});
  EXPECT_EQ(trace.Find(1)->status, NodeStatus::kFailed);
  const std::vector<int> ids = trace.SpliceAfter(1, {{"MOVE-HAND-TO-GRASP", {"ROCK1"}, "R"}},
                                                 NodeOrigin::kRecovery, "SERVO-ERROR");
  EXPECT_THAT(Labels(trace),
              ::testing::ElementsAre("NODE-A LOCATE(ROCK1)", "NODE-B MOVE-HAND-TO-GRASP(ROCK1)",
                                     "NODE-D MOVE-HAND-TO-GRASP(ROCK1)", "NODE-C GRASP(ROCK1)"));
  EXPECT_EQ(trace.next(), ids.at(0));
  EXPECT_EQ(trace.Find(ids[0])->origin_node, 1);
  Complete(&trace, ids[0]);
  EXPECT_EQ(trace.next(), 2);  // execution continues with the node after the failed one
  Complete(&trace, 2);
  EXPECT_FALSE(trace.next().has_value());
}

TEST(ExecutionTraceTest, EmptySpliceMovesPastTheFailedNode) {
  ExecutionTrace trace = Pickup();
  trace.SpliceAfter(0, {}, NodeOrigin::kRecovery, "");
  EXPECT_EQ(trace.next(), 1);
}

TEST(ExecutionTraceTest, PreconditionStepsAreInsertedBeforeTheNode) {
  ExecutionTrace trace = Pickup();
  Complete(&trace, 0);
  const std::vector<int> ids =
      trace.InsertBefore(1, {{"OPEN", {}, ""}}, NodeOrigin::kPrecondition, "OPEN-HAND");
  EXPECT_EQ(trace.next(), ids.at(0));
  Complete(&trace, ids[0]);
  EXPECT_EQ(trace.next(), 1);
}

TEST(ExecutionTraceTest, UnverifiedMarksAreKeptOncePerCondition) {
  ExecutionTrace trace = Pickup();
  trace.MarkUnverified(2, {FailureKind::kPrecondition, {"WITHIN-GRASP", {"ROCK1"}}});
  trace.MarkUnverified(2, {FailureKind::kPrecondition, {"WITHIN-GRASP", {"ROCK1"}}});
  trace.MarkUnverified(2, {FailureKind::kConstraint, {"GRASPABLE", {"ROCK1"}}});
  EXPECT_EQ(trace.Find(2)->unverified.size(), 2u);
  EXPECT_TRUE(trace.IsUnverified(2, {"GRASPABLE", {"ROCK1"}}));
  EXPECT_FALSE(trace.IsUnverified(1, {"GRASPABLE", {"ROCK1"}}));
}

TEST(ExecutionTraceTest, FindsTheNodeThatFoundOrProvidedInformation) {  // 4.6.2, 4.6.3
  const KnowledgeBase& kb = test::ShippedKnowledge().kb;
  ExecutionTrace trace = Pickup();
  const Proposition location{"LOCATION", {"ROCK1"}};
  EXPECT_FALSE(trace.FindInformationSource(1, location, kb).has_value());  // not executed yet
  Complete(&trace, 0);
  EXPECT_EQ(trace.FindInformationSource(1, location, kb), 0);
  EXPECT_FALSE(trace.FindInformationSource(1, {"LOCATION", {"ROCK2"}}, kb).has_value());
  // after LOC-ACC, LOCATE-RELATIVE-TO-HAND is the later source (the anomaly of 4.6.3)
  const std::vector<int> ids = trace.SpliceAfter(
      1, {{"APPROACH", {"ROCK1"}, ""}, {"LOCATE-RELATIVE-TO-HAND", {"ROCK1"}, ""}},
      NodeOrigin::kRecovery, "");
  Complete(&trace, ids[0]);
  Complete(&trace, ids[1]);
  EXPECT_EQ(trace.FindInformationSource(2, location, kb), ids[1]);
}

TEST(ExecutionTraceTest, FindsTheNodeMeantToAchieveAPrecondition) {
  const KnowledgeBase& kb = test::ShippedKnowledge().kb;
  ExecutionTrace trace = Pickup();
  Complete(&trace, 0);
  EXPECT_FALSE(trace.FindAchiever(2, {"WITHIN-GRASP", {"ROCK1"}}, kb).has_value());
  Complete(&trace, 1);
  EXPECT_EQ(trace.FindAchiever(2, {"WITHIN-GRASP", {"ROCK1"}}, kb), 1);
  EXPECT_FALSE(trace.FindAchiever(2, {"OPEN-HAND", {}}, kb).has_value());  // no OPEN ran
}

TEST(ExecutionTraceTest, NodeLabelsContinuePastZ) {
  EXPECT_EQ(NodeLabel(0), "NODE-A");
  EXPECT_EQ(NodeLabel(25), "NODE-Z");
  EXPECT_EQ(NodeLabel(26), "NODE-AA");
  EXPECT_EQ(NodeLabel(27), "NODE-AB");
}

}  // namespace
}  // namespace mend::core
