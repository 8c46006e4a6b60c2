// Tests for the chapter 5 scenarios (sim/episodes/scenarios.cc moa-*) through the binary: each sets
// up its outcome in physics; policy mend sends the location error to multiple outcome analysis,
// which runs the expected tests, identifies the outcome the ground-truth labeller saw, and
// recovers (tools/campaign/records/recovery_json.cc: identified_outcome, tests_run, true_outcome).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/tools/cli_runner.h"
#include "tests/tools/scenario_cases.h"

namespace mend::tools {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using testing::RunMend;
using ::testing::StartsWith;

struct Expected {
  const char* scenario;
  const char* outcome;
  std::vector<std::string> tests_run;
  const char* first_patch;  // the recovery's first action, a prefix
};

const std::vector<std::string> kFeedback = {"HAND-ON-OBJECT", "PALM-ON-OBJECT", "HAND-ON-GROUND",
                                            "LEFT-TOUCH-SENSOR", "RIGHT-TOUCH-SENSOR"};

std::vector<std::string> With(std::vector<std::string> tests,
                              const std::vector<std::string>& more) {
  tests.insert(tests.end(), more.begin(), more.end());
  return tests;
}

std::vector<Expected> Expectations() {
  return {
      {"moa-left-touch", "LEFT-TOUCH", With(kFeedback, {"CENTRE-BUMP-TEST", "LEFT-BUMP-TEST"}),
       "SEARCH-LEFT(ROCK1, FAILURE-HAND-"},
      {"moa-right-touch", "RIGHT-TOUCH", With(kFeedback, {"CENTRE-BUMP-TEST", "LEFT-BUMP-TEST"}),
       "SEARCH-RIGHT(ROCK1, FAILURE-HAND-"},
      {"moa-double-touch", "DOUBLE-TOUCH", With(kFeedback, {"CENTRE-BUMP-TEST"}),
       "MOVE-HAND-TO-GRASP-PERPENDICULAR(ROCK1, FAILURE-HAND-"},
      {"moa-palm-touch",
       "PALM-TOUCH",
       {"HAND-ON-OBJECT", "PALM-ON-OBJECT", "LEFT-TOUCH-SENSOR", "RIGHT-TOUCH-SENSOR",
        "TOUCH-TEST"},
       nullptr},
      {"moa-in-grasp", "IN-GRASP", With(kFeedback, {"TOUCH-TEST"}), nullptr},
      {"moa-outside-grasp", "OUTSIDE-GRASP", With(kFeedback, {"TOUCH-TEST"}), "APPROACH(ROCK1)"},
      {"moa-slide-out", "SLIDE-OUT-POSITIVE", {"PISV-BUMP-TEST"}, "OPEN"},
  };
}

// Every chapter 5 scenario on six seeds (the seed varies the rock's pose, the background
// servo and potentiometer errors); `mend scenario --help` lists them.
constexpr std::array<uint64_t, 6> kSeeds = {1, 2, 3, 4, 5, 6};

// The seeds of these six where a scenario does not end as the thesis says, with how it ends
// (the README's list of exceptions on seeds 1-20, with the reasons): MOA and its recovery are
// right there, and the physics after them is not.
struct KnownEnding {
  const char* scenario;
  uint64_t seed;
  const char* status;
  bool lifted;  // the ground truth's verdict
};
// None at present: moa-slide-out seed 3, where the wet rock slipped in the fingers on LIFT,
// ends lifted since the fingertips clear the ground (core/actions/grasp_geometry.h).
const std::vector<KnownEnding> kKnownEndings = {};

KnownEnding EndingOf(const char* scenario, uint64_t seed) {
  for (const KnownEnding& known : kKnownEndings) {
    if (std::string(known.scenario) == scenario && known.seed == seed) return known;
  }
  return {scenario, seed, "success", true};
}

using Case = testing::ScenarioCase<Expected>;

class MoaScenarioCliTest : public ::testing::TestWithParam<Case> {};

TEST_P(MoaScenarioCliTest, IdentifiesItsOwnOutcomeAndRecovers) {
  const Expected& expected = GetParam().expected;
  const uint64_t seed = GetParam().seed;
  const testing::ScenarioRun run = testing::RunScenario(expected.scenario, seed);
  const testing::CliResult& result = run.cli;
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json& record = run.record;
  const KnownEnding ending = EndingOf(expected.scenario, seed);
  EXPECT_EQ(record["policy"], "mend");  // the default of the moa-* scenarios
  EXPECT_EQ(record["status"], ending.status) << record["report"];
  EXPECT_EQ(record["identified_outcome"], expected.outcome);
  EXPECT_EQ(record["true_outcome"], expected.outcome) << record["true_outcome_description"];
  EXPECT_EQ(record["tests_run"], json(expected.tests_run));
  EXPECT_EQ(record["ground_truth"]["success"], ending.lifted) << record["ground_truth"]["verdict"];
  // the episode that ran MOA: DECIDER's class, the analysis, the recovery
  const json* moa = nullptr;
  for (const json& episode : record["episodes"]) {
    if (!episode["outcome_analysis"].is_null()) {
      moa = &episode;
      break;
    }
  }
  ASSERT_NE(moa, nullptr);
  EXPECT_EQ((*moa)["decider"], "COMPLEX");
  EXPECT_EQ((*moa)["decision"], "patched");
  EXPECT_EQ((*moa)["outcome_analysis"]["result"], "identified");
  if (expected.first_patch == nullptr) {
    EXPECT_TRUE((*moa)["patch"].empty()) << (*moa)["patch"];
  } else {
    ASSERT_FALSE((*moa)["patch"].empty());
    EXPECT_THAT((*moa)["patch"][0].get<std::string>(), StartsWith(expected.first_patch));
  }
  // the printed record shows every test with what it eliminated
  EXPECT_THAT(result.output, HasSubstr("multiple outcome analysis ("));
  EXPECT_THAT(result.output, HasSubstr("identified: outcome " + std::string(expected.outcome)));
  EXPECT_THAT(result.output, HasSubstr("status: " + std::string(ending.status) + " (policy mend"));
}

INSTANTIATE_TEST_SUITE_P(Chapter5, MoaScenarioCliTest,
                         ::testing::ValuesIn(testing::ScenarioCases(Expectations(), kSeeds)),
                         testing::ScenarioCaseName());

TEST(MoaScenarioCliMiscTest, TheTestsPrintWhatTheyEliminated) {
  auto result = RunMend("scenario moa-left-touch");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("HAND-ON-OBJECT: true ("));
  EXPECT_THAT(result.output, HasSubstr("; eliminated PALM-TOUCH IN-GRASP OUTSIDE-GRASP\n"));
  EXPECT_THAT(result.output, HasSubstr("ACQUIRE LEFT-BUMP-TEST: true (bump: "));
  EXPECT_THAT(result.output, HasSubstr("ACQUIRE CENTRE-BUMP-TEST: false (no bump: "));
  EXPECT_THAT(result.output, HasSubstr("; eliminated RIGHT-TOUCH\n"));
  EXPECT_THAT(result.output, HasSubstr("true outcome at NODE-C (scoring only): LEFT-TOUCH"));
}

TEST(MoaScenarioCliMiscTest, PolicyFraOnAMoaScenarioRelocatesInstead) {
  auto result = RunMend("scenario moa-left-touch --policy fra");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, ::testing::Not(HasSubstr("multiple outcome analysis")));
  EXPECT_THAT(result.output, HasSubstr("patch: APPROACH(ROCK1); LOCATE-RELATIVE-TO-HAND(ROCK1)"));
}

TEST(MoaScenarioCliMiscTest, UnknownPolicyListsThemAll) {
  auto result = RunMend("scenario moa-in-grasp --policy replanning");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("--policy replanning: unknown policy 'replanning'; expected "
                                       "one of none, retry, replan, fra, moa, mend, moa-bayes, "
                                       "mend-bayes, retry-fra"));
}

}  // namespace
}  // namespace mend::tools
