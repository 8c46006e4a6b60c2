// The record of a trial run under a policy (trial/policy_run.h), as `mend run --json`, `mend
// scenario --json` and campaigns write it.
#ifndef MEND_TOOLS_CAMPAIGN_RECORDS_POLICY_RUN_JSON_H_
#define MEND_TOOLS_CAMPAIGN_RECORDS_POLICY_RUN_JSON_H_

#include <nlohmann/json.hpp>

#include "sim/episodes/trial.h"
#include "tools/campaign/trial/policy_run.h"

namespace mend::campaign {

// The record: the trial (records/trace_json.h), "policy", "status" (success, human_aid,
// aborted, budget_exhausted), recovery's keys (records/recovery_json.h) and "true_outcome"
// with "true_outcome_description": the labeller's outcome at the failure multiple outcome
// analysis first studied (null when none; scoring only).
nlohmann::json PolicyRunToJson(const sim::TrialConfig& config, const PolicyRun& run);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RECORDS_POLICY_RUN_JSON_H_
