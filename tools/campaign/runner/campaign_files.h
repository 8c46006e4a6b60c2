// A campaign's directory: config.toml (the effective config), results.jsonl (one record per
// (trial, policy), in that order), timing.jsonl (the wall time of each record, kept apart so
// that results.jsonl is byte-identical whatever the machine and --jobs), shard.txt (for a
// shard), summary.json, trees/, snapshots/ and report.html. Records are appended in order and
// flushed to disk one by one, so a killed campaign loses at most the line it was writing.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FILES_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FILES_H_

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/io/json_lines.h"  // ReadJsonLines

namespace mend::campaign {

// One work item: trial `trial` under policy `policy`.
struct WorkItem {
  int trial = 0;
  std::string policy;
};

// The items of shard `index`/`count` (trials t with t % count == index), trial by trial, each
// under every policy in order.
std::vector<WorkItem> ShardItems(int trials, const std::vector<std::string>& policies, int index,
                                 int count);

// Prepares `dir` for a run of `config_text` (CanonicalToml) as `shard` ("" unsharded, else
// "I/N") by the build and model files `provenance` (Provenance()) names: creates it and writes
// config.toml and provenance.json; with `resume`, checks that config.toml, shard.txt and
// provenance.json match (else UsageError: exit 2) and returns the records already done after
// truncating a torn last line. Without `resume`, a directory that already holds results is
// refused. Runs before any simulation.
std::vector<nlohmann::json> PrepareCampaignDir(const std::string& dir,
                                               const std::string& config_text,
                                               const std::string& shard,
                                               const nlohmann::json& provenance, bool resume);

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

// Joins shard directories into `out`: their config.toml must agree and their provenance.json
// name this build and the model files under `data_dir`; results.jsonl and
// timing.jsonl are merged in (trial, policy) order as an unsharded run writes them. Returns the
// merged records. Throws UsageError naming the directory at fault.
std::vector<nlohmann::json> MergeShards(const std::vector<std::string>& shards,
                                        const std::string& out, const std::string& data_dir,
                                        std::string* config_text);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FILES_H_
