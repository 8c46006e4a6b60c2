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

TEST(LearnCliTest, AProbeAddsItsTestAndTheNamedFig58StateWithHumanAid) {
  const std::string dir = FreshTempDir("learn");
  auto bad =
      RunMend("learn --seeds 5 --trials 2 --probe ALONG-PROBE-33MM --out '" + dir + "/bad.kb'");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("--probe ALONG-PROBE-33MM: no probe"));
  auto r = RunMend("learn --seeds 5 --trials 6 --probe ALONG-PROBE-3 --out '" + dir + "/p.kb'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = ReadFile(dir + "/p.kb");
  EXPECT_THAT(text, HasSubstr("--trials 6 --probe ALONG-PROBE-3"));
  EXPECT_THAT(text, HasSubstr("(RECOVERY LONG-ONE-TOUCH HUMAN-AID)"));
  EXPECT_THAT(text, HasSubstr("(ACQUIRE-WHEN ALONG-PROBE-3 DOUBLE-TOUCH LONG-ONE-TOUCH)"));
  EXPECT_THAT(text, HasSubstr("(READINGS ALONG-PROBE-3 "));
  EXPECT_THAT(text, HasSubstr("(ACQUIRE ALONG-PROBE-3 7 "));  // about 7 s of robot time
  auto check = RunMend("check '" + dir + "/p.kb'");
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

}  // namespace
}  // namespace mend::tools
