// Tests for tools/cli/cmd_tests_min.cc, through the binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

using ::testing::HasSubstr;
using testing::RunMend;

const std::string kShipped =
    std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/outcomes/mhtg_tests.csv";

std::string TempDir() {
  auto dir =
      std::filesystem::temp_directory_path() / ("mend_tests_min_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string WriteCsv(const std::string& name, const std::string& text) {
  std::string path = TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(TestsMinCliTest, ShippedMatrixPrintsItsMinimumTestSetAndPolicy) {
  auto result = RunMend("tests-min '" + kShipped + "'");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("6 outcomes, 5 tests\n"
                                       "sufficient: no; 5 pair(s) no test separates:\n"
                                       "  LEFT-TOUCH / RIGHT-TOUCH\n"));
  EXPECT_THAT(result.output,
              HasSubstr("minimum test set (separates every separable pair): 2 test(s), proven "
                        "optimal\n  HAND-ON-OBJECT\n  PALM-ON-OBJECT\n"));
  EXPECT_THAT(result.output, HasSubstr("under uniform priors: 1.5):\nHAND-ON-OBJECT?\n"));
}

TEST(TestsMinCliTest, JsonHasTheIssueKeys) {
  std::string json_path = TempDir() + "/out/tm.json";
  auto result = RunMend("tests-min '" + kShipped + "' --json '" + json_path + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  nlohmann::json json = ReadJson(json_path);
  EXPECT_EQ(json["sufficient"], false);
  EXPECT_EQ(json["unseparated_pair"], nlohmann::json({"LEFT-TOUCH", "RIGHT-TOUCH"}));
  EXPECT_EQ(json["min_tests"], nlohmann::json({"HAND-ON-OBJECT", "PALM-ON-OBJECT"}));
  EXPECT_EQ(json["min_size"], 2);
  EXPECT_EQ(json["optimal"], true);
  EXPECT_EQ(json["policy"]["expected_cost"], 1.5);
  EXPECT_EQ(json["policy"]["tree"]["test"], "HAND-ON-OBJECT");
  EXPECT_EQ(json["policy"]["tree"]["if_false"]["if_true"]["outcomes"],
            nlohmann::json({"PALM-TOUCH", "OUTSIDE-GRASP"}));
}

// --json through a symbolic link replaces the file it names and keeps the link; "-" is stdout.
TEST(TestsMinCliTest, JsonIsWrittenThroughALinkOrToStdout) {
  namespace fs = std::filesystem;
  const fs::path dir = TempDir() + "/link";
  fs::create_directories(dir);
  std::ofstream(dir / "target.json") << "old";
  fs::remove(dir / "link.json");
  fs::create_symlink("target.json", dir / "link.json");
  auto result =
      RunMend("tests-min '" + kShipped + "' --json '" + (dir / "link.json").string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(ReadJson((dir / "target.json").string())["min_size"], 2);
  auto out = RunMend("tests-min '" + kShipped + "' --json -");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const std::string text = out.output.substr(out.output.rfind("\n{\n") + 1);
  EXPECT_EQ(nlohmann::json::parse(text)["min_size"], 2);
  EXPECT_FALSE(fs::exists("-"));
}

TEST(TestsMinCliTest, CostsAndPriorsChangeTheAnswer) {
  std::string csv = WriteCsv("costs.csv",
                             "test,A,B,C,cost\n"
                             "IS-A,1,-1,-1,5\n"
                             "IS-B,-1,1,-1,5\n"
                             "IS-C,-1,-1,1,1\n"
                             "A-NOT-B,1,-1,0,1\n"
                             "prior,0.1,0.2,0.7,\n");
  std::string json_path = TempDir() + "/costs.json";
  auto result = RunMend("tests-min '" + csv + "' --costs --priors --json '" + json_path + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("sufficient: yes"));
  EXPECT_THAT(result.output, HasSubstr("2 test(s), total cost 2, proven optimal\n"
                                       "  IS-C\n  A-NOT-B\n"));
  nlohmann::json json = ReadJson(json_path);
  EXPECT_EQ(json["unseparated_pair"], nullptr);
  EXPECT_EQ(json["min_tests"], nlohmann::json({"IS-C", "A-NOT-B"}));
  EXPECT_DOUBLE_EQ(json["policy"]["expected_cost"].get<double>(), 1.3);
  EXPECT_EQ(json["policy"]["tree"]["test"], "IS-C");
}

TEST(TestsMinCliTest, GreedyStatesItsGuarantee) {
  auto result = RunMend("tests-min '" + kShipped + "' --greedy");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("greedy test set (separates every separable pair): 2 "
                                       "test(s), proven optimal (greedy: within 1 + 2 ln n of "
                                       "the optimum)\n"));
}

TEST(TestsMinCliTest, RaggedRowIsBadInputWithLineAndColumn) {
  std::string csv = WriteCsv("ragged.csv", "test,A,B\nT1,1,-1\nT2,1\n");
  auto result = RunMend("tests-min '" + csv + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr(csv + ":3:5: error: row has 2 cells, the header has 3"));
}

TEST(TestsMinCliTest, BadEntryIsBadInputWithLineAndColumn) {
  std::string csv = WriteCsv("entry.csv", "test,A,B\nT1,1,2\n");
  auto result = RunMend("tests-min '" + csv + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output,
              HasSubstr(csv + ":2:6: error: entry '2' for test 'T1' is not 1, -1 or 0"));
}

TEST(TestsMinCliTest, CostsWithoutCostColumnAndMissingFileAreBadInput) {
  auto costs = RunMend("tests-min '" + kShipped + "' --costs");
  EXPECT_EQ(costs.exit_code, 2);
  EXPECT_THAT(costs.output, HasSubstr("--costs given, but the file has no 'cost' column"));
  auto priors = RunMend("tests-min '" + kShipped + "' --priors");
  EXPECT_EQ(priors.exit_code, 2);
  EXPECT_THAT(priors.output, HasSubstr("--priors given, but the file has no 'prior' row"));
  auto missing = RunMend("tests-min /nonexistent/m.csv");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(
      missing.output,
      HasSubstr("/nonexistent/m.csv: error: cannot read the file: No such file or directory"));
}

TEST(TestsMinCliTest, TheShippedOutcomeModelNeedsTheThesissInformationGatheringActions) {
  const std::string model =
      std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/outcomes/move_hand_to_grasp.kb";
  auto result = RunMend("tests-min '" + model + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr(": 6 outcomes, 10 tests\nsufficient: yes"));
  EXPECT_THAT(result.output, HasSubstr("minimum test set (sufficient): 5 test(s), proven optimal\n"
                                       "  HAND-ON-OBJECT\n  PALM-ON-OBJECT\n  TOUCH-TEST\n"
                                       "  CENTRE-BUMP-TEST\n  LEFT-BUMP-TEST\n"));
  // the decision tree of least expected cost is 5.2.3's order: bumps only on the object
  EXPECT_THAT(result.output, HasSubstr("HAND-ON-OBJECT?\n  true:  CENTRE-BUMP-TEST?\n"
                                       "    true:  DOUBLE-TOUCH\n    false: LEFT-BUMP-TEST?"));
}

TEST(TestsMinCliTest, AnOutcomeFileWithSeveralModelsNeedsModel) {
  const std::string two =
      WriteCsv("two.kb",
               "(OUTCOME-MODEL A (ACTION GRASP (rock)) (OUTCOMES X Y) (ACQUIRE T 1 1 -1)\n"
               "  (RECOVERY X NULL-PLAN) (RECOVERY Y NULL-PLAN))\n"
               "(OUTCOME-MODEL B (ACTION GRASP (rock)) (OUTCOMES X Y) (ACQUIRE T 1 1 -1)\n"
               "  (RECOVERY X NULL-PLAN) (RECOVERY Y NULL-PLAN))\n");
  auto result = RunMend("tests-min '" + two + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("2 outcome models (A, B); choose one with --model"));
  auto chosen = RunMend("tests-min '" + two + "' --model B");
  EXPECT_EQ(chosen.exit_code, 0) << chosen.output;
  auto unknown = RunMend("tests-min '" + two + "' --model C");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output, HasSubstr("no outcome model C (the file has A, B)"));
}

// A dense random matrix (a fixed seed): the exact search needs far more nodes than the budget.
std::string DenseMatrix(int outcomes, int tests) {
  std::mt19937 random(12);
  std::string text = "test";
  for (int o = 0; o < outcomes; ++o) text += ",O" + std::to_string(o);
  for (int t = 0; t < tests; ++t) {
    text += "\nT" + std::to_string(t);
    for (int o = 0; o < outcomes; ++o) {
      const unsigned v = random() % 3;
      text += v == 0 ? ",0" : v == 1 ? ",1" : ",-1";
    }
  }
  return text + "\n";
}

TEST(TestsMinCliTest, AnExhaustedNodeBudgetPrintsTheBestSetAndItsLowerBound) {
  const std::string csv = WriteCsv("dense.csv", DenseMatrix(40, 100));
  const std::string json_path = TempDir() + "/dense.json";
  auto result = RunMend("tests-min '" + csv + "' --max-nodes 1000 --json '" + json_path + "'");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr(", not proven optimal (the search stopped at --max-nodes "
                                       "1000; the optimum is at least "));
  const nlohmann::json json = ReadJson(json_path);
  EXPECT_EQ(json["optimal"], false);
  EXPECT_EQ(json["method"], "branch-and-bound");
  EXPECT_GT(json["min_size"].get<int>(), 0);
  EXPECT_LE(json["lower_bound"].get<double>(), json["min_cost"].get<double>());
  EXPECT_GE(json["nodes"].get<int>(), 1000);
}

}  // namespace
}  // namespace mend::tools
