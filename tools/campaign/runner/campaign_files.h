// A campaign's directory: .mend-campaign (the marker, runner/campaign_dir.h), config.toml (the
// effective config), provenance.json, results.jsonl (one record per (trial, policy), in that
// order), timing.jsonl (the wall time of each record, kept apart so that results.jsonl is
// byte-identical whatever the machine and --jobs), shard.txt (for a shard), summary.json,
// trees/, snapshots/ and report.html. Records are appended in order and flushed to disk one by
// one, so a killed campaign loses at most the line it was writing. Records are read back one at
// a time (io/json_lines.h: JsonLineReader), so resume and merge take memory bounded by the
// number of shards and policies, not of records.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FILES_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FILES_H_

#include <cstdint>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// One work item: trial `trial` under policy `policy`.
struct WorkItem {
  int trial = 0;
  std::string policy;
};

// The items of shard `index`/`count` (trials t with t % count == index), trial by trial, each
// under every policy in order; computed, not stored (a campaign may hold 6 * 10^7 items).
class ShardPlan {
 public:
  ShardPlan(int trials, const std::vector<std::string>& policies, int index, int count);
  int size() const { return size_; }
  WorkItem At(int k) const;  // 0 <= k < size()

 private:
  std::vector<std::string> policies_;
  int index_, count_, size_;
};

// Why `record` is not a record of `config`'s campaign ("" when it is): its trial must be in
// 0..trials-1, its policy one of the config's and its seed TrialSeed(config.seed, trial).
std::string ForeignRecordReason(const nlohmann::json& record, const CampaignConfig& config);

// Prepares the claimed directory `dir` (ClaimCampaignDir) for a run of `config` as `shard` (""
// unsharded, else "I/N") by the build and model files `provenance` (Provenance()) names.
// Without `resume`: refuses a directory that already holds results, removes what an earlier
// run left (RemoveOwnOutputs) and writes config.toml and provenance.json. With `resume`:
// checks that config.toml, shard.txt and provenance.json match, that every record is item k of
// `plan` with its seed (calling `on_done` for each, in order) and only then cuts a torn last line;
// returns the number of records done. Anything refused is UsageError (exit 2) with the
// directory as it was. Runs before any simulation.
int PrepareCampaignDir(const std::string& dir, const CampaignConfig& config, const ShardPlan& plan,
                       const std::string& shard, const nlohmann::json& provenance, bool resume,
                       const std::function<void(const nlohmann::json&)>& on_done);

// Appends records and their wall times in order, each line flushed to disk.
class RecordWriter {
 public:
  explicit RecordWriter(const std::string& dir);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  void Append(const nlohmann::json& record, double wall_time_s);

 private:
  std::FILE* results_ = nullptr;
  std::FILE* timing_ = nullptr;
};

// What a merge joined.
struct MergeResult {
  std::string config_text;  // the shards' config.toml
  std::int64_t records = 0, expected = 0;
};

// Joins shard directories into the claimed directory `out`: their config.toml must agree,
// their provenance.json name this build and the model files under `data_dir`, their shard.txt
// be I/N of one N, each given once. Every record must be of the campaign (ForeignRecordReason),
// and of its shard, in the shard's order; every (trial, policy) must be there exactly once —
// or, with `allow_partial`, at most once. results.jsonl and timing.jsonl are merged in (trial,
// policy) order as an unsharded run writes them, streamed. Throws UsageError naming the
// directory, line and record at fault, with `out` as it was.
MergeResult MergeShards(const std::vector<std::string>& shards, const std::string& out,
                        const std::string& data_dir, bool allow_partial);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FILES_H_
