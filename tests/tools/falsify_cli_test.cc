// Tests for `mend falsify` (tools/cli/cmd_falsify.cc, tools/campaign/falsify/), through the
// binary: the files a search writes, replays that give each mode's representative record
// exactly, the same bytes for any --jobs, --compare, and bad input. Kill and resume:
// falsify_kill_resume_test.sh.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

using nlohmann::json;
using testing::FreshTempDir;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunMend;

const std::string kStandard = std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns/standard.toml";

std::vector<json> Lines(const std::string& path) {
  std::vector<json> lines;
  std::istringstream in(ReadFile(path));
  for (std::string line; std::getline(in, line);) lines.push_back(json::parse(line));
  return lines;
}

// A small ce search of the standard config: 40 trials in two iterations.
std::string SmallSearch(const std::string& out, const std::string& extra = "") {
  return "falsify --config '" + kStandard +
         "' --method ce --budget 40 --ce-samples 20 --seed 3 --out '" + out + "' " + extra;
}

TEST(FalsifyCli, WritesItsFilesAndEachModesReplayGivesItsRecordExactly) {
  const std::string out = FreshTempDir("falsify_files") + "/f";
  const auto run = RunMend(SmallSearch(out, "--jobs 2"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("falsify: 40/40 trials"));
  EXPECT_THAT(run.output, HasSubstr("P(counterexample) under the nominal distribution: "));
  const std::vector<json> lines = Lines(out + "/falsify.jsonl");
  ASSERT_EQ(lines.size(), 40u);
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i]["trial"], i);
    EXPECT_EQ(lines[i]["iteration"], i / 20);
    for (const char* key : {"latent", "weight", "score", "objective", "counterexample", "record"}) {
      EXPECT_TRUE(lines[i].contains(key)) << key;
    }
    EXPECT_EQ(lines[i]["record"]["trial"], i);
    EXPECT_EQ(lines[i]["score"].get<double>() < 0, !lines[i]["record"]["success"].get<bool>());
    if (i < 20) EXPECT_EQ(lines[i]["weight"], 1.0);  // the first iteration is the nominal
  }
  EXPECT_EQ(Lines(out + "/iterations.jsonl").size(), 2u);
  const json modes = json::parse(ReadFile(out + "/modes.json"));
  EXPECT_EQ(modes["trials"], 40);
  EXPECT_EQ(modes["method"], "ce");
  int counterexamples = 0;
  for (const json& line : lines) counterexamples += line["counterexample"].get<bool>();
  EXPECT_EQ(modes["counterexamples"], counterexamples);
  ASSERT_GT(counterexamples, 0) << "the standard config fails in a fifth of its worlds";
  ASSERT_FALSE(modes["modes"].empty());
  int in_modes = 0;
  for (const json& mode : modes["modes"]) {
    in_modes += mode["size"].get<int>();
    const json& rep = mode["representative"];
    EXPECT_EQ(rep["replay_matches"], true) << mode["id"];
    EXPECT_THAT(rep["replay"].get<std::string>(), HasSubstr("mend falsify --out " + out));
    EXPECT_TRUE(
        std::filesystem::exists(out + "/modes/" + mode["id"].get<std::string>() + "-overview.png"))
        << mode["id"];
  }
  EXPECT_EQ(in_modes, counterexamples);  // every counterexample is in one mode
  const std::string html = ReadFile(out + "/report.html");
  EXPECT_THAT(html, HasSubstr("<section id=\"modes\">"));
  EXPECT_THAT(html, HasSubstr("data-chart=\"falsify_progress\""));
  EXPECT_THAT(html, HasSubstr("plain MC"));
  // the first mode's replay command, run: the record falsify.jsonl holds, byte for byte
  const int trial = modes["modes"][0]["representative"]["trial"];
  const auto replay = RunMend("falsify --out '" + out + "' --replay " + std::to_string(trial));
  EXPECT_EQ(replay.exit_code, 3) << replay.output;  // a counterexample: the task failed
  EXPECT_THAT(replay.output, HasSubstr(lines[trial]["record"].dump() + "\n"));
  EXPECT_THAT(replay.output, HasSubstr("the replay equals trial " + std::to_string(trial)));
}

TEST(FalsifyCli, TheSameBytesForOneTwoAndEightWorkers) {
  const std::string dir = FreshTempDir("falsify_jobs");
  std::map<std::string, std::string> first;
  for (const char* jobs : {"1", "2", "8"}) {
    const std::string out = dir + "/j" + jobs;
    const auto run = RunMend("falsify --config '" + kStandard +
                             "' --method ams --budget 50 --particles 20 --seed 6 --no-pictures "
                             "--jobs " +
                             jobs + " --out '" + out + "'");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (const char* file : {"falsify.jsonl", "iterations.jsonl", "modes.json"}) {
      std::string bytes = ReadFile(out + "/" + file);
      // modes.json names its directory in the replay commands
      for (size_t at; (at = bytes.find(out)) != std::string::npos;)
        bytes.replace(at, out.size(), "DIR");
      EXPECT_FALSE(bytes.empty()) << file;
      if (first.count(file)) {
        EXPECT_EQ(bytes, first[file]) << file << " with --jobs " << jobs;
      } else {
        first[file] = bytes;
      }
    }
  }
  EXPECT_EQ(Lines(dir + "/j1/falsify.jsonl").size(), 50u);
  EXPECT_FALSE(json::parse(ReadFile(dir + "/j1/modes.json"))["modes"].empty());
}

TEST(FalsifyCli, CompareReplaysEveryTrialUnderTheSecondPolicyPaired) {
  const std::string out = FreshTempDir("falsify_compare") + "/f";
  const auto run = RunMend(SmallSearch(out, "--jobs 2 --no-pictures --compare retry"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<json> lines = Lines(out + "/falsify.jsonl");
  const std::vector<json> compare = Lines(out + "/compare.jsonl");
  ASSERT_EQ(compare.size(), lines.size());
  int only_mend = 0, only_retry = 0, both = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(compare[i]["record"]["policy"], "retry");
    EXPECT_EQ(compare[i]["record"]["world"], lines[i]["record"]["world"]) << i;  // paired
    const bool mend = lines[i]["counterexample"], retry_fails = compare[i]["score"] < 0;
    const bool retry = compare[i]["counterexample"];
    const bool mend_failed = lines[i]["score"] < 0;
    only_mend += mend && !retry_fails;
    only_retry += retry && !mend_failed;
    both += mend && retry;
  }
  const json modes = json::parse(ReadFile(out + "/modes.json"));
  ASSERT_TRUE(modes.contains("compare"));
  EXPECT_EQ(modes["compare"]["only_mend_fails"], only_mend);
  EXPECT_EQ(modes["compare"]["only_retry_fails"], only_retry);
  EXPECT_EQ(modes["compare"]["both_fail"], both);
  int succeeds = 0;
  for (const json& mode : modes["modes"]) succeeds += mode["compare"]["succeeds"].get<int>();
  EXPECT_EQ(succeeds, only_mend);
  EXPECT_GT(only_retry, 0) << "retry fails where mend recovers on the standard worlds";
}

TEST(FalsifyCli, BadInputIsRefusedWithWhatToDo) {
  const std::string dir = FreshTempDir("falsify_bad");
  const std::string out = dir + "/f";
  const std::string search = "falsify --config '" + kStandard +
                             "' --method mc --budget 20 --seed 3 --no-pictures --out '" + out + "'";
  ASSERT_EQ(RunMend(search).exit_code, 0);
  auto r = RunMend(search);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("already holds a search; use --resume"));
  r = RunMend("falsify --resume --budget 30 --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output,
              HasSubstr("with its own settings (falsify.json, config.toml): drop --budget"));
  r = RunMend("falsify --out '" + out + "' --replay 20");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--replay 20: the search has 20 trials (0..19)"));
  // a hand-edited falsify.jsonl: the file and line, not a crash
  const std::string text = ReadFile(out + "/falsify.jsonl");
  const size_t second = text.find('\n') + 1;
  {
    std::ofstream edited(out + "/falsify.jsonl", std::ios::trunc);
    edited << text.substr(0, second) << "{\"trial\": 1, \"iteration\": 0}\n";
  }
  r = RunMend("falsify --resume --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("falsify.jsonl:2: not a trial of the search"));
  {
    std::ofstream edited(out + "/falsify.jsonl", std::ios::trunc);
    edited << text.substr(0, second) << "{\"trial\": \"1\", \"iteration\": 0}\n";
  }
  r = RunMend("falsify --resume --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("falsify.jsonl:2: not the search's line (trial 1 expected)"));
  r = RunMend("falsify --resume --out '" + dir + "/empty'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = RunMend("falsify --method cem --out '" + dir + "/m'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--method"));
  r = RunMend("falsify --compare mend --out '" + dir + "/c'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--compare mend: the search's own policy"));
  r = RunMend("falsify --policy mnd --out '" + dir + "/p'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("did you mean"));
  r = RunMend("falsify --config '" + std::string(MEND_TEST_DATA_DIR) +
              "/bench/campaigns/sweep-calibration.toml' --out '" + dir + "/s'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("[sweep] gives trial k a listed value"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/s/falsify.jsonl"));
}

}  // namespace
}  // namespace mend::tools
