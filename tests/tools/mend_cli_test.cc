// Tests for tools/main.cc, tools/cmd_selftest.cc and tools/data_dir.cc, through the binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mend::tools
