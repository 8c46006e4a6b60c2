// Tests for tools/cli/cmd_scenario.cc, sim/episodes/scenarios.cc and
// tools/campaign/records/recovery_json.cc: the thesis's five failure-reason scenarios (4.6.1-4.6.5)
// in physics, through the binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"
#include "tests/tools/scenario_cases.h"

namespace mend::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using testing::RunMend;

struct Expected {
  const char* scenario;
  const char* status;
  json explanation;   // [[type, reason, action], ...] root first; null for none
  json alternatives;  // each like explanation
  json patch;
};

json Chain(std::initializer_list<std::array<const char*, 3>> links) {
  json chain = json::array();
  for (const auto& [type, reason, action] : links) {
    chain.push_back({{"type", type}, {"reason", reason}, {"action", action}});
  }
  return chain;
}

const char* kMhtg = "MOVE-HAND-TO-GRASP(ROCK1)";
const json kLocAccPatch = {"APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)", kMhtg};

std::vector<Expected> Expectations() {
  return {
      {"operational",
       "success",
       Chain({{"goal", "WITHIN-GRASP(ROCK1)", kMhtg}, {"operational", "SERVO-ERROR", kMhtg}}),
       json::array(),
       {kMhtg}},
      {"information", "success",
       Chain({{"goal", "WITHIN-GRASP(ROCK1)", kMhtg},
              {"information", "LOCATION(ROCK1)", kMhtg},
              {"operational", "INACCURACY", "LOCATE(ROCK1)"}}),
       json::array(), kLocAccPatch},
      {"anomalous", "human_aid", nullptr, json::array(), kLocAccPatch},
      {"multiple-explanations",
       "success",
       Chain({{"goal", "IN-HAND(ROCK1)", "GRASP(ROCK1)"},
              {"precondition", "WITHIN-GRASP(ROCK1)", "GRASP(ROCK1)"},
              {"information", "LOCATION(ROCK1)", kMhtg},
              {"operational", "INACCURACY", "LOCATE(ROCK1)"}}),
       json::array({Chain({{"goal", "IN-HAND(ROCK1)", "GRASP(ROCK1)"},
                           {"operational", "SLIDE-OUT", "GRASP(ROCK1)"}})}),
       {"OPEN", "APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)", kMhtg, "GRASP(ROCK1)"}},
      {"constraint", "human_aid",
       Chain({{"goal", "IN-CONTACT(ROCK1, STATION1)", "TRANSPORT(ROCK1, STATION1)"},
              {"constraint", "MOVABLE(ROCK1)", "TRANSPORT(ROCK1, STATION1)"}}),
       json::array(), json::array()},
  };
}

// Every failure-reason scenario on five seeds (the seed varies the rock's pose and the
// background servo and potentiometer errors).
constexpr std::array<uint64_t, 5> kSeeds = {1, 2, 3, 4, 5};

using Case = testing::ScenarioCase<Expected>;

class ScenarioCliTest : public ::testing::TestWithParam<Case> {
 protected:
  json Run() {
    const testing::ScenarioRun run =
        testing::RunScenario(GetParam().expected.scenario, GetParam().seed);
    EXPECT_EQ(run.cli.exit_code, 0) << run.cli.output;
    return run.record;
  }
};

TEST_P(ScenarioCliTest, ExplanationPatchAndStatusAreTheThesisOnes) {
  const Expected& expected = GetParam().expected;
  const json record = Run();
  EXPECT_EQ(record["scenario"], expected.scenario);
  EXPECT_EQ(record["policy"], "fra");
  EXPECT_EQ(record["status"], expected.status);
  EXPECT_EQ(record["explanation"], expected.explanation);
  EXPECT_EQ(record["alternatives"], expected.alternatives);
  EXPECT_EQ(record["patch"], expected.patch);
  ASSERT_TRUE(record["tree"].is_object());
  EXPECT_FALSE(record["tree"]["links"].empty());
  // ground truth agrees with MEND's verdict
  EXPECT_EQ(record["ground_truth"]["success"], std::string(expected.status) == "success");
}

INSTANTIATE_TEST_SUITE_P(Thesis46, ScenarioCliTest,
                         ::testing::ValuesIn(testing::ScenarioCases(Expectations(), kSeeds)),
                         testing::ScenarioCaseName());

TEST(ScenarioCliMiscTest, TheInformationScenarioBumpsWithBothTriggers) {
  auto result = RunMend("scenario information");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("completion message SATURATION"));
  EXPECT_THAT(result.output, HasSubstr("TOLERANCE-EXCEEDED: hand"));
  EXPECT_THAT(result.output, HasSubstr("IPB--> A1 NODE-A LOCATE(ROCK1)"));
}

TEST(ScenarioCliMiscTest, AnomalyNamesLocateRelativeToHand) {
  auto result = RunMend("scenario anomalous");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("no explanation: information LOCATION(ROCK1) incorrectly "
                                       "provided by NODE-G LOCATE-RELATIVE-TO-HAND(ROCK1)"));
}

TEST(ScenarioCliMiscTest, PolicyNoneAbortsAtTheFirstFailure) {
  auto result = RunMend("scenario operational --policy none");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("status: aborted (policy none"));
}

TEST(ScenarioCliMiscTest, DotDrawsFailureNodesAsEllipsesAndActionsAsBoxes) {
  const fs::path dot = fs::temp_directory_path() / "mend_scenario_tree.dot";
  auto result = RunMend("scenario information --dot " + dot.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  std::ifstream in(dot);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("digraph"));
  EXPECT_THAT(text, HasSubstr("shape=box"));
  EXPECT_THAT(text, HasSubstr("IPB"));
  fs::remove(dot);
}

TEST(ScenarioCliMiscTest, BadInputIsExitTwoWithAHint) {
  auto unknown = RunMend("scenario informaton");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output,
              HasSubstr("unknown scenario 'informaton'; did you mean 'information'?"));
  auto policy = RunMend("scenario information --policy magic");
  EXPECT_EQ(policy.exit_code, 2);
  EXPECT_THAT(policy.output,
              HasSubstr("--policy magic: unknown policy 'magic'; expected one of none, retry, "
                        "replan"));
}

}  // namespace
}  // namespace mend::tools
