// Tests for tools/cli/cmd_eye_eval.cc and tools/cli/cmd_snapshot.cc through the built binary: bad
// input exits 2 with a message, snapshots cover every case with distinct images, and
// eye-eval is deterministic.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::RunMend;

std::string TempDir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / (name + std::to_string(static_cast<long>(getpid())));
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(EyeCliTest, EyeEvalRejectsBadInput) {
  auto r = RunMend("eye-eval --placements 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--placements"));
  r = RunMend("eye-eval --calibration-error -0.01");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--calibration-error"));
  // refused before the sweep: a path below a file cannot be created, even by root
  r = RunMend("eye-eval --placements 1 --json /proc/self/exe/e.json");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cannot write /proc/self/exe/e.json: /proc/self/exe is not a "
                                  "directory"));
  EXPECT_THAT(r.output, Not(HasSubstr("mend eye-eval:")));
}

TEST(EyeCliTest, EyeEvalWritesTheKeysAndIsDeterministic) {
  const std::string dir = TempDir("mend_eye_eval_");
  std::filesystem::create_directories(dir);
  // one worker, then more workers than placements and cores: the same numbers
  const std::string args = "eye-eval --placements 4 --seed 5 --json ";
  auto a = RunMend(args + dir + "/a.json --jobs 1");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  auto b = RunMend(args + dir + "/b.json --jobs 5");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  // the start-up line gives the workers started: 5 capped at twice the hardware threads and at
  // the 3 placements after the first
  const int hardware = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  EXPECT_THAT(b.output, HasSubstr(", " + std::to_string(std::min({5, 2 * hardware, 3})) +
                                  " worker thread(s)"));
  const std::string json = ReadFile(dir + "/a.json");
  EXPECT_EQ(json, ReadFile(dir + "/b.json"));
  for (const char* key : {"\"locate_mean_mm\"", "\"locate_p95_mm\"", "\"lrth_mean_mm\"",
                          "\"lrth_p95_mm\"", "\"zero_calibration_error\""}) {
    EXPECT_THAT(json, HasSubstr(key));
  }
  EXPECT_THAT(a.output, HasSubstr("target: LOCATE p95 <= 10 mm"));
  std::filesystem::remove_all(dir);
}

// --rock-sizes-from: placement k's rock is the one trial k of the config draws: within the
// config's [rock] bounds, not all alike, and refused before anything is printed when the file
// is bad or --rock-size is given too.
TEST(EyeCliTest, EyeEvalDrawsTheRocksOfACampaignConfig) {
  auto r =
      RunMend("eye-eval --placements 4 --seed 3 --calibration-error 0 --json - --rock-sizes-from " +
              std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns/discover-mhtg.toml");
  ASSERT_NE(r.exit_code, 2) << r.output;
  const std::string text = r.output.substr(r.output.find("{\n"));
  const nlohmann::json json = nlohmann::json::parse(text.substr(0, text.rfind('}') + 1));
  std::set<double> heights;
  for (const nlohmann::json& placement : json["zero_calibration_error"]["per_placement"]) {
    const std::vector<double> half = placement["half_extents_m"];
    ASSERT_EQ(half.size(), 3u);
    // discover-mhtg.toml: half_x, half_y 0.018-0.04 (a long rock's override: x to 0.08, y to
    // 0.064), half_z 0.02-0.055
    EXPECT_GE(half[0], 0.018);
    EXPECT_LE(half[0], 0.08);
    EXPECT_GE(half[1], 0.018);
    EXPECT_LE(half[1], 0.064);
    EXPECT_GE(half[2], 0.02);
    EXPECT_LE(half[2], 0.055);
    heights.insert(half[2]);
  }
  EXPECT_EQ(heights.size(), 4u);
  EXPECT_THAT(r.output, HasSubstr("the half extents trial k of"));
  r = RunMend("eye-eval --rock-sizes-from nosuch.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("nosuch.toml: error: cannot read the file"));
  EXPECT_THAT(r.output, Not(HasSubstr("mend eye-eval:")));
  r = RunMend("eye-eval --rock-size 0.03,0.03,0.03 --rock-sizes-from x.toml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--rock-size excludes --rock-sizes-from"));
}

TEST(EyeCliTest, SnapshotRejectsBadInput) {
  auto r = RunMend("snapshot --out /tmp/never-written");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("give --outcomes"));
  r = RunMend("snapshot --outcomes");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--out DIR is required"));
  r = RunMend("snapshot --outcomes --out /proc/mend-snapshots");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--out /proc/mend-snapshots: cannot create it: /proc is not "
                                  "writable"));
}

TEST(EyeCliTest, SnapshotWritesOneDistinctOverviewPerCase) {
  const std::string dir = TempDir("mend_snapshots_") + "/nested";
  auto r = RunMend("snapshot --outcomes --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> cases = {
      "left-touch", "right-touch",   "double-touch",       "palm-touch",
      "in-grasp",   "outside-grasp", "slide-out-positive", "slide-out-negative"};
  std::vector<cv::Mat> overviews;
  const std::string index = ReadFile(dir + "/index.html");
  for (const std::string& name : cases) {
    const cv::Mat image = cv::imread(dir + "/" + name + "_overview.png");
    ASSERT_FALSE(image.empty()) << name;
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + name + "_left.png")) << name;
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + name + "_right.png")) << name;
    EXPECT_THAT(index, HasSubstr("src=\"" + name + "_overview.png\""));
    // the close-up shows the rock to a person: many times the overview's few rock pixels
    const cv::Mat closeup = cv::imread(dir + "/" + name + "_closeup.png");
    ASSERT_FALSE(closeup.empty()) << name;
    EXPECT_THAT(index, HasSubstr("src=\"" + name + "_closeup.png\""));
    const auto rock_pixels = [](const cv::Mat& bgr) {
      cv::Mat mask;
      cv::inRange(bgr, cv::Scalar(0, 0, 120), cv::Scalar(90, 120, 255), mask);  // the orange rock
      return cv::countNonZero(mask);
    };
    EXPECT_GT(rock_pixels(closeup), 3 * rock_pixels(image))
        << name << ": " << rock_pixels(closeup) << " rock pixels against " << rock_pixels(image);
    overviews.push_back(image);
  }
  for (size_t i = 0; i < overviews.size(); ++i) {
    for (size_t j = i + 1; j < overviews.size(); ++j) {
      EXPECT_GT(cv::norm(overviews[i], overviews[j], cv::NORM_L1), 0)
          << cases[i] << " and " << cases[j] << " look the same";
    }
  }
  std::filesystem::remove_all(std::filesystem::path(dir).parent_path());
}

}  // namespace
}  // namespace mend::tools
