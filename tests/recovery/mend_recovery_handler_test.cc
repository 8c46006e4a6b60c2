// Policies `mend` (FRA, DECIDER, MOA: thesis 5.5) and `moa` (chapter 5 alone) on the scripted
// scene of recovery_scene.h: which failures DECIDER sends to multiple outcome analysis, what it
// identifies and patches, and what happens without a model.
#include "recovery/mend_recovery_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "recovery/moa_recovery_handler.h"
#include "recovery/outcome_model_parser.h"
#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using Decision = RecoveryEpisode::Decision;

const OutcomeModels& ShippedModels() {
  static const core::Parsed<OutcomeModels> loaded =
      LoadOutcomeModelFiles(DefaultOutcomeModelFiles(MEND_TEST_DATA_DIR), test::ShippedKnowledge());
  EXPECT_TRUE(loaded.ok());
  static const OutcomeModels none;
  return loaded.ok() ? *loaded.value : none;
}

struct Scenario {
  Scenario(const std::string& name, std::string_view policy,
           const OutcomeModels* models = &ShippedModels())
      : scene(test::ShippedKnowledge(), policy, Options(models)),
        request(test::SetUpScenario(name, &scene)) {}
  static PolicyOptions Options(const OutcomeModels* models) {
    PolicyOptions options;
    options.outcome_models = models;
    return options;
  }
  core::RunResult Run() { return scene.Run(request.plan, request.args); }

  test::RecoveryScene scene;
  test::ScenarioRequest request;
};

std::vector<std::string> TestsRun(const OutcomeAnalysis& analysis) {
  std::vector<std::string> names;
  for (const OutcomeTestRun& run : analysis.tests_run) names.push_back(run.test);
  return names;
}

TEST(MendPolicyTest, ASimpleServoErrorGoesStraightToThePlanPatcher) {
  Scenario s("operational", "mend");
  const core::RunResult result = s.Run();
  EXPECT_EQ(StatusOf(result, s.scene.episodes()), TrialStatus::kSuccess) << result.report;
  ASSERT_EQ(s.scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = s.scene.episodes()[0];
  EXPECT_EQ(episode.decider, "SIMPLE");
  EXPECT_FALSE(episode.outcome.has_value());  // no multiple outcome analysis (5.5)
  EXPECT_THAT(episode.patch, ElementsAre("MOVE-HAND-TO-GRASP(ROCK1)"));
}

TEST(MendPolicyTest, ALocationErrorIsComplexAndMoaFindsTheFingerOnTheRock) {
  Scenario s("information", "mend");
  const core::RunResult result = s.Run();
  ASSERT_GE(s.scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = s.scene.episodes()[0];
  EXPECT_EQ(episode.decider, "COMPLEX");
  ASSERT_TRUE(episode.outcome.has_value());
  const OutcomeAnalysis& analysis = *episode.outcome;
  EXPECT_EQ(analysis.model, "MHTG-OUTCOMES");
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kIdentified) << analysis.why;
  EXPECT_EQ(analysis.identified, "RIGHT-TOUCH") << DescribeTests(analysis);
  EXPECT_EQ(TestsRun(analysis).front(), "HAND-ON-OBJECT");
  EXPECT_EQ(TestsRun(analysis).back(), "LEFT-BUMP-TEST");
  ASSERT_EQ(episode.patch.size(), 1u);
  EXPECT_THAT(episode.patch[0], StartsWith("SEARCH-RIGHT(ROCK1, FAILURE-HAND-"));
  EXPECT_EQ(StatusOf(result, s.scene.episodes()), TrialStatus::kSuccess) << result.report;
  // the information-gathering primitives were sent in ACQUIRE and recorded on the failed node
  const core::TraceNode& failed = *s.scene.executive.trace().Find(episode.failed_node);
  EXPECT_GT(failed.messages.size(), 4u);
}

TEST(MendPolicyTest, WithoutOutcomeModelsTheExplanationsPatchIsUsed) {
  const OutcomeModels none;
  Scenario s("information", "mend", &none);
  const core::RunResult result = s.Run();
  ASSERT_GE(s.scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = s.scene.episodes()[0];
  EXPECT_EQ(episode.decider, "COMPLEX");
  EXPECT_FALSE(episode.outcome.has_value());
  EXPECT_THAT(episode.why, HasSubstr("no outcome model for MOVE-HAND-TO-GRASP"));
  EXPECT_THAT(episode.patch, ElementsAre("APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)",
                                         "MOVE-HAND-TO-GRASP(ROCK1)"));
  EXPECT_EQ(StatusOf(result, s.scene.episodes()), TrialStatus::kSuccess) << result.report;
}

TEST(MoaPolicyTest, MoaAloneBuildsNoFailureTree) {
  Scenario s("information", "moa");
  const core::RunResult result = s.Run();
  ASSERT_GE(s.scene.episodes().size(), 1u);
  const RecoveryEpisode& episode = s.scene.episodes()[0];
  EXPECT_TRUE(episode.tree.failures.empty());
  EXPECT_FALSE(episode.chosen.has_value());
  ASSERT_TRUE(episode.outcome.has_value());
  EXPECT_EQ(episode.outcome->identified, "RIGHT-TOUCH");
  EXPECT_EQ(StatusOf(result, s.scene.episodes()), TrialStatus::kSuccess) << result.report;
}

TEST(MoaPolicyTest, AnActionWithoutAModelAsksForHumanAid) {
  Scenario s("constraint", "moa");
  const core::RunResult result = s.Run();
  EXPECT_EQ(StatusOf(result, s.scene.episodes()), TrialStatus::kHumanAid);
  ASSERT_EQ(s.scene.episodes().size(), 1u);
  EXPECT_EQ(s.scene.episodes()[0].decision, Decision::kHumanAid);
  EXPECT_EQ(s.scene.episodes()[0].why, "no outcome model for TRANSPORT");
  EXPECT_THAT(result.report, HasSubstr("no outcome model for TRANSPORT: human aid requested."));
}

}  // namespace
}  // namespace mend::recovery
