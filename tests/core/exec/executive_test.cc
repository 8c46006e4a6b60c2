// Tests for core/exec/executive.cc.
#include "core/exec/executive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "core/exec/trace_printer.h"
#include "core/plan/plan_parser.h"
#include "tests/core/test_support.h"

namespace mend::core {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Records every event; the transitions as activity names.
class Recorder : public ExecutiveObserver {
 public:
  void OnEvent(const TraceEvent& event) override {
    events.push_back(event);
    if (event.kind == EventKind::kTransition) {
      if (activities.empty()) activities.emplace_back(ActivityName(event.from));
      activities.emplace_back(ActivityName(event.to));
    }
  }
  int Count(EventKind kind) const {
    int n = 0;
    for (const TraceEvent& e : events) n += e.kind == kind ? 1 : 0;
    return n;
  }
  std::vector<TraceEvent> events;
  std::vector<std::string> activities;
};

std::vector<std::string> Actions(const ExecutionTrace& trace) {
  std::vector<std::string> calls;
  for (const TraceNode& node : trace.nodes()) calls.push_back(ToString(node.call));
  return calls;
}

TEST(ExecutiveTest, PickupRunsToCompletionAndRockIsHeld) {
  test::ScriptedScene scene;
  const RunResult result = scene.Run("PICKUP", {"ROCK1"});
  ASSERT_EQ(result.status, RunStatus::kAchieved) << result.report;
  EXPECT_THAT(Actions(scene.executive.trace()),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)",
                          "LIFT(ROCK1)"));
  for (const TraceNode& node : scene.executive.trace().nodes()) {
    EXPECT_EQ(node.status, NodeStatus::kCompleted) << node.label;
  }
  EXPECT_FALSE(scene.executive.trace().next().has_value());
  // belief: the rock is in the hand, raised by LIFT, and has proved MOVABLE
  const WorldModel& world = scene.executive.world();
  const double lift = ActionTuning().lift_height;
  EXPECT_EQ(world.FindObject("ROCK1")->abstract_location(), AbstractLocation::InHand());
  EXPECT_EQ(world.hand().grasp_state(), GraspState::kHolding);
  // the 4 cm rock's centre is 20 mm up: the grasp is raised so the fingertips (25 mm below it)
  // stay 10 mm above the ground
  EXPECT_NEAR(world.hand().grasp_height, 0.035, 1e-9);
  EXPECT_NEAR(world.hand().frame.position[2], 0.035 + lift, 1e-9);
  EXPECT_TRUE(world.FindObject("ROCK1")->known_movable);
  EXPECT_TRUE(world.IsConsistent());
  // truth (only the test reads it): it is held, its bottom the lift height off the ground
  const testing::ScriptedObject& rock = *scene.world.FindObject("ROCK1");
  EXPECT_TRUE(rock.held);
  EXPECT_NEAR(rock.bottom(), lift, 1e-9);
  EXPECT_EQ(result.nodes_executed, 5);
  // SENSE, LOCATE, OPEN, MOVE-HAND-TO-GRASP's 2 MOVETO, GRASP, LIFT's MOVETO
  EXPECT_EQ(result.primitives_sent, 1 + 1 + 1 + 2 + 1 + 1);
  EXPECT_EQ(scene.executive.activity(), Activity::kIdle);
}

TEST(ExecutiveTest, WithinGraspAndGraspableAreUnverifiedBeforeGrasp) {
  test::ScriptedScene scene;
  ASSERT_EQ(scene.Run("PICKUP", {"ROCK1"}).status, RunStatus::kAchieved);
  ASSERT_EQ(scene.executive.trace().nodes().size(), 5u);
  const TraceNode& grasp = scene.executive.trace().nodes()[3];
  ASSERT_EQ(grasp.call.action, "GRASP");
  EXPECT_EQ(grasp.label, "NODE-D");
  EXPECT_TRUE(scene.executive.trace().IsUnverified(grasp.id, {"WITHIN-GRASP", {"ROCK1"}}));
  EXPECT_TRUE(scene.executive.trace().IsUnverified(grasp.id, {"GRASPABLE", {"ROCK1"}}));
  ASSERT_EQ(grasp.unverified.size(), 2u);
  EXPECT_EQ(grasp.unverified[0].kind, FailureKind::kPrecondition);
  EXPECT_EQ(grasp.unverified[1].kind, FailureKind::kConstraint);
  // OPEN-HAND and EMPTY-HAND were verified from feedback before MOVE-HAND-TO-GRASP
  const TraceNode& move = scene.executive.trace().nodes()[2];
  EXPECT_FALSE(scene.executive.trace().IsUnverified(move.id, {"OPEN-HAND", {}}));
  EXPECT_FALSE(scene.executive.trace().IsUnverified(move.id, {"EMPTY-HAND", {}}));
  EXPECT_TRUE(scene.executive.trace().IsUnverified(move.id, {"GRASPABLE", {"ROCK1"}}));
  // LIFT: IN-HAND verified by touch; MOVABLE unverified, the rock never carried before it;
  // WITHIN-GRASP unverified, where the rock sits between the fingers not being sensed
  const TraceNode& lift = scene.executive.trace().nodes()[4];
  ASSERT_EQ(lift.call.action, "LIFT");
  EXPECT_EQ(lift.label, "NODE-E");
  EXPECT_FALSE(scene.executive.trace().IsUnverified(lift.id, {"IN-HAND", {"ROCK1"}}));
  ASSERT_EQ(lift.unverified.size(), 2u);
  EXPECT_TRUE(scene.executive.trace().IsUnverified(lift.id, {"MOVABLE", {"ROCK1"}}));
  EXPECT_TRUE(scene.executive.trace().IsUnverified(lift.id, {"WITHIN-GRASP", {"ROCK1"}}));
}

TEST(ExecutiveTest, HandLeftClosedMakesTheExecutiveInsertOpenBeforeMoveHandToGrasp) {
  test::ScriptedScene scene(/*start_separation=*/0.0);
  // the plan of thesis 2.6, without OPEN
  Parsed<PlanLibrary> plans = ParsePlans(
      "GRAB = (rock) BEGIN LOCATE(rock); MOVE-HAND-TO-GRASP(rock); GRASP(rock) END", "grab.plan");
  ASSERT_TRUE(plans.ok());
  Knowledge knowledge = test::ShippedKnowledge();
  knowledge.plans.Merge(*plans.value);
  Executive executive(knowledge, scene.actions, scene.arm, scene.eye, scene.recovery);
  Recorder recorder;
  executive.AddObserver(&recorder);
  const RunResult result =
      executive.Run(PlanRequest{"GRAB", {"ROCK1"}, scene.world.StationDescriptors(), {}, {}});
  ASSERT_EQ(result.status, RunStatus::kAchieved) << result.report;
  EXPECT_THAT(Actions(executive.trace()),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)"));
  const TraceNode& open = executive.trace().nodes()[1];
  EXPECT_EQ(open.origin, NodeOrigin::kPrecondition);
  EXPECT_EQ(open.origin_node, executive.trace().nodes()[2].id);
  EXPECT_THAT(open.note, HasSubstr("OPEN-HAND"));
  EXPECT_EQ(recorder.Count(EventKind::kNodesInserted), 1);
  EXPECT_EQ(result.nodes_executed, 5);  // MOVE-HAND-TO-GRASP initiated twice
  EXPECT_TRUE(scene.world.FindObject("ROCK1")->held);
}

TEST(ExecutiveTest, ObserverSeesTheStateSequenceOfFigure33) {
  test::ScriptedScene scene;
  Recorder recorder;
  scene.executive.AddObserver(&recorder);
  ASSERT_EQ(scene.Run("PICKUP", {"ROCK1"}).status, RunStatus::kAchieved);
  const std::vector<std::string> cycle = {"ACTION-INITIATOR", "ACTION-INTERPRETER", "EXECUTE",
                                          "ACTION-COMPLETOR"};
  std::vector<std::string> expected = {"IDLE", "PLAN-INITIATOR"};
  for (int node = 0; node < 5; ++node) {  // LOCATE, OPEN, MOVE-HAND-TO-GRASP, GRASP, LIFT
    expected.insert(expected.end(), cycle.begin(), cycle.begin() + 3);
    if (node == 2) expected.insert(expected.end(), {"ACTION-INTERPRETER", "EXECUTE"});
    expected.push_back("ACTION-COMPLETOR");
  }
  expected.insert(expected.end(), {"PLAN-COMPLETOR", "IDLE"});
  EXPECT_EQ(recorder.activities, expected);
  EXPECT_EQ(recorder.Count(EventKind::kPrimitiveSent), 7);
  EXPECT_EQ(recorder.Count(EventKind::kCompletionReceived), 7);
  // GRASPABLE at C and D, WITHIN-GRASP at D and E, MOVABLE at E
  EXPECT_EQ(recorder.Count(EventKind::kUnverified), 5);
  EXPECT_EQ(recorder.Count(EventKind::kFailure), 0);
}

TEST(ExecutiveTest, FailureMessageReachesRecoveryAndDefaultAbortsWithReport) {
  test::ScriptedScene scene;
  scene.arm.FailNextMove(Completion::kToleranceExceeded, {0.0, 0.03, 0.0});
  Recorder recorder;
  scene.executive.AddObserver(&recorder);
  // LOCATE, OPEN, then MOVE-HAND-TO-GRASP's first MOVETO fails
  const RunResult result = scene.Run("PICKUP", {"ROCK1"});
  EXPECT_EQ(result.status, RunStatus::kAborted);
  ASSERT_TRUE(result.failed_node.has_value());
  const TraceNode& failed = *scene.executive.trace().Find(*result.failed_node);
  EXPECT_EQ(failed.call.action, "MOVE-HAND-TO-GRASP");
  EXPECT_EQ(failed.status, NodeStatus::kFailed);
  ASSERT_TRUE(failed.failure.has_value());
  EXPECT_EQ(failed.failure->source, FailureSource::kCompletionMessage);
  EXPECT_EQ(failed.failure->completion, Completion::kToleranceExceeded);
  EXPECT_EQ(result.report,
            "MEND: PICKUP(ROCK1) aborted at NODE-C MOVE-HAND-TO-GRASP(ROCK1): completion message "
            "TOLERANCE-EXCEEDED (scripted fault). Unverified before it: GRASPABLE(ROCK1). No "
            "recovery is installed (core's default handler): human aid requested.");
  EXPECT_EQ(scene.executive.trace().nodes()[3].status, NodeStatus::kPending);  // GRASP
  EXPECT_EQ(scene.executive.trace().nodes()[4].status, NodeStatus::kPending);  // LIFT
  EXPECT_THAT(recorder.activities, ::testing::Contains("RECOVERY"));
  EXPECT_EQ(recorder.activities.back(), "IDLE");
}

// A handler that records what it was given, runs one ACQUIRE primitive and patches.
class RetryingHandler : public RecoveryHandler {
 public:
  RecoveryDecision Recover(RecoveryContext& context) override {
    ++calls;
    failure = context.failure;
    acquired = context.gatherer.Acquire(Primitive::Sense());
    const std::string& rock = context.trace.Find(context.failed_node)->call.args[0];
    return RecoveryDecision::Patch({core::Step{"MHTG-REC-PLAN1", {rock}, {}}}, "reposition");
  }
  int calls = 0;
  NodeFailure failure;
  PrimitiveReply acquired;
};

TEST(ExecutiveTest, RecoveryNodesAreSplicedAfterTheFailedNodeAndExecutionContinues) {
  test::ScriptedScene scene;
  RetryingHandler handler;
  Executive executive(test::ShippedKnowledge(), scene.actions, scene.arm, scene.eye, handler);
  Recorder recorder;
  executive.AddObserver(&recorder);
  scene.arm.FailNextMove(Completion::kToleranceExceeded, {0.0, 0.03, 0.0});
  const RunResult result =
      executive.Run(PlanRequest{"PICKUP", {"ROCK1"}, scene.world.StationDescriptors(), {}, {}});
  ASSERT_EQ(result.status, RunStatus::kAchieved) << result.report;
  EXPECT_EQ(handler.calls, 1);
  EXPECT_EQ(handler.failure.completion, Completion::kToleranceExceeded);
  EXPECT_EQ(handler.acquired.request.kind, PrimitiveKind::kSense);
  EXPECT_THAT(recorder.activities, ::testing::Contains("ACQUIRE"));
  // Fig 3.8, with our LIFT after GRASP
  EXPECT_THAT(Actions(executive.trace()),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)",
                          "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)", "LIFT(ROCK1)"));
  const TraceNode& spliced = executive.trace().nodes()[3];
  EXPECT_EQ(spliced.origin, NodeOrigin::kRecovery);
  EXPECT_EQ(spliced.origin_node, executive.trace().nodes()[2].id);
  EXPECT_EQ(spliced.label, "NODE-F");  // the plan's five nodes are A to E
  EXPECT_EQ(executive.trace().nodes()[2].status, NodeStatus::kFailed);
  EXPECT_EQ(executive.trace().nodes()[4].status, NodeStatus::kCompleted);
  EXPECT_EQ(executive.trace().nodes()[4].label, "NODE-D");
  EXPECT_EQ(executive.trace().nodes()[5].status, NodeStatus::kCompleted);
  EXPECT_EQ(executive.trace().nodes()[5].label, "NODE-E");
}

TEST(ExecutiveTest, CollectRunsAndSetsStationOccupancy) {
  test::ScriptedScene scene;
  const RunResult result = scene.Run("COLLECT", {"ROCK1", "STATION1"});
  ASSERT_EQ(result.status, RunStatus::kAchieved) << result.report;
  EXPECT_THAT(Actions(scene.executive.trace()),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)",
                          "TRANSPORT(ROCK1, STATION1)", "LETGO(ROCK1, STATION1)"));
  for (const TraceNode& node : scene.executive.trace().nodes()) {
    EXPECT_EQ(node.call.origin, "COLLECT") << node.label;  // COLLECT calls no PICKUP
  }
  const WorldModel& world = scene.executive.world();
  EXPECT_EQ(world.FindStation("STATION1")->occupant(), "ROCK1");
  EXPECT_EQ(world.FindObject("ROCK1")->abstract_location(), AbstractLocation::At("STATION1"));
  EXPECT_EQ(world.hand().grasp_state(), GraspState::kEmpty);
  EXPECT_TRUE(world.FindObject("ROCK1")->known_movable);
  EXPECT_TRUE(world.IsConsistent());
  // truth: the rock rests on the station top, within its tolerance
  const testing::ScriptedObject& rock = *scene.world.FindObject("ROCK1");
  EXPECT_FALSE(rock.held);
  EXPECT_NEAR(rock.bottom(), 0.05, 1e-9);
  EXPECT_NEAR(rock.position[0], 0.3, 0.03);
  EXPECT_NEAR(rock.position[1], 0.3, 0.03);
}

TEST(ExecutiveTest, UnmovableRockSaturatesTransportAndAborts) {
  test::ScriptedScene scene;
  scene.world.FindObject("ROCK1")->movable = false;
  const RunResult result = scene.Run("COLLECT", {"ROCK1", "STATION1"});
  EXPECT_EQ(result.status, RunStatus::kAborted);
  const TraceNode& failed = *scene.executive.trace().Find(*result.failed_node);
  EXPECT_EQ(failed.call.action, "TRANSPORT");
  EXPECT_EQ(failed.failure->completion, Completion::kSaturation);
  EXPECT_TRUE(scene.executive.trace().IsUnverified(failed.id, {"MOVABLE", {"ROCK1"}}));
}

TEST(ExecutiveTest, UnmovableRockSaturatesLiftAtTheEndOfPickup) {
  test::ScriptedScene scene;
  scene.world.FindObject("ROCK1")->movable = false;
  const RunResult result = scene.Run("PICKUP", {"ROCK1"});
  EXPECT_EQ(result.status, RunStatus::kAborted);
  const TraceNode& failed = *scene.executive.trace().Find(*result.failed_node);
  EXPECT_EQ(ToString(failed.call), "LIFT(ROCK1)");
  EXPECT_EQ(failed.label, "NODE-E");
  EXPECT_EQ(failed.failure->source, FailureSource::kCompletionMessage);
  EXPECT_EQ(failed.failure->completion, Completion::kSaturation);
  EXPECT_TRUE(scene.executive.trace().IsUnverified(failed.id, {"MOVABLE", {"ROCK1"}}));
  EXPECT_FALSE(scene.executive.world().FindObject("ROCK1")->known_movable);
  EXPECT_NEAR(scene.world.FindObject("ROCK1")->bottom(), 0.0, 1e-9);  // still on the ground
}

TEST(ExecutiveTest, RockSlippingOutDuringLiftIsAFailedPostcondition) {
  test::ScriptedScene scene;
  scene.arm.DropOnNextCarry();
  const RunResult result = scene.Run("PICKUP", {"ROCK1"});
  EXPECT_EQ(result.status, RunStatus::kAborted);
  const TraceNode& failed = *scene.executive.trace().Find(*result.failed_node);
  EXPECT_EQ(ToString(failed.call), "LIFT(ROCK1)");
  EXPECT_EQ(failed.failure->source, FailureSource::kPostcondition);
  EXPECT_EQ(failed.failure->what, "IN-HAND(ROCK1)");
  EXPECT_EQ(failed.failure->detail, "no touch once raised: the object slipped out");
  EXPECT_FALSE(scene.executive.world().FindObject("ROCK1")->known_movable);
  EXPECT_FALSE(scene.world.FindObject("ROCK1")->held);
}

TEST(ExecutiveTest, GraspOnNothingIsAFailedPostcondition) {
  test::ScriptedScene scene;
  scene.arm.SlipNextGrasp();
  const RunResult result = scene.Run("PICKUP", {"ROCK1"});
  EXPECT_EQ(result.status, RunStatus::kAborted);
  const TraceNode& failed = *scene.executive.trace().Find(*result.failed_node);
  EXPECT_EQ(failed.call.action, "GRASP");
  EXPECT_EQ(failed.failure->source, FailureSource::kPostcondition);
  EXPECT_EQ(failed.failure->what, "IN-HAND(ROCK1)");
  EXPECT_EQ(scene.executive.world().hand().grasp_state(), GraspState::kEmpty);
}

TEST(ExecutiveTest, LocateNotFoundIsAFailureMessage) {
  test::ScriptedScene scene;
  scene.eye.HideNext();
  const RunResult result = scene.Run("PICKUP", {"ROCK1"});
  EXPECT_EQ(result.status, RunStatus::kAborted);
  EXPECT_EQ(scene.executive.trace().Find(*result.failed_node)->failure->completion,
            Completion::kNotFound);
}

TEST(ExecutiveTest, BadRequestsAreBadInputWithDiagnostics) {
  test::ScriptedScene scene;
  RunResult result = scene.Run("PICKUP", {});
  EXPECT_EQ(result.status, RunStatus::kBadInput);
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].message,
            "PICKUP expects 1 argument(s): parameter 'rock' is unbound");
  result = scene.Run("PICKPU", {"ROCK1"});
  EXPECT_EQ(result.status, RunStatus::kBadInput);
  EXPECT_THAT(result.diagnostics.at(0).message, HasSubstr("did you mean 'PICKUP'?"));
  result = scene.Run("COLLECT", {"ROCK1", "STATION9"});
  EXPECT_EQ(result.status, RunStatus::kAborted);  // a parameter type error, found at TRANSPORT
  EXPECT_EQ(scene.executive.trace().Find(*result.failed_node)->failure->what,
            "STATION9 is not a known station");
}

TEST(ExecutiveTest, StationAlreadyOccupiedIsAFalsePreconditionNothingAchieves) {
  test::ScriptedScene scene;
  const RunResult first = scene.Run("COLLECT", {"ROCK1", "STATION1"});
  ASSERT_EQ(first.status, RunStatus::kAchieved);
  // a second run starts from a fresh world model: stations are given unoccupied
  testing::ScriptedObject rock2;
  rock2.name = "ROCK2";
  rock2.position = {0.5, -0.1, 0.02};
  scene.world.AddObject(rock2);
  Parsed<PlanLibrary> plans =
      ParsePlans("TWO = (a, b, s) BEGIN COLLECT(a, s); COLLECT(b, s) END", "two.plan");
  ASSERT_TRUE(plans.ok());
  Knowledge knowledge = test::ShippedKnowledge();
  knowledge.plans.Merge(*plans.value);
  scene.world.FindObject("ROCK1")->position = {0.5, 0.1, 0.02};
  Executive executive(knowledge, scene.actions, scene.arm, scene.eye, scene.recovery);
  const RunResult result = executive.Run(
      PlanRequest{"TWO", {"ROCK1", "ROCK2", "STATION1"}, scene.world.StationDescriptors(), {}, {}});
  EXPECT_EQ(result.status, RunStatus::kAborted);
  const TraceNode& failed = *executive.trace().Find(*result.failed_node);
  EXPECT_EQ(ToString(failed.call), "TRANSPORT(ROCK2, STATION1)");
  EXPECT_EQ(failed.failure->source, FailureSource::kPrecondition);
  EXPECT_EQ(failed.failure->what, "NOT-AT(?r, STATION1)");
}

TEST(ExecutiveTest, TracePrinterShowsTheFlowBetweenMendAndTheOperativeModules) {
  test::ScriptedScene scene;
  std::ostringstream out;
  TracePrinter printer(out);
  scene.executive.AddObserver(&printer);
  ASSERT_EQ(scene.Run("PICKUP", {"ROCK1"}).status, RunStatus::kAchieved);
  const std::string text = out.str();
  EXPECT_THAT(text, HasSubstr("MEND  IDLE -> PLAN-INITIATOR  PICKUP(ROCK1)\n"));
  EXPECT_THAT(text, HasSubstr("  --> (EYE LOCATE ROCK1)\n"));
  EXPECT_THAT(text, HasSubstr("  <-- [EYE COMPLETED] ROCK1 location (0.500, 0.000, 0.020)"));
  EXPECT_THAT(text, HasSubstr("      (UNVERIFIED NODE-D WITHIN-GRASP(ROCK1))\n"));
  EXPECT_THAT(text, HasSubstr("MEND  plan ACHIEVED: MEND: PICKUP(ROCK1) achieved"));
}

}  // namespace
}  // namespace mend::core

namespace mend::core {
namespace {

TEST(ExecutivePriorKnowledgeTest, AnObjectHeldBeforeHasItsGraspableAndMovableVerified) {
  // thesis 4.6.2: "the rock had been previously picked up indicating that it is both
  // GRASPABLE and MOVABLE"
  test::ScriptedScene scene;
  PlanRequest request{"PICKUP", {"ROCK1"}, scene.world.StationDescriptors(), {}, {}};
  request.prior.push_back({"ROCK1", /*graspable=*/true, /*movable=*/true});
  const RunResult result = scene.executive.Run(request);
  ASSERT_EQ(result.status, RunStatus::kAchieved) << result.report;
  const ExecutionTrace& trace = scene.executive.trace();
  for (const TraceNode& node : trace.nodes()) {
    EXPECT_FALSE(trace.IsUnverified(node.id, {"GRASPABLE", {"ROCK1"}})) << node.label;
    EXPECT_FALSE(trace.IsUnverified(node.id, {"MOVABLE", {"ROCK1"}})) << node.label;
  }
  // without it, GRASPABLE stays an estimate (the control)
  test::ScriptedScene fresh;
  fresh.Run("PICKUP", {"ROCK1"});
  EXPECT_TRUE(fresh.executive.trace().IsUnverified(2, {"GRASPABLE", {"ROCK1"}}) ||
              fresh.executive.trace().IsUnverified(3, {"GRASPABLE", {"ROCK1"}}));
}

}  // namespace
}  // namespace mend::core
