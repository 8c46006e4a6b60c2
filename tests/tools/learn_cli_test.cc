// Tests for tools/cli/cmd_learn.cc through the binary: bad input exits 2 with a message; a
// small run writes a model that the knowledge accepts, with its counts, and the same bytes for
// any --jobs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

using testing::FreshTempDir;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ReadFile;
using testing::RunMend;

TEST(LearnCliTest, BadSeedsAndOutputsAreRefusedBeforeAnyTrial) {
  const std::string dir = FreshTempDir("learn");
  auto r = RunMend("learn --seeds 9-3 --out '" + dir + "/m.kb'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--seeds 9-3: the range 9-3 runs backwards"));
  r = RunMend("learn --seeds 5,x --out '" + dir + "/m.kb'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("'x' is not a seed"));
  r = RunMend("learn --seeds 5,5 --out '" + dir + "/m.kb'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("seed 5 is given twice"));
  r = RunMend("learn --seeds 5 --trials 2 --out '" + dir + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("is a directory"));
  EXPECT_THAT(r.output, Not(HasSubstr("mend learn:")));
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.kb"));
}

TEST(LearnCliTest, ASmallRunWritesACheckedModelWithItsCountsForAnyJobs) {
  const std::string dir = FreshTempDir("learn");
  const std::string args = "learn --seeds 5,6 --trials 6 --out '" + dir;
  auto one = RunMend(args + "/one.kb' --jobs 1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_THAT(one.output, HasSubstr("entries that differ from the shipped model:"));
  auto many = RunMend(args + "/many.kb' --jobs 5");
  ASSERT_EQ(many.exit_code, 0) << many.output;
  const std::string text = ReadFile(dir + "/one.kb");
  EXPECT_EQ(text, ReadFile(dir + "/many.kb"));  // the file does not name --jobs or --out
  EXPECT_THAT(text, HasSubstr("; Outcome discovery on seeds 5, 6 (6 trials each)"));
  EXPECT_THAT(text, HasSubstr("(OUTCOME-MODEL MHTG-OUTCOMES"));
  EXPECT_THAT(text, HasSubstr("true, 95% credible ["));
  auto check = RunMend("check '" + dir + "/one.kb'");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
}  // namespace mend::tools
