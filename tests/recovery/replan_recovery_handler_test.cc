// Tests for recovery/replan_recovery_handler.cc: policy `replan` (PLANEX's triangle tables, the
// approach thesis 1.3 argues against) on the scripted scene of recovery_scene.h (no physics)
// and on hand-made traces: the beliefs discarded, LOCATE run again, the re-entry step chosen by
// the kernel, and the shared recovery budget.
#include "recovery/replan_recovery_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/actions/grasp_geometry.h"
#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using Decision = RecoveryEpisode::Decision;

// A scene playing scenario `name` under policy replan.
struct Scenario {
  explicit Scenario(const std::string& name, PolicyOptions options = {})
      : scene(test::ShippedKnowledge(), "replan", options),
        request(test::SetUpScenario(name, &scene)) {}
  core::RunResult Run() { return scene.Run(request.plan, request.args); }

  test::RecoveryScene scene;
  test::ScenarioRequest request;
};

//----------------------------------------------------------------------------------------------
// The policy on the scripted scene

TEST(ReplanPolicyTest, AServoErrorIsReplannedAsLocateAndTheFailedMove) {  // 4.6.1's failure
  Scenario s("operational");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(result.status, core::RunStatus::kAchieved) << result.report;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kSuccess);
  ASSERT_EQ(scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  EXPECT_EQ(episode.failed_label, "NODE-C");
  EXPECT_EQ(episode.decision, Decision::kPatched);
  // the hand is still open and empty: the kernel of MOVE-HAND-TO-GRASP holds after LOCATE
  EXPECT_THAT(episode.patch, ElementsAre("LOCATE(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_EQ(episode.why,
            "discarded the beliefs MOVE-HAND-TO-GRASP(ROCK1) used (EMPTY-HAND, OPEN-HAND, "
            "LOCATION(ROCK1)); re-enter the plan at NODE-C MOVE-HAND-TO-GRASP(ROCK1), the latest "
            "step whose kernel holds after LOCATE");
  // no failure analysis: no tree, no explanation
  EXPECT_TRUE(episode.tree.failures.empty());
  EXPECT_FALSE(episode.chosen.has_value());
  EXPECT_TRUE(episode.alternatives.empty());
  // the patch goes in after the failed node and the rest of the plan runs after it
  EXPECT_THAT(scene.TraceCalls(),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "LOCATE(ROCK1)",
                          "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)", "LIFT(ROCK1)"));
  EXPECT_EQ(scene.executive.trace().nodes()[3].origin, core::NodeOrigin::kRecovery);
  EXPECT_EQ(scene.eye.locates(), 2);  // LOCATE ran again
  EXPECT_EQ(scene.executive.world().FindObject("ROCK1")->located_by, "LOCATE");
  EXPECT_TRUE(scene.world.FindObject("ROCK1")->held);
}

TEST(ReplanPolicyTest, LocatingAgainRepeatsTheCalibrationErrorUntilTheBudgetIsSpent) {  // 4.6.2
  Scenario s("information");  // LOCATE is 45 mm off: the hand bumps onto the rock
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(scene.episodes().size(), 4u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(scene.episodes()[i].decision, Decision::kPatched);
    EXPECT_THAT(scene.episodes()[i].patch,
                ElementsAre("LOCATE(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)"));
  }
  EXPECT_EQ(scene.episodes()[1].failed_label, "NODE-G");  // a repeat maps back to NODE-C
  EXPECT_THAT(scene.episodes()[1].why, HasSubstr("re-enter the plan at NODE-C"));
  EXPECT_EQ(scene.episodes()[3].decision, Decision::kBudgetExhausted);
  EXPECT_EQ(scene.episodes()[3].why,
            "recovery budget exhausted: 3 patch(es) already made this trial; would patch "
            "LOCATE(ROCK1); MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_EQ(scene.eye.locates(), 4);
  EXPECT_THAT(result.report, HasSubstr("REPLAN: recovery budget exhausted"));
}

TEST(ReplanPolicyTest, AnEmptyGraspReentersAtOpenBecauseTheFingersAreClosed) {  // 4.6.4
  PolicyOptions options;
  options.fra.max_patches = 2;
  Scenario s("multiple-explanations", options);  // the hand misses the rock: GRASP holds nothing
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(scene.episodes().size(), 3u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  EXPECT_EQ(episode.failed_action, "GRASP(ROCK1)");
  EXPECT_THAT(episode.patch,
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)"));
  EXPECT_EQ(episode.why,
            "discarded the beliefs GRASP(ROCK1) used (WITHIN-GRASP(ROCK1)); re-enter the plan at "
            "NODE-B OPEN, the latest step whose kernel holds after LOCATE (not NODE-D "
            "GRASP(ROCK1): precondition WITHIN-GRASP(ROCK1) of GRASP(ROCK1) is FALSE (discarded, "
            "not re-verified) (no LOCATION of ROCK1); not NODE-C MOVE-HAND-TO-GRASP(ROCK1): "
            "precondition OPEN-HAND of MOVE-HAND-TO-GRASP(ROCK1) is FALSE (finger separation "
            "0.0 mm, maximum 80.0 mm))");
  // the repeated GRASP (a recovery node) is replanned against the same plan
  EXPECT_EQ(scene.episodes()[1].failed_label, "NODE-I");
  EXPECT_EQ(scene.episodes()[1].patch, episode.patch);
  EXPECT_EQ(scene.episodes()[2].decision, Decision::kBudgetExhausted);
  EXPECT_THAT(scene.TraceCalls(),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)",
                          "LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)",
                          "LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)",
                          "LIFT(ROCK1)"));
}

TEST(ReplanPolicyTest, AnImmovableRockIsTransportedAgainAfterLocatingIt) {  // 4.6.5
  Scenario s("constraint");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(scene.episodes().size(), 4u);
  EXPECT_THAT(scene.episodes()[0].patch,
              ElementsAre("LOCATE(ROCK2)", "TRANSPORT(ROCK2, STATION1)"));
  EXPECT_EQ(scene.episodes()[0].why,
            "discarded the beliefs TRANSPORT(ROCK2, STATION1) used (IN-HAND(ROCK2), NOT-AT(?r, "
            "STATION1)); re-enter the plan at NODE-E TRANSPORT(ROCK2, STATION1), the latest step "
            "whose kernel holds after LOCATE");
  EXPECT_EQ(scene.TraceCalls().back(), "LETGO(ROCK2, STATION1)");  // still after the patches
}

TEST(ReplanPolicyTest, ResetRestoresTheBudget) {
  ReplanRecoveryHandler handler(FraOptions{1});
  Scenario s("operational");
  test::RecoveryScene& scene = s.scene;
  core::Executive executive(test::ShippedKnowledge(), scene.actions, scene.faulty_arm,
                            scene.faulty_eye, handler);
  executive.Run(core::PlanRequest{"PICKUP", {"ROCK1"}, scene.world.StationDescriptors(), {}, {}});
  EXPECT_EQ(handler.patches(), 1);
  handler.Reset();
  EXPECT_EQ(handler.patches(), 0);
  EXPECT_TRUE(handler.episodes().empty());
}

//----------------------------------------------------------------------------------------------
// Re-entry on hand-made traces

const std::vector<core::ActionCall> kPickup = {{"LOCATE", {"ROCK1"}, ""},
                                               {"OPEN", {}, ""},
                                               {"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""},
                                               {"GRASP", {"ROCK1"}, ""},
                                               {"LIFT", {"ROCK1"}, ""}};
const core::NodeFailure kSaturation{core::FailureSource::kCompletionMessage,
                                    core::Completion::kSaturation, "SATURATION", ""};
const core::NodeFailure kNotFound{core::FailureSource::kCompletionMessage,
                                  core::Completion::kNotFound, "NOT-FOUND", ""};

class NoGathering : public core::InformationGatherer {
 public:
  core::PrimitiveReply Acquire(const core::Primitive& /*primitive*/) override { return {}; }
};

// A PICKUP whose node `failed` failed with `failure`, ROCK1 located, the hand open and empty.
struct Failure {
  Failure(int failed, const core::NodeFailure& failure)
      : trace(test::MakeTrace(kPickup, failed, failure)), failed(failed) {}

  core::RecoveryContext Context() {
    return {test::ShippedKnowledge(),     actions, trace, failed,
            *trace.Find(failed)->failure, replies, world, gatherer};
  }
  // The hand's feedback changed: fingers `separation` apart, `touch` on the left sensor.
  void SenseHand(double separation, double touch) {
    core::ArmFeedback hand;
    hand.finger_separation = separation;
    hand.left_touch = touch;
    world.UpdateHand(hand);
  }

  core::ExecutionTrace trace;
  int failed;
  core::WorldModel world = test::WorldWithRock("ROCK1", {0.5, 0, 0.02});
  std::vector<core::PrimitiveReply> replies;
  core::ActionLibrary actions = core::ActionLibrary::Jpl();
  NoGathering gatherer;
};

std::vector<std::string> Propositions(const std::vector<core::Proposition>& propositions) {
  std::vector<std::string> text;
  for (const core::Proposition& p : propositions) text.push_back(core::ToString(p));
  return text;
}

TEST(ReplanTest, DiscardsTheFailedActionsBeliefsAndLocatesAgain) {
  Failure f(2, kSaturation);
  core::RecoveryContext context = f.Context();
  const Replanning replanning = Replan(context);
  EXPECT_THAT(Propositions(replanning.discarded),
              ElementsAre("EMPTY-HAND", "OPEN-HAND", "LOCATION(ROCK1)"));
  EXPECT_THAT(replanning.relocated, ElementsAre("ROCK1"));
  ASSERT_EQ(replanning.locate.size(), 1u);
  EXPECT_EQ(core::ToString(replanning.locate[0]), "LOCATE(ROCK1)");
  EXPECT_TRUE(f.world.FindObject("ROCK1")->located);  // replanning alone changes no belief
  ASSERT_TRUE(replanning.reentry.has_value());
  EXPECT_EQ(replanning.reentry->node, 2);
  EXPECT_TRUE(replanning.patch.ok);
  EXPECT_THAT(replanning.patch.actions, ElementsAre("LOCATE(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)"));
  ASSERT_EQ(replanning.patch.steps.size(), 2u);
  EXPECT_EQ(replanning.patch.steps[0].name, "LOCATE");
  EXPECT_THAT(replanning.patch.steps[0].args, ElementsAre("ROCK1"));
}

TEST(ReplanTest, APatchForgetsTheLocationItFindsAgain) {
  Failure f(2, kSaturation);
  core::RecoveryContext context = f.Context();
  ReplanRecoveryHandler handler;
  const core::RecoveryDecision decision = handler.Recover(context);
  EXPECT_EQ(decision.kind, core::RecoveryDecision::Kind::kPatch);
  ASSERT_EQ(decision.steps.size(), 2u);
  EXPECT_EQ(decision.steps[0].name, "LOCATE");
  EXPECT_EQ(decision.steps[1].name, "MOVE-HAND-TO-GRASP");
  EXPECT_EQ(decision.explanation, "REPLAN: Patch: LOCATE(ROCK1); MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_FALSE(f.world.FindObject("ROCK1")->located);  // until the patch's LOCATE has run
  EXPECT_EQ(handler.patches(), 1);
}

TEST(ReplanTest, ClosedFingersMoveTheReentryBackToOpen) {
  Failure f(2, kSaturation);
  f.SenseHand(/*separation=*/0.01, /*touch=*/0);  // OPEN-HAND is false now
  core::RecoveryContext context = f.Context();
  const Replanning replanning = Replan(context);
  ASSERT_TRUE(replanning.reentry.has_value());
  EXPECT_EQ(replanning.reentry->node, 1);
  EXPECT_THAT(replanning.patch.actions,
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_THAT(replanning.patch.why,
              HasSubstr("re-enter the plan at NODE-B OPEN, the latest step whose kernel holds "
                        "after LOCATE (not NODE-C MOVE-HAND-TO-GRASP(ROCK1): precondition "
                        "OPEN-HAND of MOVE-HAND-TO-GRASP(ROCK1) is FALSE"));
}

TEST(ReplanTest, AFailedGraspMovesTheOpenHandToGraspAgain) {
  Failure f(3, kSaturation);  // GRASP failed; WITHIN-GRASP is discarded
  core::RecoveryContext context = f.Context();
  const Replanning replanning = Replan(context);
  EXPECT_THAT(Propositions(replanning.discarded), ElementsAre("WITHIN-GRASP(ROCK1)"));
  ASSERT_TRUE(replanning.reentry.has_value());
  EXPECT_EQ(replanning.reentry->node, 2);  // the hand is open: move it to grasp again
  EXPECT_THAT(replanning.patch.actions,
              ElementsAre("LOCATE(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)"));
}

TEST(ReplanTest, ALocateThatFailedIsRunOnceNotTwice) {
  Failure f(0, kNotFound);
  core::RecoveryContext context = f.Context();
  const Replanning replanning = Replan(context);
  EXPECT_TRUE(replanning.discarded.empty());
  ASSERT_TRUE(replanning.reentry.has_value());
  EXPECT_EQ(replanning.reentry->node, 0);
  EXPECT_THAT(replanning.patch.actions, ElementsAre("LOCATE(ROCK1)"));
}

TEST(ReplanTest, NoKernelHoldsAsksForHumanAid) {
  Failure f(2, kSaturation);
  f.SenseHand(/*separation=*/test::kMaxSeparation, /*touch=*/1.0);  // EMPTY-HAND is false
  core::RecoveryContext context = f.Context();
  ReplanRecoveryHandler handler;
  const core::RecoveryDecision decision = handler.Recover(context);
  EXPECT_EQ(decision.kind, core::RecoveryDecision::Kind::kAbort);
  ASSERT_EQ(handler.episodes().size(), 1u);
  const RecoveryEpisode& episode = handler.episodes()[0];
  EXPECT_EQ(episode.decision, Decision::kHumanAid);
  EXPECT_TRUE(episode.patch.empty());
  EXPECT_THAT(episode.why,
              HasSubstr("no step of the plan through NODE-C has its kernel true after LOCATE (not "
                        "NODE-C MOVE-HAND-TO-GRASP(ROCK1): precondition EMPTY-HAND of "
                        "MOVE-HAND-TO-GRASP(ROCK1) is FALSE"));
  EXPECT_THAT(episode.why, HasSubstr("not NODE-A LOCATE(ROCK1): precondition EMPTY-HAND"));
  EXPECT_THAT(decision.explanation, HasSubstr("REPLAN: discarded the beliefs"));
  EXPECT_THAT(decision.explanation, HasSubstr(": human aid requested."));
  EXPECT_EQ(handler.patches(), 0);
  EXPECT_TRUE(f.world.FindObject("ROCK1")->located);  // no patch: no belief changed
}

TEST(KernelViolationTest, ADiscardedBeliefMustBeVerifiedAgainNotMerelyUnrefuted) {
  core::WorldModel world = test::WorldWithRock("ROCK1", {0.5, 0, 0.02});
  core::ArmFeedback hand;  // at the grasp frame, fingers open, no touch: WITHIN-GRASP UNVERIFIED
  hand.hand = core::GraspFrame(*world.FindObject("ROCK1"), core::ActionTuning{});
  hand.finger_separation = test::kMaxSeparation;
  world.UpdateHand(hand);
  const core::ActionLibrary actions = core::ActionLibrary::Jpl();
  const std::vector<core::ActionCall> grasp = {kPickup[3]};
  EXPECT_EQ(KernelViolation(test::ShippedKnowledge(), actions, grasp, {}, {}, world), std::nullopt);
  const std::optional<std::string> violation = KernelViolation(
      test::ShippedKnowledge(), actions, grasp, {}, {{"WITHIN-GRASP", {"ROCK1"}}}, world);
  ASSERT_TRUE(violation.has_value());
  EXPECT_THAT(*violation, HasSubstr("precondition WITHIN-GRASP(ROCK1) of GRASP(ROCK1) is "
                                    "UNVERIFIED (discarded, not re-verified)"));
  // supplied by an earlier step of the segment, it is not in the kernel at all
  const std::vector<core::ActionCall> move_and_grasp = {kPickup[2], kPickup[3]};
  EXPECT_EQ(KernelViolation(test::ShippedKnowledge(), actions, move_and_grasp,
                            {{"LOCATION", {"ROCK1"}}}, {{"WITHIN-GRASP", {"ROCK1"}}}, world),
            std::nullopt);
}

TEST(PlanThroughFailureTest, ARepeatedStepMapsBackToItsPlanStep) {
  core::ExecutionTrace trace = test::MakeTrace(kPickup, 3, kSaturation);  // GRASP failed
  const std::vector<int> patch = trace.SpliceAfter(
      3, {kPickup[0], kPickup[1], kPickup[2], kPickup[3]}, core::NodeOrigin::kRecovery, "replan");
  std::vector<int> nodes;
  for (const PlanStep& step : PlanThroughFailure(trace, patch[1])) nodes.push_back(step.node);
  EXPECT_THAT(nodes, ElementsAre(0, 1));  // the repeated OPEN is the plan's NODE-B
  nodes.clear();
  for (const PlanStep& step : PlanThroughFailure(trace, 3)) nodes.push_back(step.node);
  EXPECT_THAT(nodes, ElementsAre(0, 1, 2, 3));
}

TEST(PlanThroughFailureTest, AStepThePlanDoesNotHaveEndsTheList) {
  core::ExecutionTrace trace = test::MakeTrace(kPickup, 2, kSaturation);
  const std::vector<int> inserted = trace.InsertBefore(
      2, {{"APPROACH", {"ROCK1"}, ""}}, core::NodeOrigin::kPrecondition, "to achieve");
  std::vector<std::string> calls;
  for (const PlanStep& step : PlanThroughFailure(trace, inserted[0])) {
    calls.push_back(core::ToString(step.call));
  }
  EXPECT_THAT(calls, ElementsAre("LOCATE(ROCK1)", "OPEN", "APPROACH(ROCK1)"));
}

}  // namespace
}  // namespace mend::recovery
