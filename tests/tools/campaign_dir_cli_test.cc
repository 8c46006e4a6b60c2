// Tests that nothing corrupts a campaign directory (tools/campaign/runner/campaign_dir.h,
// campaign_files.h): one writer at a time, a user's files never deleted, merges and resumes
// that check every record they join, and --allow-partial. The cases that run no simulation are
// in tests/bad_inputs/cases.txt; these run small smoke campaigns (4 trials, none and mend).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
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
using ::testing::Not;
using testing::RunMend;

const std::string kSmoke = std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns/smoke.toml";

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mend_dir_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

// A smoke campaign of `trials` trials under none and mend, without pictures, into `dir`.
std::string Campaign(const fs::path& dir, int trials = 4, const std::string& flags = "") {
  return "campaign --config " + kSmoke + " --trials " + std::to_string(trials) +
         " --policy none,mend --jobs 2 --no-pictures --out " + dir.string() + " " + flags;
}

// Every file under `dir` with its bytes, for "nothing changed".
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    files[entry.path().string()] = entry.is_regular_file() ? Read(entry.path()) : "<dir>";
  }
  return files;
}

// Shards 0/2 and 1/2 of the 4-trial campaign, run once for the suite.
class MergeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(TempDir("merge"));
    for (int i = 0; i < 2; ++i) {
      const testing::CliResult r =
          RunMend(Campaign(Shard(i), 4, "--shard " + std::to_string(i) + "/2"));
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  static fs::path Shard(int i) { return *root_ / ("s" + std::to_string(i)); }
  // A copy of shard `i` named `name`, its results.jsonl given by `edit` of its lines.
  static fs::path EditedShard(int i, const std::string& name,
                              const std::function<void(std::vector<std::string>*)>& edit) {
    const fs::path copy = *root_ / name;
    fs::remove_all(copy);
    fs::copy(Shard(i), copy, fs::copy_options::recursive);
    std::vector<std::string> lines = Lines(Read(copy / "results.jsonl"));
    edit(&lines);
    Write(copy / "results.jsonl", Join(lines));
    return copy;
  }
  static testing::CliResult Merge(const std::vector<fs::path>& shards, const fs::path& out,
                                  const std::string& flags = "") {
    std::string args = "campaign --no-pictures " + flags + " --merge";
    for (const fs::path& s : shards) args += " " + s.string();
    return RunMend(args + " --out " + out.string());
  }
  // Expects a refused merge: exit 2, one line naming `message`, and no --out left behind.
  static void ExpectRefused(const std::vector<fs::path>& shards, const std::string& message) {
    const fs::path out = *root_ / "refused";
    fs::remove_all(out);
    const testing::CliResult r = Merge(shards, out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr(message));
    EXPECT_EQ(Lines(r.output).size(), 1u) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a refused merge created --out";
  }
  static fs::path* root_;

 public:
  static void EveryShardOnceMerges();
  static void ShardCutShortIsRefusedUnlessPartialIsAllowed();
  static void MissingShardIsRefused();
  static void ShardsOfDifferentCountsAreRefused();
  static void RecordOfAnotherTrialIsRefused();
  static void RecordOfAPolicyTheConfigLacksIsRefused();
  static void RecordOfAnotherSeedIsRefused();
  static void DuplicateRecordIsRefused();
  static void TheSameShardTwiceIsRefused();
  static void MergeIntoAShardIsRefused();
};
fs::path* MergeTest::root_ = nullptr;

void MergeTest::EveryShardOnceMerges() {
  const fs::path out = *root_ / "whole";
  const testing::CliResult r = Merge({Shard(1), Shard(0)}, out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Lines(Read(out / "results.jsonl")).size(), 8u);
  EXPECT_FALSE(json::parse(Read(out / "summary.json")).contains("incomplete"));
  EXPECT_THAT(r.output, Not(HasSubstr("INCOMPLETE")));
}

void MergeTest::ShardCutShortIsRefusedUnlessPartialIsAllowed() {
  const fs::path cut = EditedShard(0, "cut", [](auto* lines) { lines->resize(2); });
  ExpectRefused({cut, Shard(1)},
                "cut/results.jsonl holds 2 of the shard's 4 records (trial 2 "
                "under none is missing): resume the shard, or merge it with "
                "--allow-partial");
  const fs::path out = *root_ / "partial";
  fs::remove_all(out);
  const testing::CliResult r = Merge({cut, Shard(1)}, out, "--allow-partial");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("INCOMPLETE: 6 of 8 records"));
  const json summary = json::parse(Read(out / "summary.json"));
  EXPECT_EQ(summary["incomplete"], json({{"records", 6}, {"expected", 8}}));
  EXPECT_EQ(summary["records"], 6);
}

void MergeTest::MissingShardIsRefused() {
  ExpectRefused({Shard(1)},
                "--merge: shard 0/2 is missing (give every shard, or "
                "--allow-partial)");
}

void MergeTest::ShardsOfDifferentCountsAreRefused() {
  const fs::path quarter = *root_ / "quarter";
  fs::remove_all(quarter);
  ASSERT_EQ(RunMend(Campaign(quarter, 4, "--shard 1/4")).exit_code, 0);
  ExpectRefused({Shard(0), quarter}, "quarter is shard 1/4 but");
}

void MergeTest::RecordOfAnotherTrialIsRefused() {
  const fs::path bad = EditedShard(1, "trial999", [](auto* lines) {
    json r = json::parse(lines->back());
    r["trial"] = 999;
    lines->back() = r.dump();
  });
  ExpectRefused({Shard(0), bad},
                "trial999/results.jsonl:4: trial 999 is not one of the "
                "campaign's (0..3)");
}

void MergeTest::RecordOfAPolicyTheConfigLacksIsRefused() {
  const fs::path bad = EditedShard(0, "retry", [](auto* lines) {
    json r = json::parse(lines->front());
    r["policy"] = "retry";
    lines->front() = r.dump();
  });
  ExpectRefused({bad, Shard(1)},
                "retry/results.jsonl:1: policy 'retry' is not one of the "
                "config's (none, mend)");
}

void MergeTest::RecordOfAnotherSeedIsRefused() {
  const fs::path bad = EditedShard(0, "seed", [](auto* lines) {
    json r = json::parse((*lines)[2]);
    r["seed"] = r["seed"].get<uint64_t>() + 1;
    (*lines)[2] = r.dump();
  });
  ExpectRefused({bad, Shard(1)}, "seed/results.jsonl:3: trial 2 has seed");
}

void MergeTest::DuplicateRecordIsRefused() {
  const fs::path bad = EditedShard(0, "twice", [](auto* lines) { (*lines)[1] = (*lines)[0]; });
  ExpectRefused({bad, Shard(1)}, "twice/results.jsonl:2: trial 0 under none comes twice");
}

void MergeTest::TheSameShardTwiceIsRefused() {
  ExpectRefused({Shard(0), Shard(0), Shard(1)}, "are both shard 0/2");
}

void MergeTest::MergeIntoAShardIsRefused() {
  const auto before = Snapshot(Shard(0));
  const testing::CliResult r = Merge({Shard(0), Shard(1)}, Shard(0));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("is --out itself"));
  EXPECT_EQ(Snapshot(Shard(0)), before);
}

// One process for every case (CTest runs each test case in a process of its own, and the shards
// are run once per process).
TEST_F(MergeTest, ChecksCoverageMembershipAndOrder) {
  {
    SCOPED_TRACE("EveryShardOnceMerges");
    EveryShardOnceMerges();
  }
  {
    SCOPED_TRACE("ShardCutShortIsRefusedUnlessPartialIsAllowed");
    ShardCutShortIsRefusedUnlessPartialIsAllowed();
  }
  {
    SCOPED_TRACE("MissingShardIsRefused");
    MissingShardIsRefused();
  }
  {
    SCOPED_TRACE("ShardsOfDifferentCountsAreRefused");
    ShardsOfDifferentCountsAreRefused();
  }
  {
    SCOPED_TRACE("RecordOfAnotherTrialIsRefused");
    RecordOfAnotherTrialIsRefused();
  }
  {
    SCOPED_TRACE("RecordOfAPolicyTheConfigLacksIsRefused");
    RecordOfAPolicyTheConfigLacksIsRefused();
  }
  {
    SCOPED_TRACE("RecordOfAnotherSeedIsRefused");
    RecordOfAnotherSeedIsRefused();
  }
  {
    SCOPED_TRACE("DuplicateRecordIsRefused");
    DuplicateRecordIsRefused();
  }
  {
    SCOPED_TRACE("TheSameShardTwiceIsRefused");
    TheSameShardTwiceIsRefused();
  }
  {
    SCOPED_TRACE("MergeIntoAShardIsRefused");
    MergeIntoAShardIsRefused();
  }
}

TEST(CampaignDirTest, SecondWriterIsRefusedNamingTheFirstsPid) {
  const fs::path dir = TempDir("two_writers"), log = TempDir("two_writers.log");
  // 30 trials on one worker: long enough to be caught writing; stopped by SIGINT below
  const std::string first = "campaign --config " + kSmoke +
                            " --trials 30 --policy none,mend --jobs 1 --no-pictures --out " +
                            dir.string();
  const std::string command = "('" MEND_BINARY "' " + first + " > " + log.string() +
                              " 2>&1 & echo $! > " + log.string() + ".pid; wait $!; echo $? > " +
                              log.string() + ".rc) &";
  ASSERT_EQ(std::system(command.c_str()), 0);
  // the first writer holds the directory once it wrote its first record
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (std::chrono::steady_clock::now() < end &&
         !(fs::exists(dir / "results.jsonl") && !Read(dir / "results.jsonl").empty())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::string pid = Lines(Read(log.string() + ".pid")).at(0);
  const std::string config = Read(dir / "config.toml");
  for (const char* flags : {"", "--resume", "--seed 8"}) {
    const testing::CliResult second = RunMend(first + " " + flags);
    EXPECT_EQ(second.exit_code, 2) << second.output;
    EXPECT_THAT(second.output, HasSubstr("--out " + dir.string() + ": another mend (pid " + pid +
                                         ") is writing this campaign"));
  }
  const testing::CliResult report = RunMend("report " + dir.string());
  EXPECT_EQ(report.exit_code, 2) << report.output;
  EXPECT_THAT(report.output, HasSubstr("another mend (pid " + pid + ")"));
  kill(std::stoi(pid), SIGINT);
  while (std::chrono::steady_clock::now() < end && !fs::exists(log.string() + ".rc")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_EQ(Read(log.string() + ".rc"), "130\n") << Read(log);
  // the first run's config, records and summary are its own
  EXPECT_EQ(Read(dir / "config.toml"), config);
  const json summary = json::parse(Read(dir / "summary.json"));
  EXPECT_EQ(summary["seed"], 7);
  EXPECT_EQ(summary["records"], Lines(Read(dir / "results.jsonl")).size());
  EXPECT_EQ(summary["incomplete"]["expected"], 60);
  EXPECT_FALSE(fs::exists(dir / ".mend-lock")) << "the holder's pid file outlived it";
  // once it is gone, the directory takes the next writer
  EXPECT_EQ(RunMend("report " + dir.string()).exit_code, 0);
}

TEST(CampaignDirTest, UsersFilesInACampaignDirectoryAreNeverDeleted) {
  const fs::path dir = TempDir("user_files");
  const std::string run =
      "campaign --config " + kSmoke + " --trials 4 --policy none,mend --out " + dir.string();
  ASSERT_EQ(RunMend(run).exit_code, 0);
  ASSERT_FALSE(fs::is_empty(dir / "trees"));
  Write(dir / "trees/notes.txt", "mine");
  Write(dir / "snapshots/mine/a.png", "mine too");
  // a resume of the finished campaign writes its pictures again
  const testing::CliResult resumed = RunMend(run + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(Read(dir / "trees/notes.txt"), "mine");
  EXPECT_EQ(Read(dir / "snapshots/mine/a.png"), "mine too");
  EXPECT_TRUE(fs::exists(dir / "snapshots/index.json"));
}

TEST(CampaignDirTest, ResumeRefusesARecordOfAnotherSeedAndChangesNothing) {
  const fs::path dir = TempDir("foreign_seed");
  ASSERT_EQ(RunMend(Campaign(dir, 3)).exit_code, 0);
  std::vector<std::string> lines = Lines(Read(dir / "results.jsonl"));
  json r = json::parse(lines[2]);
  r["seed"] = 12345;
  lines[2] = r.dump();
  lines.resize(4);
  // a torn last line too: a refused resume must not cut it
  Write(dir / "results.jsonl", Join(lines) + "{\"trial\": 2, \"pol");
  const auto before = Snapshot(dir);
  const testing::CliResult resumed = RunMend(Campaign(dir, 3, "--resume"));
  EXPECT_EQ(resumed.exit_code, 2) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("results.jsonl:3: trial 1 has seed 12345, not "));
  EXPECT_THAT(resumed.output, HasSubstr("a record of another campaign"));
  EXPECT_EQ(Snapshot(dir), before);
}

TEST(CampaignDirTest, LeadingZerosAreDecimal) {
  const fs::path dir = TempDir("decimal");
  // trial 9 of 10 only: --trials 010 is ten trials, --seed 010 seed ten, --seed 09 nine
  const testing::CliResult r = RunMend("campaign --config " + kSmoke +
                                       " --trials 010 --shard 9/10 --seed 010 --policy none "
                                       "--no-pictures --out " +
                                       dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string config = Read(dir / "config.toml");
  EXPECT_THAT(config, HasSubstr("trials = 10\n"));
  EXPECT_THAT(config, HasSubstr("seed = 10\n"));
  const fs::path nine = TempDir("decimal9");
  const testing::CliResult r9 = RunMend("campaign --config " + kSmoke +
                                        " --trials 010 --shard 9/10 --seed 09 --policy none "
                                        "--no-pictures --out " +
                                        nine.string());
  ASSERT_EQ(r9.exit_code, 0) << r9.output;
  EXPECT_THAT(Read(nine / "config.toml"), HasSubstr("seed = 9\n"));
}

}  // namespace
}  // namespace mend::tools
