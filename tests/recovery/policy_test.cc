// Tests for recovery/policy.cc.
#include "recovery/policy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "recovery/replan_recovery_handler.h"
#include "recovery/retry_recovery_handler.h"
#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(PolicyTest, TheRegistryListsTheBuiltInsInRankOrder) {
  EXPECT_THAT(PolicyNames(), ElementsAre("none", "retry", "replan", "fra", "moa", "mend",
                                         "moa-bayes", "mend-bayes", "retry-fra"));
  for (const std::string& name : PolicyNames()) {
    const PolicyEntry* entry = FindPolicy(name);
    ASSERT_NE(entry, nullptr) << name;
    EXPECT_EQ(entry->name, name);
    EXPECT_FALSE(entry->help.empty()) << name;
    EXPECT_NE(MakeRecoveryHandler(name), nullptr) << name;
  }
  EXPECT_EQ(FindPolicy("FRA"), nullptr);
  EXPECT_EQ(FindPolicy("RETRY"), nullptr);
  EXPECT_EQ(FindPolicy("replanning"), nullptr);
  EXPECT_EQ(FindPolicy("oracle"), nullptr);  // the experiment layer's, told the truth
}

TEST(PolicyTest, AnUnknownNameThrowsNamingIt) {
  try {
    MakeRecoveryHandler("mned");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown policy 'mned'");
  }
  EXPECT_FALSE(UsesOutcomeModels("mned"));
}

TEST(PolicyTest, OnlyTheMoaPoliciesUseTheOutcomeModels) {
  for (const std::string& name : PolicyNames()) {
    const bool moa = name == "moa" || name == "mend" || name == "moa-bayes" || name == "mend-bayes";
    EXPECT_EQ(UsesOutcomeModels(name), moa) << name;
  }
}

TEST(PolicyTest, RetryAndReplanHandlersCarryTheirOptions) {
  PolicyOptions options;
  options.fra.max_patches = 5;
  options.retry_limit = 4;
  const std::unique_ptr<RecordingRecoveryHandler> retry = MakeRecoveryHandler("retry", options);
  const auto* retrying = dynamic_cast<const RetryRecoveryHandler*>(retry.get());
  ASSERT_NE(retrying, nullptr);
  EXPECT_EQ(retrying->retry_limit(), 4);
  EXPECT_EQ(PolicyOptions{}.retry_limit, 2);
  const std::unique_ptr<RecordingRecoveryHandler> replan = MakeRecoveryHandler("replan", options);
  EXPECT_NE(dynamic_cast<const ReplanRecoveryHandler*>(replan.get()), nullptr);
}

TEST(PolicyTest, FraHandlerCarriesTheBudget) {
  PolicyOptions options;
  options.fra.max_patches = 7;
  const std::unique_ptr<RecordingRecoveryHandler> handler = MakeRecoveryHandler("fra", options);
  const auto* fra = dynamic_cast<const FraRecoveryHandler*>(handler.get());
  ASSERT_NE(fra, nullptr);
  EXPECT_EQ(fra->options().max_patches, 7);
}

TEST(PolicyTest, NoneAbortsAtTheFirstFailure) {
  test::RecoveryScene scene(test::ShippedKnowledge(), "none");
  const test::ScenarioRequest request = test::SetUpScenario("operational", &scene);
  const core::RunResult result = scene.Run(request.plan, request.args);
  EXPECT_EQ(result.status, core::RunStatus::kAborted);
  EXPECT_EQ(StatusOf(result, scene.episodes()), TrialStatus::kAborted);
  ASSERT_EQ(scene.episodes().size(), 1u);
  EXPECT_EQ(scene.episodes()[0].decision, RecoveryEpisode::Decision::kAborted);
  EXPECT_EQ(scene.episodes()[0].failed_action, "MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_EQ(DecisionName(scene.episodes()[0].decision), "aborted");
  EXPECT_THAT(result.report, HasSubstr("Policy none: no recovery attempted"));
}

TEST(PolicyTest, StatusNamesAreTheRecordSpellings) {
  EXPECT_EQ(TrialStatusName(TrialStatus::kSuccess), "success");
  EXPECT_EQ(TrialStatusName(TrialStatus::kHumanAid), "human_aid");
  EXPECT_EQ(TrialStatusName(TrialStatus::kAborted), "aborted");
  EXPECT_EQ(TrialStatusName(TrialStatus::kBudgetExhausted), "budget_exhausted");
  core::RunResult achieved;
  achieved.status = core::RunStatus::kAchieved;
  EXPECT_EQ(StatusOf(achieved, {}), TrialStatus::kSuccess);
  core::RunResult limit;  // the executive's own node limit: no episode for its node
  limit.status = core::RunStatus::kAborted;
  limit.failed_node = 9;
  EXPECT_EQ(StatusOf(limit, {RecoveryEpisode{}}), TrialStatus::kAborted);
}

}  // namespace
}  // namespace mend::recovery
