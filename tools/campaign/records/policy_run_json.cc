#include "tools/campaign/records/policy_run_json.h"

#include <string>

#include "tools/campaign/records/recovery_json.h"
#include "tools/campaign/records/trace_json.h"

namespace mend::campaign {

nlohmann::json PolicyRunToJson(const sim::TrialConfig& config, const PolicyRun& run) {
  nlohmann::json record = TrialToJson(config, run.result);
  record["mend_status"] = record["status"];
  record["policy"] = run.policy;
  record["status"] = std::string(recovery::TrialStatusName(run.status));
  AddRecoverySummary(run.episodes, &record);
  record["true_outcome"] = nullptr;
  record["true_outcome_description"] = nullptr;
  for (const recovery::RecoveryEpisode& episode : run.episodes) {
    if (!episode.outcome) continue;
    if (const sim::TrueOutcome* truth =
            sim::FindTrueOutcome(run.true_outcomes, episode.failed_node)) {
      record["true_outcome"] = truth->label.outcome;
      record["true_outcome_description"] = truth->label.description;
    }
    break;  // the first analysis, as identified_outcome
  }
  return record;
}

}  // namespace mend::campaign
