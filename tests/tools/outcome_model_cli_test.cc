// `--outcome-model FILE` on `mend campaign` and `mend run`, and the probabilistic MOA's
// policies there, through the binary: the file replaces the shipped model, its errors are the
// user's (FILE:LINE), a campaign names it in config.toml and provenance.json, and --resume
// refuses a changed file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunMend;

const std::string kSmoke = std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns/smoke.toml";
const std::string kShipped =
    std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/outcomes/move_hand_to_grasp.kb";

TEST(OutcomeModelCliTest, ABrokenFileIsBadInputAtItsLineBeforeAnyTrial) {
  const fs::path dir = fs::path(FreshTempDir("model_cli_broken"));
  std::ofstream(dir / "broken.kb") << "(OUTCOME-MODEL M\n  (ACTION MOVE-HAND-TO-GRASP (rock))\n"
                                      "  (OUTCOMES A B)\n  (FEEDBACK T 1 -1)\n"
                                      "  (READINGS T 3/2 0/1)\n"
                                      "  (RECOVERY A NULL-PLAN)\n  (RECOVERY B NULL-PLAN))\n";
  const std::string file = (dir / "broken.kb").string();
  testing::CliResult result = RunMend("campaign --config " + kSmoke + " --trials 1 --out " +
                                      (dir / "c").string() + " --outcome-model " + file);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr(file + ":5:15: error: expected a count k/n"));
  EXPECT_THAT(result.output,
              HasSubstr("--outcome-model " + file + ": the outcome model has errors"));
  EXPECT_FALSE(fs::exists(dir / "c" / "results.jsonl"));
  result = RunMend("run --config " + kSmoke + " --trial 0 --policy mend --outcome-model " + file);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr(file + ":5:15:"));
}

TEST(OutcomeModelCliTest, ACampaignNamesTheFileAndRefusesToResumeWithAChangedOne) {
  const fs::path dir = fs::path(FreshTempDir("model_cli_resume"));
  const fs::path model = dir / "model.kb";
  std::ofstream(model) << ReadFile(kShipped);
  const std::string run = "campaign --config " + kSmoke + " --trials 1 --policy none,mend-bayes " +
                          "--no-pictures --out " + (dir / "c").string() + " --outcome-model " +
                          model.string();
  testing::CliResult result = RunMend(run);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(ReadFile(dir / "c" / "config.toml"),
              HasSubstr("outcome_model = \"" + model.string() + "\"\n"));
  const nlohmann::json provenance = nlohmann::json::parse(ReadFile(dir / "c" / "provenance.json"));
  ASSERT_TRUE(provenance.contains("outcome_model_file"));
  EXPECT_THAT(ReadFile(dir / "c" / "results.jsonl"), HasSubstr("\"policy\":\"mend-bayes\""));
  // the same file resumes (nothing left to run); a changed one is another model
  result = RunMend(run + " --resume");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  std::ofstream(model, std::ios::app) << "; edited\n";
  result = RunMend(run + " --resume");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("made by another build or model"));
  EXPECT_THAT(result.output, HasSubstr("outcome_model_file"));
}

TEST(OutcomeModelCliTest, AnUnknownPolicyListsTheBayesOnesAmongTheKnown) {
  const testing::CliResult result =
      RunMend("run --config " + kSmoke + " --trial 0 --policy mend-bays");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("--policy mend-bays: unknown policy 'mend-bays'; did you "
                                       "mean 'mend-bayes'?; expected one of none, retry, replan, "
                                       "fra, moa, mend, moa-bayes, mend-bayes, retry-fra, oracle"));
}

}  // namespace
}  // namespace mend::tools
