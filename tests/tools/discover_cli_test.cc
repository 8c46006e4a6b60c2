// Tests for tools/cli/cmd_discover.cc and tools/campaign/discovery/discovery_report.cc, through the
// binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

using testing::FreshTempDir;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunMend;

TEST(DiscoverCliTest, SmallCampaignWritesTheJsonAndTheSummary) {
  const std::string out = FreshTempDir("discover") + "/small";
  // a snapshot of an earlier run into the same directory
  std::filesystem::create_directories(out + "/snapshots");
  std::ofstream(out + "/snapshots/stale.png") << "old";
  auto result = RunMend(
      "discover --action move-hand-to-grasp --trials 4 --seed 5 --jobs 2 --out '" + out + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/snapshots/stale.png"));
  EXPECT_THAT(result.output, HasSubstr("discover: 4/4 trials ("));
  EXPECT_THAT(result.output, HasSubstr("moa_accuracy: "));
  const nlohmann::json json = nlohmann::json::parse(ReadFile(out + "/discovery.json"));
  for (const char* key : {"trials", "seed", "action", "model", "distributions", "frequencies",
                          "empirical_matrix", "derived_matrix", "contradictions", "uncatalogued",
                          "confusion", "moa_accuracy", "moa_cases", "min_tests", "records"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["trials"], 4);
  EXPECT_EQ(json["seed"], 5);
  EXPECT_EQ(json["action"], "MOVE-HAND-TO-GRASP");
  EXPECT_EQ(json["model"], "MHTG-OUTCOMES");
  EXPECT_TRUE(json["frequencies"].contains("uncatalogued"));
  EXPECT_TRUE(json["frequencies"].contains("no-failure"));
  EXPECT_TRUE(json["frequencies"].contains("LEFT-TOUCH"));
  int total = 0;
  for (const auto& [label, count] : json["frequencies"].items()) total += count.get<int>();
  EXPECT_EQ(total, 4);
  EXPECT_EQ(json["empirical_matrix"]["HAND-ON-OBJECT"]["LEFT-TOUCH"].size(), 3u);
  EXPECT_TRUE(json["derived_matrix"]["VISION"].contains("OUTSIDE-GRASP"));
  EXPECT_TRUE(json["min_tests"].contains("sufficient"));
  ASSERT_EQ(json["records"].size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const nlohmann::json& r = json["records"][i];
    EXPECT_EQ(r["index"], i);
    for (const char* key :
         {"seed", "sampled", "label", "description", "tests", "identified", "tests_run"}) {
      EXPECT_TRUE(r.contains(key)) << key;
    }
  }
  const std::string summary = ReadFile(out + "/summary.md");
  EXPECT_THAT(summary, HasSubstr("# Outcome discovery: MOVE-HAND-TO-GRASP"));
  EXPECT_THAT(summary, HasSubstr("discover --action move-hand-to-grasp --trials 4 --seed 5"));
  EXPECT_THAT(summary, HasSubstr("## Derived matrix next to the shipped one"));
  EXPECT_THAT(summary, HasSubstr("## Confusion matrix"));
  EXPECT_THAT(summary, HasSubstr("## Minimum test set"));
}

TEST(DiscoverCliTest, ProbesAreReadFromEachFailureAndSeparationsReported) {
  const std::string out = FreshTempDir("discover") + "/probes";
  auto result = RunMend("discover --action move-hand-to-grasp --trials 6 --seed 5 --out '" + out +
                        "' --probes ALONG-PROBE-3,TOUCH-PROBE+20");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json json = nlohmann::json::parse(ReadFile(out + "/discovery.json"));
  for (const char* key : {"clusters", "separations", "readings_order"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  int failures = 0;
  for (const nlohmann::json& r : json["records"]) {
    if (r["kind"] != "action-failed") {
      EXPECT_FALSE(r.contains("probes"));
      continue;
    }
    ++failures;
    ASSERT_EQ(r["probes"].size(), 2u);
    EXPECT_EQ(r["probes"][0]["test"], "ALONG-PROBE-3");
    EXPECT_EQ(r["probes"][1]["test"], "TOUCH-PROBE+20");
    EXPECT_GT(r["probes"][0]["seconds"].get<double>(), 0);
    EXPECT_TRUE(r["signature"].contains("pads"));
  }
  EXPECT_GT(failures, 0);
  EXPECT_THAT(ReadFile(out + "/summary.md"), HasSubstr("## Clusters of uncatalogued states"));
  // the same bytes with more workers than trials' failures and than cores
  auto again = RunMend("discover --action move-hand-to-grasp --trials 6 --seed 5 --out '" + out +
                       "-j5' --jobs 5 --probes ALONG-PROBE-3,TOUCH-PROBE+20");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ReadFile(out + "/discovery.json"), ReadFile(out + "-j5/discovery.json"));
}

TEST(DiscoverCliTest, AnUnknownProbeIsBadInputWithASuggestion) {
  const std::string out = FreshTempDir("discover") + "/bad-probe";
  auto result = RunMend("discover --action move-hand-to-grasp --trials 2 --out '" + out +
                        "' --probes ALONG-PROBE-3,ALONG-PROBE-5MM");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("--probes: 'ALONG-PROBE-5MM' is no probe; did you mean 'ALONG-PROBE-5'?"));
  EXPECT_FALSE(std::filesystem::exists(out + "/discovery.json"));
}

TEST(DiscoverCliTest, UnknownActionIsBadInputWithASuggestion) {
  const std::string out = FreshTempDir("discover") + "/bad_action";
  auto result = RunMend("discover --action move-hand-to-grsp --trials 4 --out '" + out + "'");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("--action move-hand-to-grsp: unknown action; did you mean "
                                       "'move-hand-to-grasp'?"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(DiscoverCliTest, TooFewTrialsIsBadInput) {
  auto result = RunMend("discover --action move-hand-to-grasp --trials 0 --out '" +
                        FreshTempDir("discover") + "/zero'");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("--trials: '0' is out of range 1..10000000"));
}

TEST(DiscoverCliTest, BadJobsIsBadInput) {
  auto result = RunMend("discover --action move-hand-to-grasp --trials 1 --jobs 0 --out '" +
                        FreshTempDir("discover") + "/jobs'");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("--jobs: '0' is out of range 1..2147483647"));
}

TEST(DiscoverCliTest, OutputThatIsAFileIsBadInputAndLeftAlone) {
  const std::string file = FreshTempDir("discover") + "/a_file";
  std::ofstream(file) << "keep me\n";
  auto result = RunMend("discover --action move-hand-to-grasp --trials 1 --out '" + file + "'");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("exists and is not a directory"));
  EXPECT_EQ(ReadFile(file), "keep me\n");
}

TEST(DiscoverCliTest, MissingOptionsAreBadInput) {
  auto result = RunMend("discover --action move-hand-to-grasp --trials 2");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("--out is required"));
}

// --outcome-model: a model file replaces the shipped model of the action; a file with an
// error, or without a model of the action, is bad input that names the file and the line.
TEST(DiscoverCliTest, AnOutcomeModelFileReplacesTheShippedModel) {
  const std::string dir = FreshTempDir("discover");
  std::string model =
      ReadFile(std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/outcomes/move_hand_to_grasp.kb");
  const std::string row = "(ACQUIRE VISION 10            0   0   0  -1  -1   1)";
  ASSERT_NE(model.find(row), std::string::npos);
  std::ofstream(dir + "/vision.kb")
      << model.replace(model.find(row), row.size(), "(ACQUIRE VISION 10 0 0 0 0 0 0)");
  auto result = RunMend("discover --action move-hand-to-grasp --trials 2 --seed 5 --out '" + dir +
                        "/given' --outcome-model '" + dir + "/vision.kb'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("(MHTG-OUTCOMES of " + dir + "/vision.kb)"));
  // the model the run scored is the file's: VISION's OUTSIDE-GRASP entry 0 (the shipped 1)
  const nlohmann::json json = nlohmann::json::parse(ReadFile(dir + "/given/discovery.json"));
  EXPECT_EQ(json["shipped_matrix"]["VISION"]["OUTSIDE-GRASP"], 0);
  EXPECT_EQ(json["shipped_matrix"]["TOUCH-TEST"]["OUTSIDE-GRASP"], -1);
  EXPECT_THAT(ReadFile(dir + "/given/summary.md"), HasSubstr("--outcome-model"));

  std::ofstream(dir + "/broken.kb") << "(OUTCOME-MODEL M\n  (ACTION MOVE-HAND-TO-GRASP (rock))\n"
                                       "  (OUTCOMES A B)\n  (FEEDBACK T 1))\n";
  result = RunMend("discover --action move-hand-to-grasp --trials 2 --out '" + dir +
                   "/b' --outcome-model '" + dir + "/broken.kb'");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr(dir + "/broken.kb:4:"));
  EXPECT_THAT(result.output, HasSubstr("--outcome-model " + dir +
                                       "/broken.kb: the outcome model "
                                       "has errors"));
  std::ofstream(dir + "/other.kb")
      << ReadFile(std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/outcomes/grasp_slide_out.kb");
  result = RunMend("discover --action move-hand-to-grasp --trials 2 --out '" + dir +
                   "/o' --outcome-model '" + dir + "/other.kb'");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("has no outcome model of MOVE-HAND-TO-GRASP"));
}

}  // namespace
}  // namespace mend::tools
