// Tests for tools/campaign/falsify/falsify_shards.h: which trials a shard runs, its file read
// back and checked (FILE:LINE for a line that is not its shard's), an iteration joined in trial
// order (its tasks' time summed) only when every shard's file is there, and what removal takes.
#include "tools/campaign/falsify/falsify_shards.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "tools/campaign/falsify/falsify_lines.h"
#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

LatentSpace Space() {
  LatentSpace space;
  space.keys.push_back({"a", Distribution::Normal(0, 1), false, true});
  space.searched.push_back(0);
  return space;
}

// An iteration of 5 worlds starting at trial 7.
constexpr int kFirst = 7;
const std::vector<Latent> kBatch = {{0.1}, {0.2}, {0.3}, {0.4}, {0.5}};

json Line(const LatentSpace& space, int position) {
  return {{"trial", kFirst + position},
          {"iteration", 2},
          {"latent", LatentToJson(space, kBatch[position])},
          {"weight", 1.0},
          {"score", 0.5},
          {"objective", 0.5},
          {"counterexample", false},
          {"constraint", false},
          {"record", {{"success", true}}}};
}

class FalsifyShardsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::path(::testing::TempDir()) /
            ("falsify_shards_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void Write(int shard, int count) {
    const ShardOfIteration s{2, shard, count, kFirst, 5};
    std::vector<json> lines;
    for (int p : s.Positions()) lines.push_back(Line(space_, p));
    WriteShardFile(dir_, s, lines, 1.5);
  }
  std::string dir_;
  LatentSpace space_ = Space();
};

TEST_F(FalsifyShardsTest, AShardRunsTheTrialsOfItsResidue) {
  // trials 7..11: 7 % 3 == 1, so shard 1 has positions 0 and 3 (trials 7 and 10)
  EXPECT_EQ((ShardOfIteration{2, 1, 3, kFirst, 5}.Positions()), (std::vector<int>{0, 3}));
  EXPECT_EQ((ShardOfIteration{2, 2, 3, kFirst, 5}.Positions()), (std::vector<int>{1, 4}));
  EXPECT_EQ((ShardOfIteration{2, 0, 3, kFirst, 5}.Positions()), (std::vector<int>{2}));
  EXPECT_EQ((ShardOfIteration{2, 0, 1, kFirst, 5}.Positions()), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ((ShardOfIteration{2, 1, 3, kFirst, 5}.Path("D")), "D/shards/2/1-of-3.jsonl");
}

TEST_F(FalsifyShardsTest, JoinsInTrialOrderOnlyWhenEveryShardIsThere) {
  std::vector<int> missing;
  double tasks_s = 0;
  Write(0, 3);
  Write(2, 3);
  EXPECT_FALSE(JoinShardFiles(dir_, 2, 3, kFirst, kBatch, space_, &missing, &tasks_s));
  EXPECT_EQ(missing, (std::vector<int>{1}));
  EXPECT_EQ(tasks_s, 0);  // counted once, when the iteration is joined
  Write(1, 3);
  const auto joined = JoinShardFiles(dir_, 2, 3, kFirst, kBatch, space_, &missing, &tasks_s);
  ASSERT_TRUE(joined);
  EXPECT_TRUE(missing.empty());
  EXPECT_DOUBLE_EQ(tasks_s, 4.5);  // each task's trials_s
  std::vector<json> expected;
  for (int p = 0; p < 5; ++p) expected.push_back(Line(space_, p));
  EXPECT_EQ(LinesText(*joined), LinesText(expected));
  std::ofstream(dir_ + "/shards/2/0-of-3.jsonl.tmp-123") << "{";  // a killed task's
  std::ofstream(dir_ + "/shards/2/notes.txt") << "mine";          // the user's
  RemoveShardFiles(dir_, 2);
  EXPECT_FALSE(fs::exists(dir_ + "/shards/2/0-of-3.jsonl"));
  EXPECT_FALSE(fs::exists(dir_ + "/shards/2/0-of-3.jsonl.tmp-123"));
  EXPECT_TRUE(fs::exists(dir_ + "/shards/2/notes.txt"));
  fs::remove(dir_ + "/shards/2/notes.txt");
  RemoveShardFiles(dir_, 2);
  EXPECT_FALSE(fs::exists(dir_ + "/shards"));
}

// The message that ReadShardFile throws for the file `edit` made of shard 1/3's.
std::string Refusal(const std::string& dir, const LatentSpace& space,
                    const std::function<void(std::vector<json>*)>& edit) {
  const ShardOfIteration s{2, 1, 3, kFirst, 5};
  std::vector<json> lines = {Line(space, 0), Line(space, 3)};
  edit(&lines);
  WriteShardFile(dir, s, lines, 0);
  try {
    ReadShardFile(dir, s, kBatch, space);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no refusal)";
}

TEST_F(FalsifyShardsTest, ALineThatIsNotItsShardsIsNamedByFileAndLine) {
  const std::string path = dir_ + "/shards/2/1-of-3.jsonl";
  EXPECT_EQ(Refusal(dir_, space_, [&](std::vector<json>* l) { (*l)[1]["latent"]["a"] = 0.9; }),
            path +
                ":2: not the world this search proposes for trial 10 (another build, or a "
                "file edited by hand?)");
  EXPECT_EQ(Refusal(dir_, space_, [&](std::vector<json>* l) { (*l)[1]["trial"] = 9; }),
            path + ":2: trial 10 of iteration 2 expected");
  EXPECT_EQ(Refusal(dir_, space_, [&](std::vector<json>* l) { (*l)[0].erase("record"); }),
            path +
                ":1: not a trial of the search (it needs latent, score, objective, "
                "counterexample, constraint and record)");
  EXPECT_EQ(Refusal(dir_, space_, [&](std::vector<json>* l) { l->pop_back(); }),
            path + ": holds 1 trials, shard 1/3 of iteration 2 has 2");
  EXPECT_EQ(Refusal(dir_, space_, [&](std::vector<json>* l) { l->push_back(Line(space_, 4)); }),
            path + ":3: a trial more than the shard has");
}

}  // namespace
}  // namespace mend::campaign
