// An iteration of a search run as N shards (a Slurm job array: tools/slurm/falsify.sh). The
// search proposes the iteration's worlds from falsify.jsonl alone, so every task proposes the
// same ones; task I runs the trials k with k % N == I and writes them, whole, to
// DIR/shards/ITER/I-of-N.jsonl (written once, atomically). The coordinator (`--shards N`)
// joins an iteration when all N files are there, in trial order, into falsify.jsonl (the bytes an
// unsharded run writes), and removes them.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_SHARDS_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_SHARDS_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/falsify/latent_world.h"

namespace mend::campaign {

// Which trials of an iteration a shard runs, and where it writes them.
struct ShardOfIteration {
  int iteration = 0;
  int shard = 0, count = 1;  // I of N
  int first_trial = 0;       // the iteration's first trial index
  int size = 0;              // the iteration's trials

  // The positions (0..size-1) of the shard's trials in the iteration.
  std::vector<int> Positions() const;
  // DIR/shards/ITER/I-of-N.jsonl, and its timing DIR/shards/ITER/I-of-N.timing.json.
  std::string Path(const std::string& dir) const;
  std::string TimingPath(const std::string& dir) const;
};

// The shard's file, checked: nullopt when it is not there; its lines when each is the
// search's trial at its place (the trial index, iteration and latent world `batch` proposes);
// else throws UsageError naming FILE:LINE.
std::optional<std::vector<nlohmann::json>> ReadShardFile(const std::string& dir,
                                                         const ShardOfIteration& shard,
                                                         const std::vector<Latent>& batch,
                                                         const LatentSpace& space);

// Writes the shard's lines (in the order of Positions()), atomically, after its timing
// (DIR/shards/ITER/I-of-N.timing.json: `trials_s`, the task's wall time running them).
void WriteShardFile(const std::string& dir, const ShardOfIteration& shard,
                    const std::vector<nlohmann::json>& lines, double trials_s);

// All N shard files of an iteration joined in trial order; nullopt, with the shards that are not
// there in `missing`, until every one is. Throws UsageError for a file that is not its shard's.
// Adds the tasks' trials_s to `*tasks_s` (a timing file that is missing or unreadable adds 0:
// timing is not a result).
std::optional<std::vector<nlohmann::json>> JoinShardFiles(const std::string& dir, int iteration,
                                                          int count, int first_trial,
                                                          const std::vector<Latent>& batch,
                                                          const LatentSpace& space,
                                                          std::vector<int>* missing,
                                                          double* tasks_s);

// Removes an iteration's shard files, of any N (the files named I-of-N.jsonl and
// I-of-N.timing.json, and the temporary files a killed task left, NAME.tmp-PID; nothing else), then
// its folder and DIR/shards when that left them empty. Called once the iteration is in
// falsify.jsonl, sharded or not.
void RemoveShardFiles(const std::string& dir, int iteration);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_SHARDS_H_
