// Running one trial under a recovery policy: shared by `mend run`, `mend scenario`, campaigns
// and outcome discovery's replays. The record it makes is records/policy_run_json.h's.
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_POLICY_RUN_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_POLICY_RUN_H_

#include <vector>

#include "recovery/policy.h"
#include "sim/episodes/trial.h"
#include "sim/truth/outcome_truth.h"

namespace mend::campaign {

// A trial run under a policy: what MEND did, and the truth kept beside it for scoring.
struct PolicyRun {
  recovery::Policy policy = recovery::Policy::kFra;
  sim::TrialResult result;
  std::vector<recovery::RecoveryEpisode> episodes;
  recovery::TrialStatus status = recovery::TrialStatus::kAborted;
  std::vector<sim::TrueOutcome> true_outcomes;   // the labeller's, per failure (scoring only)
  std::vector<sim::FailureFacts> failure_facts;  // physics at each failure (scoring only)
};

// Runs `config` with a fresh handler for `policy`.
PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        recovery::Policy policy, const recovery::PolicyOptions& options,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook = {});

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_POLICY_RUN_H_
