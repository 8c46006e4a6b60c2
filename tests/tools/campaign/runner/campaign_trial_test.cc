// Tests for tools/campaign/runner/campaign_trial.cc: a trial whose physics diverges is a sim_error
// record carrying MuJoCo's warning, a trial past its simulated-time limit is a timeout record,
// and neither throws; the smoke campaign's trials 0 and 1, under two policies; an injection is
// listed only where it was applied.
#include "tools/campaign/runner/campaign_trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/physics/world.h"
#include "tests/tools/campaign/runner/shipped_campaign.h"

namespace mend::campaign {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

using testing::kData;
using testing::Shipped;

const Shipped& Load() {
  return testing::LoadShipped("smoke.toml");
}

class CampaignTrialFaultTest : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(CampaignTrialFaultTest, DivergedPhysicsIsASimErrorWithMujocosWarning) {
  const auto& [trial, policy] = GetParam();
  const Shipped& shipped = Load();
  // an absurd injected error: a joint velocity of 1e30 rad/s after 2 s of simulated time
  bool injected = false;
  const sim::StepHook diverge = [&](sim::World& world) {
    if (!injected && world.data()->time > 2.0) {
      world.data()->qvel[0] = 1e30;
      injected = true;
    }
  };
  const CampaignTrial out = RunCampaignTrial(shipped.config, trial, policy, kData,
                                             shipped.knowledge, &shipped.models, {}, diverge);
  ASSERT_TRUE(injected);
  EXPECT_EQ(out.record["status"], "sim_error");
  EXPECT_EQ(out.record["success"], false);
  EXPECT_THAT(out.record["error"].get<std::string>(), HasSubstr("simulation became unstable"));
  // MuJoCo's own text: "Nan, Inf or huge value in QVEL at DOF 0. The simulation is unstable."
  EXPECT_THAT(out.record["error"].get<std::string>(), HasSubstr("MuJoCo: Nan, Inf or huge value"));
}

TEST_P(CampaignTrialFaultTest, ATrialPastItsSimulatedTimeLimitIsATimeout) {
  const auto& [trial, policy] = GetParam();
  const Shipped& shipped = Load();
  CampaignConfig config = shipped.config;
  config.trial_sim_limit_s = 1.5;
  const CampaignTrial out =
      RunCampaignTrial(config, trial, policy, kData, shipped.knowledge, &shipped.models);
  EXPECT_EQ(out.record["status"], "timeout");
  EXPECT_EQ(out.record["success"], false);
  EXPECT_THAT(out.record["error"].get<std::string>(),
              StartsWith("timeout: the trial passed its simulated-time limit of 1.5 s"));
  // stopped within a step or two of the limit, plus the half second of settling that fails
  EXPECT_LT(out.record["sim_time_s"].get<double>(), 1.6);
}

TEST_P(CampaignTrialFaultTest, ATrialPastItsWallTimeLimitIsATimeout) {
  const auto& [trial, policy] = GetParam();
  const Shipped& shipped = Load();
  CampaignConfig config = shipped.config;
  config.trial_wall_limit_s = 1e-3;
  const CampaignTrial out =
      RunCampaignTrial(config, trial, policy, kData, shipped.knowledge, &shipped.models);
  EXPECT_EQ(out.record["status"], "timeout");
  EXPECT_THAT(out.record["error"].get<std::string>(),
              StartsWith("timeout: the trial passed its wall-time limit"));
}

INSTANTIATE_TEST_SUITE_P(SmokeTrials, CampaignTrialFaultTest,
                         ::testing::Combine(::testing::Values(0, 1),
                                            ::testing::Values(std::string("none"),
                                                              std::string("mend"))));

// A servo injection sampled in every trial but aimed at an action PICKUP never runs
// (TRANSPORT) is never applied: the record does not list it and no failure is scored as its
// SERVO-ERROR; the smoke config's own injections still are, where they ran (several trials).
TEST(CampaignTrialInjectionTest, AnInjectionIsListedAndScoredOnlyWhereItWasApplied) {
  const Shipped& shipped = Load();
  CampaignConfig config = shipped.config;
  ServoInjection never;
  never.name = "never-runs";
  never.action = "TRANSPORT";
  never.probability = 1;
  never.joints[0] = Distribution::Fixed(0.04);
  config.injections.push_back(never);
  int applied = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const CampaignTrial out =
        RunCampaignTrial(config, trial, "none", kData, shipped.knowledge, &shipped.models);
    for (const auto& injection : out.record["world"]["injections"]) {
      EXPECT_NE(injection["name"], "never-runs") << "trial " << trial;
      ++applied;
    }
    for (const auto& failure : out.record["failures"]) {
      for (const auto& cause : failure["true_causes"]) {
        EXPECT_NE(cause, "SERVO-ERROR@TRANSPORT") << "trial " << trial;
      }
    }
  }
  EXPECT_GT(applied, 0) << "no smoke injection ran in trials 0-5: the test shows nothing";
}

}  // namespace
}  // namespace mend::campaign
