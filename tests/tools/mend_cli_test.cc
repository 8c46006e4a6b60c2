// Tests for tools/cli/main.cc, tools/cli/cmd_selftest.cc and tools/campaign/io/data_dir.cc, through
// the binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using testing::RunMend;

TEST(MendCliTest, VersionPrintsTheVersion) {
  auto result = RunMend("--version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output,
              MatchesRegex("mend [0-9]+\\.[0-9]+\\.[0-9]+ \\(MuJoCo 2\\.2\\.2\\)\n"));
}

TEST(MendCliTest, HelpTeachesTheSubcommandsAndExitCodes) {
  auto result = RunMend("--help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("selftest"));
  EXPECT_THAT(result.output, HasSubstr("Exit codes"));
}

TEST(MendCliTest, SelftestLiftsTheRockFromAnyWorkingDirectory) {
  auto result = RunMend("selftest", "/", /*search_data_dir=*/true);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, MatchesRegex("(.|\n)*rock lift height: 0\\.1[5-9][0-9] m(.|\n)*"));
  EXPECT_THAT(result.output, HasSubstr("selftest: PASS"));
}

TEST(MendCliTest, SelftestWithMissingSceneIsBadInput) {
  auto result = RunMend("selftest --scene /nonexistent/scene.xml");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output,
              HasSubstr("/nonexistent/scene.xml: error: cannot open model file: No such file"));
}

TEST(MendCliTest, SelftestWithMissingRockIsBadInput) {
  auto result = RunMend("selftest --rock rock9");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("has no body 'rock9'"));
}

TEST(MendCliTest, BadDataDirIsBadInput) {
  auto result = RunMend("--data-dir /tmp/nothing-here selftest");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output,
              HasSubstr("--data-dir /tmp/nothing-here: no mjcf/jpl_robot.xml there"));
}

TEST(MendCliTest, UnknownSubcommandIsBadInput) {
  auto result = RunMend("frobnicate");
  EXPECT_EQ(result.exit_code, 2);
}

TEST(MendCliTest, CheckValidatesTheShippedKnowledgeAndOutcomeModels) {
  auto result = RunMend("check");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("mend check: 6 files valid"));
}

TEST(MendCliTest, CheckFindsAnUnknownRecoveryStepOfAnOutcomeModel) {
  const std::string root = MEND_TEST_DATA_DIR;
  std::ifstream in(root + "/core/knowledge/outcomes/move_hand_to_grasp.kb");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string step = "SEARCH-LEFT (rock FAILURE-HAND)";
  ASSERT_NE(text.find(step), std::string::npos);
  text.replace(text.find(step), step.size(), "SEARCH-LEFTT (rock FAILURE-HAND)");
  const std::string bad = "/tmp/mend_bad_outcomes.kb";
  std::ofstream(bad) << text;
  auto result = RunMend("check " + root + "/core/knowledge/actions.kb " + root +
                        "/core/knowledge/plans/recovery.plan " + bad);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output,
              HasSubstr(bad + ":50:24: error: 'SEARCH-LEFTT' is neither an action nor a plan; "
                              "did you mean 'SEARCH-LEFT'?"));
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace mend::tools
