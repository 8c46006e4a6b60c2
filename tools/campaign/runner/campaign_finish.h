// The end of a campaign (or of a merge): summary.json from results.jsonl, a failure tree of one
// trial of each explanation kind and a snapshot of each true outcome (both by replaying the
// first trial that shows it, so any --jobs and any sharding give the same files), and the
// report.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FINISH_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FINISH_H_

#include <nlohmann/json.hpp>
#include <string>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model.h"
#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

struct FinishOptions {
  std::string dir;
  std::string data_dir;  // holds mjcf/
  int jobs = 1;
  bool pictures = true;  // failure trees and snapshots (replays); off: summary and report only
  // The records the directory should hold (its shard's, or the campaign's for a merge); when
  // it holds fewer (an interrupted run, a merge with --allow-partial), summary.json says so in
  // "incomplete": {"records", "expected"}. 0: not checked.
  long long expected_records = 0;
};

// Writes dir/summary.json, dir/trees/, dir/snapshots/ and dir/report.html; returns the
// summary. Throws UsageError when results.jsonl is unreadable or the report cannot be written.
nlohmann::json FinishCampaign(const CampaignConfig& config, const FinishOptions& options,
                              const core::Knowledge& knowledge,
                              const recovery::OutcomeModels* models);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_FINISH_H_
