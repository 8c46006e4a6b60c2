// Running one trial under a recovery policy and its record: shared by `mend run`, `mend
// scenario` and campaigns.
#ifndef MEND_TOOLS_CAMPAIGN_POLICY_RUN_H_
#define MEND_TOOLS_CAMPAIGN_POLICY_RUN_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "recovery/policy.h"
#include "sim/episodes/trial.h"
#include "sim/truth/outcome_truth.h"

namespace mend::campaign {

struct PolicyRun {
  recovery::Policy policy = recovery::Policy::kFra;
  sim::TrialResult result;
  std::vector<recovery::RecoveryEpisode> episodes;
  recovery::TrialStatus status = recovery::TrialStatus::kAborted;
  std::vector<sim::TrueOutcome> true_outcomes;   // the labeller's, per failure (scoring only)
  std::vector<sim::FailureFacts> failure_facts;  // physics at each failure (scoring only)
};

// The shipped outcome models (core/knowledge/outcomes/*.kb under `data_dir`) checked against
// `knowledge`; their diagnostics go to stderr and nothing is returned when any is an error.
std::optional<recovery::OutcomeModels> LoadOutcomeModels(const std::string& data_dir,
                                                         const core::Knowledge& knowledge);

// Runs `config` with a fresh handler for `policy`.
PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        recovery::Policy policy, const recovery::PolicyOptions& options,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook = {});

// The record: the trial (tools/trace_json.h), "policy", "status" (success, human_aid,
// aborted, budget_exhausted), recovery's keys (tools/recovery_json.h) and "true_outcome"
// with "true_outcome_description": the labeller's outcome at the failure multiple outcome
// analysis first studied (null when none; scoring only).
nlohmann::json PolicyRunToJson(const sim::TrialConfig& config, const PolicyRun& run);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_POLICY_RUN_H_
