// Tests for recovery/retry_recovery_handler.cc: policy `retry` on the scripted scene of
// recovery_scene.h (no physics): the exact step repeated, the per-action retry limit, the
// trial's recovery budget, and the failures a repeat could not run at all.
#include "recovery/retry_recovery_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using Decision = RecoveryEpisode::Decision;

PolicyOptions Options(int retry_limit, int max_patches) {
  PolicyOptions options;
  options.retry_limit = retry_limit;
  options.fra.max_patches = max_patches;
  return options;
}

// A scene playing scenario `name` under policy retry.
struct Scenario {
  explicit Scenario(const std::string& name, PolicyOptions options = {})
      : scene(test::ShippedKnowledge(), "retry", options),
        request(test::SetUpScenario(name, &scene)) {}
  core::RunResult Run() { return scene.Run(request.plan, request.args); }

  test::RecoveryScene scene;
  test::ScenarioRequest request;
};

// The grasp MOVETO (the second of MOVE-HAND-TO-GRASP's two) of attempts 2 to `attempts` ends
// 15 mm off as well: TOLERANCE-EXCEEDED each time (the scenario fails the first).
void RepeatServoError(test::RecoveryScene* scene, int attempts) {
  for (int attempt = 2; attempt <= attempts; ++attempt) {
    scene->faulty_arm.FailMove(2 * attempt, core::Completion::kToleranceExceeded, {0, 0.015, 0});
  }
}

TEST(RetryPolicyTest, AServoErrorIsRepeatedOnceAndTheSecondMoveSucceeds) {  // 4.6.1's failure
  Scenario s("operational");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(result.status, core::RunStatus::kAchieved) << result.report;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kSuccess);
  ASSERT_EQ(scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  EXPECT_EQ(episode.failed_label, "NODE-C");
  EXPECT_EQ(episode.failed_action, "MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_EQ(episode.decision, Decision::kPatched);
  EXPECT_THAT(episode.patch, ElementsAre("MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_EQ(episode.why, "repeat MOVE-HAND-TO-GRASP(ROCK1) from the current state (retry 1 of 2)");
  // no failure analysis: no tree, no explanation
  EXPECT_TRUE(episode.tree.failures.empty());
  EXPECT_FALSE(episode.chosen.has_value());
  EXPECT_TRUE(episode.alternatives.empty());
  EXPECT_THAT(scene.TraceCalls(),
              ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)",
                          "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)", "LIFT(ROCK1)"));
  const core::TraceNode& repeat = scene.executive.trace().nodes()[3];
  EXPECT_EQ(repeat.origin, core::NodeOrigin::kRecovery);
  EXPECT_EQ(repeat.origin_node, 2);
  EXPECT_EQ(repeat.status, core::NodeStatus::kCompleted);
  EXPECT_TRUE(scene.world.FindObject("ROCK1")->held);
  const auto* retry = dynamic_cast<const RetryRecoveryHandler*>(scene.handler.get());
  ASSERT_NE(retry, nullptr);
  EXPECT_EQ(retry->RetriesOf("MOVE-HAND-TO-GRASP(ROCK1)"), 1);
  EXPECT_EQ(retry->patches(), 1);
}

TEST(RetryPolicyTest, TheSameActionIsRepeatedAtMostRetryLimitTimes) {
  Scenario s("operational", Options(/*retry_limit=*/2, /*max_patches=*/5));
  RepeatServoError(&s.scene, 4);  // the servo error recurs on every grasp move
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(result.status, core::RunStatus::kAborted);
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(scene.episodes().size(), 3u);
  EXPECT_EQ(scene.episodes()[0].decision, Decision::kPatched);
  EXPECT_EQ(scene.episodes()[0].why,
            "repeat MOVE-HAND-TO-GRASP(ROCK1) from the current state (retry 1 of 2)");
  EXPECT_EQ(scene.episodes()[1].decision, Decision::kPatched);
  EXPECT_EQ(scene.episodes()[1].why,
            "repeat MOVE-HAND-TO-GRASP(ROCK1) from the current state (retry 2 of 2)");
  EXPECT_THAT(scene.episodes()[1].patch, ElementsAre("MOVE-HAND-TO-GRASP(ROCK1)"));
  const RecoveryEpisode& last = scene.episodes()[2];
  EXPECT_EQ(last.decision, Decision::kBudgetExhausted);
  EXPECT_EQ(DecisionName(last.decision), "budget_exhausted");
  EXPECT_EQ(last.why,
            "retry limit reached: MOVE-HAND-TO-GRASP(ROCK1) already repeated 2 time(s) (limit 2)");
  EXPECT_TRUE(last.patch.empty());
  EXPECT_EQ(result.failed_node, last.failed_node);
  EXPECT_EQ(last.failed_label, "NODE-G");  // the second repeat (NODE-F, NODE-G: recovery)
  EXPECT_THAT(result.report, HasSubstr("RETRY: retry limit reached"));
  EXPECT_THAT(
      scene.TraceCalls(),
      ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)", "MOVE-HAND-TO-GRASP(ROCK1)",
                  "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)", "LIFT(ROCK1)"));
  EXPECT_FALSE(scene.world.FindObject("ROCK1")->held);
}

TEST(RetryPolicyTest, TheTrialsRecoveryBudgetStopsRetriesFirst) {
  Scenario s("operational", Options(/*retry_limit=*/5, /*max_patches=*/1));
  RepeatServoError(&s.scene, 2);
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(scene.episodes().size(), 2u);
  EXPECT_EQ(scene.episodes()[0].decision, Decision::kPatched);
  EXPECT_EQ(scene.episodes()[0].why,
            "repeat MOVE-HAND-TO-GRASP(ROCK1) from the current state (retry 1 of 5)");
  EXPECT_EQ(scene.episodes()[1].decision, Decision::kBudgetExhausted);
  EXPECT_EQ(scene.episodes()[1].why,
            "recovery budget exhausted: 1 patch(es) already made this trial; would patch "
            "MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_THAT(result.report, HasSubstr("RETRY: recovery budget exhausted"));
}

TEST(RetryPolicyTest, ARetryLimitOfZeroRepeatsNothing) {
  Scenario s("operational", Options(/*retry_limit=*/0, /*max_patches=*/3));
  const core::RunResult result = s.Run();
  EXPECT_EQ(StatusOf(result, s.scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(s.scene.episodes().size(), 1u);
  EXPECT_EQ(s.scene.episodes()[0].why,
            "retry limit reached: MOVE-HAND-TO-GRASP(ROCK1) already repeated 0 time(s) (limit 0)");
}

TEST(RetryPolicyTest, AConstraintShownAsSaturationIsRetriedBlindly) {  // 4.6.5's failure
  Scenario s("constraint");
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kBudgetExhausted);
  ASSERT_EQ(scene.episodes().size(), 3u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(scene.episodes()[i].decision, Decision::kPatched);
    EXPECT_THAT(scene.episodes()[i].patch, ElementsAre("TRANSPORT(ROCK2, STATION1)"));
  }
  EXPECT_EQ(scene.episodes()[2].why,
            "retry limit reached: TRANSPORT(ROCK2, STATION1) already repeated 2 time(s) (limit 2)");
}

TEST(RetryPolicyTest, AFalseConstraintAtInitiateAsksForHumanAid) {
  Scenario s("operational");
  s.scene.world.FindObject("ROCK1")->width = 0.1;  // wider than the fingers open (80 mm)
  const core::RunResult result = s.Run();
  const test::RecoveryScene& scene = s.scene;
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kHumanAid);
  ASSERT_EQ(scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = scene.episodes()[0];
  EXPECT_EQ(episode.decision, Decision::kHumanAid);
  EXPECT_EQ(episode.why,
            "cannot repeat MOVE-HAND-TO-GRASP(ROCK1): constraint GRASPABLE(ROCK1) is false: "
            "INITIATE would refuse the action again");
  EXPECT_TRUE(episode.patch.empty());
  EXPECT_THAT(result.report, HasSubstr("human aid requested"));
}

TEST(RetryPolicyTest, ResetRestoresTheRetriesAndTheBudget) {
  RetryRecoveryHandler handler(/*retry_limit=*/1, FraOptions{3});
  Scenario s("operational");
  test::RecoveryScene& scene = s.scene;
  core::Executive executive(test::ShippedKnowledge(), scene.actions, scene.faulty_arm,
                            scene.faulty_eye, handler);
  executive.Run(core::PlanRequest{"PICKUP", {"ROCK1"}, scene.world.StationDescriptors(), {}, {}});
  EXPECT_EQ(handler.RetriesOf("MOVE-HAND-TO-GRASP(ROCK1)"), 1);
  EXPECT_EQ(handler.patches(), 1);
  handler.Reset();
  EXPECT_EQ(handler.RetriesOf("MOVE-HAND-TO-GRASP(ROCK1)"), 0);
  EXPECT_EQ(handler.patches(), 0);
  EXPECT_TRUE(handler.episodes().empty());
}

}  // namespace
}  // namespace mend::recovery
