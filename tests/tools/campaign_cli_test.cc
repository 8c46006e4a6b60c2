// Tests for tools/cli/cmd_campaign.cc and the campaign it runs (tools/campaign/): the smoke
// campaign's records and summary, pairing of the policies up to the first failure, replay of a
// record with `mend run --config --trial`, determinism across --jobs (more workers than cores
// too), shard + merge, kill + resume, SIGINT, and the errors for bad configs and directories.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using testing::RunMend;

const std::string kSmoke = std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns/smoke.toml";
const std::vector<std::string> kPolicies = {"none", "retry", "replan", "fra", "moa", "mend"};

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A fresh temporary path of this process (CTest runs each test case in a process of its own,
// two at a time).
fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mend_campaign_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

// The smoke campaign, run once for the suite: 30 trials, every policy, two workers.
class SmokeCampaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(TempDir("smoke"));
    result_ = new testing::CliResult(
        RunMend("campaign --config " + kSmoke + " --jobs 2 --out " + dir_->string()));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete result_;
  }
  static std::vector<json> Records() {
    std::vector<json> records;
    for (const std::string& line : Lines(Read(*dir_ / "results.jsonl"))) {
      records.push_back(json::parse(line));
    }
    return records;
  }
  static fs::path* dir_;
  static testing::CliResult* result_;
};
fs::path* SmokeCampaign::dir_ = nullptr;
testing::CliResult* SmokeCampaign::result_ = nullptr;

TEST_F(SmokeCampaign, WritesOneRecordPerTrialAndPolicyInOrder) {
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  const std::vector<json> records = Records();
  ASSERT_EQ(records.size(), 30u * kPolicies.size());
  for (size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i]["trial"], i / kPolicies.size());
    EXPECT_EQ(records[i]["policy"], kPolicies[i % kPolicies.size()]);
    for (const char* key :
         {"seed", "world", "status", "success", "believed_success", "false_success", "actions",
          "info_actions", "vision_calls", "sim_time_s", "failures"}) {
      EXPECT_TRUE(records[i].contains(key)) << key << " missing in record " << i;
    }
    EXPECT_EQ(records[i]["false_success"],
              records[i]["believed_success"].get<bool>() && !records[i]["success"].get<bool>());
    for (const json& f : records[i]["failures"]) {
      for (const char* key : {"node", "action", "trigger", "explanation", "true_causes",
                              "diagnosis_correct", "identified_outcome", "true_outcome"}) {
        EXPECT_TRUE(f.contains(key)) << key << " missing in a failure of record " << i;
      }
    }
  }
  EXPECT_THAT(result_->output, HasSubstr("report: " + dir_->string() + "/report.html"));
  EXPECT_THAT(result_->output, HasSubstr("mend_vs_none"));
}

TEST_F(SmokeCampaign, SummaryHasEveryPolicyAndPair) {
  // the campaign's own words when it did not finish (a fresh root once gave no summary.json)
  ASSERT_EQ(result_->exit_code, 0) << result_->output;
  const json summary = json::parse(Read(*dir_ / "summary.json"));
  EXPECT_EQ(summary["trials"], 30);
  EXPECT_EQ(summary["records"], 180);
  for (const std::string& p : kPolicies) {
    const json& s = summary["per_policy"][p];
    for (const char* key : {"success_rate", "success_ci", "human_aid_rate", "false_success_rate",
                            "diagnosis_accuracy", "moa_accuracy", "mean_actions",
                            "mean_vision_calls", "mean_sim_time_s"}) {
      EXPECT_TRUE(s.contains(key)) << p << "." << key;
    }
    EXPECT_EQ(s["trials"], 30);
    const double lo = s["success_ci"][0], hi = s["success_ci"][1], rate = s["success_rate"];
    EXPECT_LE(lo, rate);
    EXPECT_GE(hi, rate);
  }
  for (const char* pair : {"mend_vs_none", "mend_vs_retry", "mend_vs_replan", "fra_vs_none"}) {
    ASSERT_TRUE(summary["paired"].contains(pair)) << pair;
    const json& d = summary["paired"][pair];
    EXPECT_NEAR(d["difference"].get<double>(),
                (d["a_only"].get<double>() - d["b_only"].get<double>()) / 30, 1e-12);
    EXPECT_GE(d["mcnemar_p"].get<double>(), 0);
    EXPECT_LE(d["mcnemar_p"].get<double>(), 1);
  }
  EXPECT_TRUE(summary["moa_confusion"].contains("counts"));
}

TEST_F(SmokeCampaign, PoliciesArePairedUpToTheFirstFailure) {
  const std::vector<json> records = Records();
  int failed_trials = 0;
  for (size_t t = 0; t < 30; ++t) {
    const json& first = records[t * kPolicies.size()];
    EXPECT_EQ(first["world"].dump(), records[t * kPolicies.size() + 5]["world"].dump());
    for (size_t p = 1; p < kPolicies.size(); ++p) {
      const json& other = records[t * kPolicies.size() + p];
      ASSERT_EQ(first["failures"].empty(), other["failures"].empty())
          << "trial " << t << " under " << kPolicies[p];
      if (first["failures"].empty()) continue;
      for (const char* key : {"node", "action", "trigger", "true_outcome", "true_causes"}) {
        EXPECT_EQ(first["failures"][0][key], other["failures"][0][key])
            << "trial " << t << ", " << kPolicies[p] << ", " << key;
      }
    }
    failed_trials += !first["failures"].empty();
  }
  EXPECT_GE(failed_trials, 10) << "the smoke campaign should meet failures";
}

TEST_F(SmokeCampaign, RunWithConfigAndTrialReplaysTheRecord) {
  const std::vector<json> records = Records();
  int replayed = 0;
  for (const json& record : records) {
    // a trial with a failure under an analysing policy and one under replan
    if (record["failures"].empty()) continue;
    if (record["policy"] != "mend" && record["policy"] != "replan") continue;
    const fs::path out = TempDir("replay.json");
    const testing::CliResult run =
        RunMend("run --config " + kSmoke + " --trial " + record["trial"].dump() + " --policy " +
                record["policy"].get<std::string>() + " --json " + out.string());
    EXPECT_THAT(run.output, HasSubstr("wrote " + out.string()));
    EXPECT_EQ(Read(out), record.dump() + "\n");
    if (++replayed == 2) break;
  }
  EXPECT_EQ(replayed, 2);
}

TEST_F(SmokeCampaign, RecordsDoNotDependOnJobsOrTrialCount) {
  // trial k draws the same world whatever the number of trials: the first 6 trials of the
  // smoke campaign, with 1 worker and with 5 (more than this machine's cores)
  const std::vector<std::string> smoke = Lines(Read(*dir_ / "results.jsonl"));
  const std::string expected = [&] {
    std::string text;
    for (size_t i = 0; i < 36; ++i) text += smoke[i] + "\n";
    return text;
  }();
  for (int jobs : {1, 5}) {
    const fs::path dir = TempDir("jobs" + std::to_string(jobs));
    const testing::CliResult run =
        RunMend("campaign --config " + kSmoke + " --trials 6 --jobs " + std::to_string(jobs) +
                " --no-pictures --out " + dir.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(Read(dir / "results.jsonl"), expected) << "--jobs " << jobs;
  }
}

TEST_F(SmokeCampaign, ReportHasEveryChartAndSnapshots) {
  const std::string html = Read(*dir_ / "report.html");
  for (const char* chart :
       {"success", "paired", "human_aid", "vision_calls", "confusion", "outcomes"}) {
    EXPECT_THAT(html, HasSubstr("data-chart=\"" + std::string(chart) + "\"")) << chart;
  }
  EXPECT_THAT(html, HasSubstr("data:image/png;base64,"));
  EXPECT_TRUE(fs::exists(*dir_ / "snapshots" / "index.json"));
  EXPECT_FALSE(fs::is_empty(*dir_ / "trees"));
}

// A 6-trial campaign of smoke.toml without pictures, into `dir`, with extra flags.
testing::CliResult SixTrials(const fs::path& dir, const std::string& flags = "") {
  return RunMend("campaign --config " + kSmoke + " --trials 6 --jobs 2 --no-pictures --out " +
                 dir.string() + " " + flags);
}

TEST(CampaignShardTest, MergedShardsEqualTheUnshardedRun) {
  const fs::path whole = TempDir("whole"), s0 = TempDir("s0"), s1 = TempDir("s1"),
                 merged = TempDir("merged");
  ASSERT_EQ(SixTrials(whole).exit_code, 0);
  ASSERT_EQ(SixTrials(s0, "--shard 0/2").exit_code, 0);
  ASSERT_EQ(SixTrials(s1, "--shard 1/2").exit_code, 0);
  EXPECT_EQ(Lines(Read(s0 / "results.jsonl")).size(), 18u);
  const testing::CliResult merge = RunMend("campaign --no-pictures --merge " + s0.string() + " " +
                                           s1.string() + " --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_EQ(Read(merged / "results.jsonl"), Read(whole / "results.jsonl"));
  EXPECT_EQ(Read(merged / "summary.json"), Read(whole / "summary.json"));
  EXPECT_EQ(Read(merged / "config.toml"), Read(whole / "config.toml"));
}

// Starts a 6-trial campaign in the background; returns the pid of mend itself (a subshell
// waits for it and writes its exit status to LOG.rc). No pkill: a fresh Debian has no procps.
int StartInBackground(const fs::path& dir, const fs::path& log) {
  const fs::path pid = dir.string() + ".pid";
  const std::string command = "('" MEND_BINARY "' campaign --config " + kSmoke +
                              " --trials 6 --jobs 2 --no-pictures --out " + dir.string() + " > " +
                              log.string() + " 2>&1 & echo $! > " + pid.string() + ".tmp; mv " +
                              pid.string() + ".tmp " + pid.string() + "; wait $!; echo $? > " +
                              log.string() + ".rc) &";
  EXPECT_EQ(std::system(command.c_str()), 0);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(pid) && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::stoi(Read(pid));
}

// Waits until `dir`/results.jsonl holds at least `lines` lines (or 120 s pass).
void WaitForLines(const fs::path& dir, size_t lines) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < end) {
    if (fs::exists(dir / "results.jsonl") && Lines(Read(dir / "results.jsonl")).size() >= lines) {
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

TEST(CampaignResumeTest, KilledAndResumedEqualsUninterrupted) {
  const fs::path whole = TempDir("uninterrupted"), killed = TempDir("killed");
  ASSERT_EQ(SixTrials(whole).exit_code, 0);
  const int pid = StartInBackground(killed, killed.string() + ".log");
  WaitForLines(killed, 7);
  kill(pid, SIGKILL);
  // the subshell writes mend's exit status once it is gone
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(killed.string() + ".log.rc") && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const size_t before = Lines(Read(killed / "results.jsonl")).size();
  EXPECT_LT(before, 36u) << "the campaign finished before it could be killed";
  // a kill in the middle of a line leaves it torn
  std::ofstream(killed / "results.jsonl", std::ios::app) << "{\"trial\": 3, \"pol";
  const testing::CliResult resumed = SixTrials(killed, "--resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(Read(killed / "results.jsonl"), Read(whole / "results.jsonl"));
  EXPECT_EQ(Read(killed / "summary.json"), Read(whole / "summary.json"));
}

TEST(CampaignResumeTest, SigintFinishesRunningTrialsAndExits130) {
  const fs::path dir = TempDir("sigint"), whole = TempDir("sigint_whole");
  const fs::path log = dir.string() + ".log";
  const int pid = StartInBackground(dir, log);
  WaitForLines(dir, 3);
  kill(pid, SIGINT);
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(log.string() + ".rc") && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(Read(log.string() + ".rc"), "130\n") << Read(log);
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_THAT(Read(log), HasSubstr("interrupted"));
  const std::string partial = Read(dir / "results.jsonl");
  EXPECT_EQ(partial.back(), '\n');
  ASSERT_EQ(SixTrials(dir, "--resume").exit_code, 0);
  ASSERT_EQ(SixTrials(whole).exit_code, 0);
  EXPECT_EQ(Read(dir / "results.jsonl"), Read(whole / "results.jsonl"));
}

TEST(CampaignResumeTest, ResumeWithAnotherConfigIsRefused) {
  const fs::path dir = TempDir("other");
  ASSERT_EQ(RunMend("campaign --config " + kSmoke +
                    " --trials 2 --policy none --no-pictures "
                    "--out " +
                    dir.string())
                .exit_code,
            0);
  const std::string before = Read(dir / "results.jsonl");
  const testing::CliResult other = RunMend("campaign --config " + kSmoke +
                                           " --trials 2 --policy none --seed 8 --resume "
                                           "--no-pictures --out " +
                                           dir.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("is another campaign's config"));
  EXPECT_EQ(Read(dir / "results.jsonl"), before);
  const testing::CliResult again =
      RunMend("campaign --config " + kSmoke + " --trials 2 --policy none --no-pictures --out " +
              dir.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.output, HasSubstr("already holds a campaign's results; use --resume"));
}

TEST(CampaignResumeTest, ResumeOfAnotherBuildsDirectoryIsRefused) {
  const fs::path dir = TempDir("provenance");
  ASSERT_EQ(RunMend("campaign --config " + kSmoke +
                    " --trials 2 --policy none --no-pictures --out " + dir.string())
                .exit_code,
            0);
  const json provenance = json::parse(Read(dir / "provenance.json"));
  EXPECT_EQ(json::parse(Read(dir / "summary.json"))["provenance"], provenance);
  // the directory of a build whose knowledge base differed
  json other = provenance;
  other["knowledge"] = "0123456789abcdef";
  std::ofstream(dir / "provenance.json") << other.dump(2) << "\n";
  const std::string before = Read(dir / "results.jsonl");
  const testing::CliResult resumed =
      RunMend("campaign --config " + kSmoke + " --trials 2 --policy none --no-pictures --resume " +
              "--out " + dir.string());
  EXPECT_EQ(resumed.exit_code, 2);
  EXPECT_THAT(resumed.output, HasSubstr("provenance.json: made by another build or model "
                                        "(knowledge: \"0123456789abcdef\" there"));
  EXPECT_EQ(Read(dir / "results.jsonl"), before);
  fs::remove(dir / "provenance.json");
  EXPECT_THAT(RunMend("campaign --config " + kSmoke +
                      " --trials 2 --policy none --no-pictures --resume --out " + dir.string())
                  .output,
              HasSubstr("has no readable provenance.json"));
}

TEST(CampaignConfigErrorTest, NamesFileLineAndKeyAndWritesNothing) {
  const fs::path dir = TempDir("bad_config");
  const fs::path config = TempDir("bad.toml");
  std::ofstream(config) << "[campaign]\ntrials = 3\n[rock]\nhalf_xx = 0.03\nmass = -1\n";
  const testing::CliResult run =
      RunMend("campaign --config " + config.string() + " --out " + dir.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.output, HasSubstr(config.string() + ":4: error: rock.half_xx: unknown key; "
                                                      "did you mean 'half_x'?"));
  EXPECT_THAT(run.output, HasSubstr(config.string() + ":5: error: rock.mass:"));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CampaignConfigErrorTest, BadFlagsAreRefusedBeforeAnyTrial) {
  const fs::path dir = TempDir("bad_flags");
  EXPECT_THAT(
      RunMend("campaign --config " + kSmoke + " --policy none,best --out " + dir.string()).output,
      HasSubstr("unknown policy 'best'"));
  EXPECT_THAT(RunMend("campaign --config " + kSmoke + " --shard 2/2 --out " + dir.string()).output,
              HasSubstr("--shard 2/2: expected I/N with 0 <= I < N"));
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace mend::tools
