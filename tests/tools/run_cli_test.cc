// Tests for tools/cli/cmd_run.cc, tools/campaign/records/trace_json.cc and
// tools/campaign/io/atomic_file.cc, through the binary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunMend;

class RunCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mend_run_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  nlohmann::json ReadJson(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
};

TEST_F(RunCliTest, PickupInPhysicsExitsZeroAndWritesTheTrace) {
  const fs::path json = dir_ / "out.json";
  auto result = RunMend("run --plan PICKUP --args ROCK1 --seed 1 --json " + json.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("NODE-D  GRASP(ROCK1)"));
  EXPECT_THAT(result.output, HasSubstr("MEND: PICKUP(ROCK1) achieved"));
  EXPECT_THAT(result.output, HasSubstr("status: success (policy fra"));
  nlohmann::json record = ReadJson(json);
  EXPECT_EQ(record["status"], "success");
  EXPECT_EQ(record["mend_status"], "ACHIEVED");
  EXPECT_EQ(record["policy"], "fra");
  EXPECT_TRUE(record["episodes"].empty());
  EXPECT_EQ(record["seed"], 1);
  ASSERT_EQ(record["trace"]["nodes"].size(), 5u);
  EXPECT_EQ(record["trace"]["nodes"][3]["action"], "GRASP");
  EXPECT_EQ(record["trace"]["nodes"][3]["status"], "COMPLETED");
  EXPECT_EQ(record["trace"]["nodes"][3]["unverified"][0]["condition"], "WITHIN-GRASP(ROCK1)");
  EXPECT_TRUE(record["ground_truth"]["success"]);
}

TEST_F(RunCliTest, CollectInPhysicsExitsZero) {
  auto result = RunMend("run --plan COLLECT --args ROCK1 STATION1 --seed 1");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("LETGO(ROCK1, STATION1)"));
  EXPECT_THAT(result.output, HasSubstr("ROCK1 on STATION1: yes"));
}

TEST_F(RunCliTest, TraceShowsTheFlowBetweenMendAndTheOperativeModules) {
  auto result = RunMend("run --plan PICKUP --args ROCK1 --trace");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_THAT(result.output, HasSubstr("MEND  IDLE -> PLAN-INITIATOR  PICKUP(ROCK1)"));
  EXPECT_THAT(result.output, HasSubstr("--> (EYE LOCATE ROCK1)"));
  EXPECT_THAT(result.output, HasSubstr("<-- [ARM COMPLETED]"));
}

TEST_F(RunCliTest, AbortedPlanExitsThree) {
  auto result = RunMend("run --plan PICKUP --args ROCK1 --scene mjcf/clutter.xml");
  EXPECT_EQ(result.exit_code, 3) << result.output;
  EXPECT_THAT(result.output, HasSubstr("completion message SATURATION"));
}

TEST_F(RunCliTest, PolicyNoneAbortsWherePolicyFraRecovers) {
  // the same wrong LOCATION twice: with recovery it is explained and patched
  auto none = RunMend("run --plan PICKUP --args ROCK1 --scene mjcf/hidden_stone.xml --policy none");
  EXPECT_EQ(none.exit_code, 3) << none.output;
  EXPECT_THAT(none.output, HasSubstr("status: aborted (policy none"));
  auto fra = RunMend("run --plan PICKUP --args ROCK1 --scene mjcf/hidden_stone.xml");
  EXPECT_EQ(fra.exit_code, 3) << fra.output;
  EXPECT_THAT(fra.output, HasSubstr("patch: APPROACH(ROCK1); LOCATE-RELATIVE-TO-HAND(ROCK1)"));
  EXPECT_THAT(fra.output, HasSubstr("status: human_aid (policy fra"));
}

TEST_F(RunCliTest, MisspelledPlanIsBadInputWithASuggestion) {
  auto result = RunMend("run --plan PIKCUP --args ROCK1");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("unknown plan or action 'PIKCUP'; did you mean 'PICKUP'?"));
}

TEST_F(RunCliTest, MissingArgumentIsBadInput) {
  auto result = RunMend("run --plan COLLECT --args ROCK1");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr("parameter 'station' is unbound"));
}

TEST_F(RunCliTest, MalformedPlanFileIsReportedWithFileAndLine) {
  const fs::path plan = dir_ / "bad.plan";
  std::ofstream(plan) << "LIFTOFF = (rock)\nBEGIN\n  LOCATE(rock)\n  GRASP(rock)\nEND\n";
  auto result = RunMend("run --plan LIFTOFF --args ROCK1 --plan-file " + plan.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.output, HasSubstr(plan.string() + ":4:"));
}

TEST_F(RunCliTest, UnwritableJsonIsBadInputAndLeavesNoFile) {
  const fs::path blocker = dir_ / "file";
  std::ofstream(blocker) << "x";
  const fs::path json = blocker / "out.json";  // a path under a regular file
  auto result = RunMend("run --plan PICKUP --args ROCK1 --json " + json.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("cannot write " + json.string()));
  EXPECT_FALSE(fs::exists(json));
}

TEST_F(RunCliTest, VideoRecordsTheTrial) {
  const fs::path video = dir_ / "pickup.avi";
  auto result = RunMend("run --plan PICKUP --args ROCK1 --video " + video.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  ASSERT_TRUE(fs::exists(video));
  EXPECT_GT(fs::file_size(video), 100000u);
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace mend::tools
