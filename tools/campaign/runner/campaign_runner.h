// Running a campaign: every (trial, policy) of a shard on worker threads, the records written
// in (trial, policy) order as they complete, resumable after a kill, stoppable by a flag
// (SIGINT), with progress reports.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_RUNNER_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_RUNNER_H_

#include <atomic>
#include <functional>
#include <map>
#include <string>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model.h"
#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// Where a campaign stands, for progress reports.
struct CampaignProgress {
  int done = 0;     // records written, resumed ones included
  int total = 0;    // records of this shard
  int resumed = 0;  // records found done at the start
  double elapsed_s = 0;
  std::map<std::string, std::pair<int, int>> successes;  // policy -> (successes, records)
};

struct CampaignRunOptions {
  std::string out_dir;
  std::string data_dir;  // holds mjcf/
  int jobs = 1;
  int shard_index = 0, shard_count = 1;
  bool resume = false;
  const std::atomic<bool>* stop = nullptr;                // set: no new trial starts (SIGINT)
  std::function<void(const CampaignProgress&)> progress;  // after each record, serialised
  // Once the directory is prepared (or checked for --resume), before the first trial: the
  // worker threads that will run (at most one per remaining item).
  std::function<void(int workers)> started;
};

struct CampaignRunResult {
  bool interrupted = false;  // stopped before every record was written
  int written = 0;           // records written by this run
  int total = 0;
};

// Runs the shard's items of `config` into `options.out_dir` (prepared, or checked for
// --resume, before any simulation: a refused directory is UsageError).
CampaignRunResult RunCampaign(const CampaignConfig& config, const CampaignRunOptions& options,
                              const core::Knowledge& knowledge,
                              const recovery::OutcomeModels* models);

// "I/N" for a shard, "" for a whole campaign.
std::string ShardName(int index, int count);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_RUNNER_H_
