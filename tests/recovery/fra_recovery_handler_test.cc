// Tests for recovery/fra_recovery_handler.cc.
#include "recovery/fra_recovery_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using test::ChainText;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using Decision = RecoveryEpisode::Decision;

// A scene playing scenario `name` (its error sources: recovery_scene.h) and its request.
struct Scenario {
  explicit Scenario(const std::string& name, std::string_view policy = "fra",
                    PolicyOptions options = {})
      : scene(test::ShippedKnowledge(), policy, options),
        request(test::SetUpScenario(name, &scene)) {}
  core::RunResult Run() { return scene.Run(request.plan, request.args); }

  test::RecoveryScene scene;
  test::ScenarioRequest request;
};

TEST(FraScenarioTest, OperationalServoErrorIsCorrectedByMhtgRecPlan1) {  // 4.6.1
  Scenario s("operational");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kSuccess) << result.report;
  ASSERT_EQ(scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  EXPECT_EQ(episode.failed_label, "NODE-C");
  EXPECT_EQ(episode.decision, Decision::kPatched);
  ASSERT_TRUE(episode.chosen.has_value());
  EXPECT_THAT(ChainText(*episode.chosen),
              ElementsAre("goal WITHIN-GRASP(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)",
                          "operational SERVO-ERROR @ MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_TRUE(episode.alternatives.empty());
  EXPECT_THAT(episode.patch, ElementsAre("MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_EQ(episode.why,
            "operational SERVO-ERROR of MOVE-HAND-TO-GRASP(ROCK1): TO-CORRECT "
            "MHTG-REC-PLAN1(ROCK1)");
  EXPECT_THAT(scene.TraceCalls(),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)",
                          "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)", "LIFT(ROCK1)"));
  EXPECT_EQ(scene.executive.trace().nodes()[3].origin, core::NodeOrigin::kRecovery);
  EXPECT_TRUE(scene.world.FindObject("ROCK1")->held);
}

TEST(FraScenarioTest, InformationErrorTracesLocationToLocateAndPatchesLocAcc) {  // 4.6.2
  Scenario s("information");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kSuccess) << result.report;
  ASSERT_EQ(scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  ASSERT_TRUE(episode.chosen.has_value());
  EXPECT_THAT(ChainText(*episode.chosen),
              ElementsAre("goal WITHIN-GRASP(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)",
                          "information LOCATION(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)",
                          "operational INACCURACY @ LOCATE(ROCK1)"));
  EXPECT_TRUE(episode.alternatives.empty());
  EXPECT_THAT(episode.patch, ElementsAre("APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)",
                                         "MOVE-HAND-TO-GRASP(ROCK1)"));
  // Fig 4.10: G -NAB- MHTG -PRFF- F3 -IPB- LOCATE -PRFF- F7
  const FailureTree& tree = episode.tree;
  ASSERT_EQ(tree.actions.size(), 2u);
  EXPECT_EQ(tree.actions[1].call_text, "LOCATE(ROCK1)");
  EXPECT_EQ(tree.actions[1].label, "NODE-A");
  ASSERT_EQ(tree.failures.size(), 3u);
  EXPECT_EQ(tree.LinkedAction(1), 1);
  EXPECT_EQ(tree.links[2].kind, LinkKind::kIpb);
  EXPECT_EQ(
      tree.fra_rationale,
      "SATURATION, NEAR-DESTINATION (fingertips 0.0 mm from ROCK1 as believed, fingers "
      "tilted 0.000 rad), no PESV (position error along the sliding vector 0.0 mm, orientation "
      "error 0.000 rad); estimated width 40.0 mm fits the hand");
  EXPECT_THAT(scene.TraceCalls(),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "APPROACH(ROCK1)",
                          "LOCATE-RELATIVE-TO-HAND(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)",
                          "GRASP(ROCK1)", "LIFT(ROCK1)"));
  EXPECT_TRUE(scene.world.FindObject("ROCK1")->held);
}

TEST(FraScenarioTest, AnomalyAfterLocAccHasNoExplanationAndAsksForHumanAid) {  // 4.6.3
  Scenario s("anomalous");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kHumanAid);
  ASSERT_EQ(scene.episodes().size(), 2u);
  EXPECT_EQ(scene.episodes()[0].decision, Decision::kPatched);
  const RecoveryEpisode& episode = scene.episodes()[1];
  EXPECT_EQ(episode.failed_label, "NODE-H");
  EXPECT_EQ(episode.decision, Decision::kHumanAid);
  EXPECT_FALSE(episode.chosen.has_value());
  EXPECT_TRUE(episode.alternatives.empty());
  EXPECT_TRUE(episode.patch.empty());
  EXPECT_EQ(episode.why,
            "no explanation: information LOCATION(ROCK1) incorrectly provided by NODE-G "
            "LOCATE-RELATIVE-TO-HAND(ROCK1), which has no failure that could have gone "
            "untriggered");
  // Fig 4.13: G - MHTG - F3 - LOCATE-RELATIVE-TO-HAND - ?
  const FailureTree& tree = episode.tree;
  ASSERT_EQ(tree.failures.size(), 2u);
  EXPECT_TRUE(tree.failures[1].pruned);
  ASSERT_EQ(tree.actions.size(), 2u);
  EXPECT_EQ(tree.actions[1].call_text, "LOCATE-RELATIVE-TO-HAND(ROCK1)");
  EXPECT_THAT(result.report, HasSubstr("human aid requested"));
  EXPECT_EQ(result.failed_node, 7);
}

TEST(FraScenarioTest, MultipleExplanationsSeverityPrefersThePreconditionChain) {  // 4.6.4
  Scenario s("multiple-explanations");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kSuccess) << result.report;
  ASSERT_EQ(scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  EXPECT_EQ(episode.failed_label, "NODE-D");
  ASSERT_TRUE(episode.chosen.has_value());
  EXPECT_THAT(ChainText(*episode.chosen),
              ElementsAre("goal IN-HAND(ROCK1) @ GRASP(ROCK1)",
                          "precondition WITHIN-GRASP(ROCK1) @ GRASP(ROCK1)",
                          "information LOCATION(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)",
                          "operational INACCURACY @ LOCATE(ROCK1)"));
  EXPECT_EQ(episode.chosen->severity, 3);
  ASSERT_EQ(episode.alternatives.size(), 1u);
  EXPECT_THAT(
      ChainText(episode.alternatives[0]),
      ElementsAre("goal IN-HAND(ROCK1) @ GRASP(ROCK1)", "operational SLIDE-OUT @ GRASP(ROCK1)"));
  EXPECT_EQ(episode.alternatives[0].severity, 1);
  EXPECT_THAT(episode.patch,
              ElementsAre("OPEN", "APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)",
                          "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)"));
  EXPECT_TRUE(scene.world.FindObject("ROCK1")->held);
}

// PICKUP with the rock dropped on the way up, after a grasp whose weaker pad read
// `weaker_touch` (N; negative: both pads the squeeze's 5 N); the first episode is LIFT's.
const RecoveryEpisode& LostOnTheWayUp(test::RecoveryScene* scene, double weaker_touch,
                                      core::RunResult* result) {
  if (weaker_touch >= 0) scene->arm.GraspByAnEdgeNext(weaker_touch);
  scene->arm.DropOnNextCarry();
  *result = scene->Run("PICKUP", {"ROCK1"});
  EXPECT_FALSE(scene->episodes().empty()) << result->report;
  static const RecoveryEpisode kNone;
  if (scene->episodes().empty()) return kNone;
  EXPECT_EQ(scene->episodes()[0].failed_action, "LIFT(ROCK1)");
  EXPECT_THAT(scene->episodes()[0].patch,
              ElementsAre("OPEN", "APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)",
                          "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)", "LIFT(ROCK1)"));
  return scene->episodes()[0];
}

// LIFT is ours, not the thesis's; its FRA gives what GRASP's gives (4.6.4): a rock lost on the
// way up from a grasp one pad hardly bore was held by an edge, off-centre, and WITHIN-GRASP
// leads back to the LOCATION it came from.
TEST(FraScenarioTest, ARockLostOnTheWayUpFromAnEdgeGraspLeadsBackToItsLocation) {
  test::RecoveryScene scene(test::ShippedKnowledge(), "fra", {});
  core::RunResult result;
  const RecoveryEpisode& episode = LostOnTheWayUp(&scene, 0.3, &result);
  EXPECT_EQ(episode.tree.fra_rationale,
            "no touch once raised, from a grasp one pad hardly bore (5.0 / 0.3 N): the object "
            "was held by an edge");
  ASSERT_TRUE(episode.chosen.has_value());
  EXPECT_THAT(ChainText(*episode.chosen),
              ElementsAre("goal IN-HAND(ROCK1) @ LIFT(ROCK1)",
                          "precondition WITHIN-GRASP(ROCK1) @ LIFT(ROCK1)",
                          "information LOCATION(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)",
                          "operational INACCURACY @ LOCATE(ROCK1)"));
  // IN-HAND was verified by touch when LIFT started: before WITHIN-GRASP, nothing explained it
  EXPECT_TRUE(episode.alternatives.empty());
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kSuccess) << result.report;
  EXPECT_TRUE(scene.world.FindObject("ROCK1")->held);
}

// ... and from a grasp both pads bore, the rock was between the fingers and slid out of the
// grip (too slippery or too heavy for it): LIFT's SLIDE-OUT, corrected as GRASP's is (5.3).
TEST(FraScenarioTest, ARockLostOnTheWayUpFromAFirmGraspSlidOutOfTheGrip) {
  test::RecoveryScene scene(test::ShippedKnowledge(), "fra", {});
  core::RunResult result;
  const RecoveryEpisode& episode = LostOnTheWayUp(&scene, -1, &result);
  EXPECT_EQ(episode.tree.fra_rationale,
            "no touch once raised, from a grasp both pads bore (5.0 / 5.0 N): the object slid "
            "out of the grip");
  ASSERT_TRUE(episode.chosen.has_value());
  EXPECT_THAT(ChainText(*episode.chosen), ElementsAre("goal IN-HAND(ROCK1) @ LIFT(ROCK1)",
                                                      "operational SLIDE-OUT @ LIFT(ROCK1)"));
  EXPECT_TRUE(episode.alternatives.empty());
  EXPECT_EQ(result.status, core::RunStatus::kAchieved) << result.report;
}

TEST(FraScenarioTest, ConstraintErrorOfAnImmovableRockAbortsForHumanAid) {  // 4.6.5
  Scenario s("constraint");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kHumanAid);
  ASSERT_EQ(scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  EXPECT_EQ(episode.failed_action, "TRANSPORT(ROCK2, STATION1)");
  ASSERT_TRUE(episode.chosen.has_value());
  EXPECT_THAT(ChainText(*episode.chosen),
              ElementsAre("goal IN-CONTACT(ROCK2, STATION1) @ TRANSPORT(ROCK2, STATION1)",
                          "constraint MOVABLE(ROCK2) @ TRANSPORT(ROCK2, STATION1)"));
  EXPECT_TRUE(episode.alternatives.empty());
  EXPECT_EQ(episode.decision, Decision::kHumanAid);
  EXPECT_EQ(episode.why,
            "constraint MOVABLE(ROCK2) of TRANSPORT(ROCK2, STATION1) cannot be made true by MEND");
  EXPECT_EQ(episode.tree.fra_rationale,
            "SATURATION; touch sensors active; the hand has not moved (0.0 mm <= 30.0 mm the grip "
            "can slip)");
  EXPECT_THAT(result.report, HasSubstr("cannot be made true by MEND: human aid requested."));
}

TEST(FraScenarioTest, UnknownScenarioNamesAreRejected) {
  EXPECT_THROW(Scenario("operatonal"), std::invalid_argument);
}

TEST(FraRecoveryHandlerTest, BudgetExhaustedWhenTheSameServoErrorKeepsRecurring) {
  PolicyOptions options;
  options.fra.max_patches = 2;
  Scenario s("operational", "fra", options);
  for (int move : {4, 6}) {  // the servo error recurs on every grasp move
    s.scene.faulty_arm.FailMove(move, core::Completion::kToleranceExceeded, {0, 0.015, 0});
  }
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(scene.episodes().size(), 3u);
  EXPECT_EQ(scene.episodes()[0].decision, Decision::kPatched);
  EXPECT_EQ(scene.episodes()[1].decision, Decision::kPatched);
  EXPECT_EQ(scene.episodes()[2].decision, Decision::kBudgetExhausted);
  EXPECT_EQ(scene.episodes()[2].why,
            "recovery budget exhausted: 2 patch(es) already made this trial; would patch "
            "MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_TRUE(scene.episodes()[2].patch.empty());
  EXPECT_THAT(result.report, HasSubstr("recovery budget exhausted"));
}

TEST(FraRecoveryHandlerTest, ResetRestoresTheBudgetAndForgetsEpisodes) {
  FraRecoveryHandler handler(FraOptions{1});
  Scenario s("operational");
  test::RecoveryScene& scene = s.scene;
  core::Executive executive(test::ShippedKnowledge(), scene.actions, scene.faulty_arm,
                            scene.faulty_eye, handler);
  executive.Run(core::PlanRequest{"PICKUP", {"ROCK1"}, scene.world.StationDescriptors(), {}, {}});
  EXPECT_EQ(handler.patches(), 1);
  EXPECT_EQ(handler.episodes().size(), 1u);
  handler.Reset();
  EXPECT_EQ(handler.patches(), 0);
  EXPECT_TRUE(handler.episodes().empty());
}

}  // namespace
}  // namespace mend::recovery
