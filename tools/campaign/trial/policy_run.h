// Running one trial under a recovery policy: shared by `mend run`, `mend scenario`, campaigns
// and outcome discovery's replays. The record it makes is records/policy_run_json.h's.
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_POLICY_RUN_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_POLICY_RUN_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "recovery/policy.h"
#include "sim/episodes/trial.h"
#include "sim/truth/outcome_truth.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign {

// The upper-bound policy that is told the truth (trial/oracle_recovery_handler.h): campaigns
// and `mend run` only, beside recovery's policies.
inline constexpr const char* kOraclePolicy = "oracle";

// A trial run under a policy: what MEND did, and the truth kept beside it for scoring.
struct PolicyRun {
  std::string policy = "fra";  // a registered policy, kOraclePolicy or an external one
  sim::TrialResult result;
  std::vector<recovery::RecoveryEpisode> episodes;
  recovery::TrialStatus status = recovery::TrialStatus::kAborted;
  std::vector<sim::TrueOutcome> true_outcomes;   // the labeller's, per failure (scoring only)
  std::vector<sim::FailureFacts> failure_facts;  // physics at each failure (scoring only)
};

// Runs `config` with a fresh handler for the registered policy `policy` (recovery/policy.h).
// Throws std::invalid_argument for a name not registered.
PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        const std::string& policy, const recovery::PolicyOptions& options,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook = {});

// Runs `config` with the handler `make` returns, recorded as policy `name` (an external
// policy's, tools/campaign/external/).
using HandlerFactory = std::function<std::unique_ptr<recovery::RecordingRecoveryHandler>()>;
PolicyRun RunWithHandler(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                         const std::string& name, const HandlerFactory& make,
                         const std::vector<core::ExecutiveObserver*>& observers,
                         const sim::StepHook& step_hook = {});

// The same for a campaign's trial: `policy` is a registered policy's name or kOraclePolicy, whose
// truth at each failure comes from `sample` (the world the trial drew) and physics. Throws
// std::invalid_argument for another name.
PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        const std::string& policy, const recovery::PolicyOptions& options,
                        const WorldSample& sample,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook = {});

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_POLICY_RUN_H_
