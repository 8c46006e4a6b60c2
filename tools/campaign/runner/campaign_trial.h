// One campaign trial: trial k of a config under one policy, from its sampled world to its
// record. The campaign runs it for every (trial, policy); `mend run --config --trial` runs it
// alone (a replay) and gets exactly the record the campaign wrote.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_TRIAL_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_TRIAL_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model.h"
#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/trial/policy_run.h"

namespace mend::campaign {

struct CampaignTrial {
  std::optional<PolicyRun> run;  // none when the trial threw (the record says why)
  nlohmann::json record;
};

// Runs trial `trial` of `config` under `policy` with scenes under `data_dir`. `models` are
// the outcome models (for moa and mend). `observers` and `step_hook` watch it (--trace,
// --video, snapshots) without changing it. A simulation fault or an exception of the trial is
// a sim_error record, never an exception; a trial past config.trial_sim_limit_s of simulated
// time or config.trial_wall_limit_s of wall time is stopped and recorded as "timeout". An
// external policy of the config (`[policies.NAME]`) runs on this thread's process for it, its
// stderr appended to `policy_logs`/NAME.stderr.log (empty: mend's stderr); its faults are
// records with status policy_error or policy_timeout.
CampaignTrial RunCampaignTrial(const CampaignConfig& config, int trial, const std::string& policy,
                               const std::string& data_dir, const core::Knowledge& knowledge,
                               const recovery::OutcomeModels* models,
                               const std::vector<core::ExecutiveObserver*>& observers = {},
                               const sim::StepHook& step_hook = {},
                               const std::string& policy_logs = "");

// The same for a world drawn elsewhere (a falsifier's search distribution): `sample` is the
// trial's world, its index and seed; the record is the one a campaign writes for it.
CampaignTrial RunCampaignTrial(const CampaignConfig& config, const WorldSample& sample,
                               const std::string& policy, const std::string& data_dir,
                               const core::Knowledge& knowledge,
                               const recovery::OutcomeModels* models,
                               const std::vector<core::ExecutiveObserver*>& observers = {},
                               const sim::StepHook& step_hook = {},
                               const std::string& policy_logs = "");

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_TRIAL_H_
