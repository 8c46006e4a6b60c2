// Running one trial under a recovery policy, and reporting it: shared by `mend run` and
// `mend scenario`.
#ifndef MEND_TOOLS_TRIAL_RUNNER_H_
#define MEND_TOOLS_TRIAL_RUNNER_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "recovery/policy.h"
#include "sim/outcome_truth.h"
#include "sim/trial.h"

namespace mend::tools {

struct PolicyRun {
  recovery::Policy policy = recovery::Policy::kFra;
  sim::TrialResult result;
  std::vector<recovery::RecoveryEpisode> episodes;
  recovery::TrialStatus status = recovery::TrialStatus::kAborted;
  std::vector<sim::TrueOutcome> true_outcomes;  // the labeller's, per failure (scoring only)
};

// The policy named `name`; throws UsageError listing the policies when there is none.
recovery::Policy PolicyFromFlag(const std::string& name);

// The shipped outcome models (core/knowledge/outcomes/*.kb under `data_dir`) checked against
// `knowledge`; their diagnostics go to stderr and nothing is returned when any is an error.
std::optional<recovery::OutcomeModels> LoadOutcomeModels(const std::string& data_dir,
                                                         const core::Knowledge& knowledge);

// Runs `config` with a fresh handler for `policy`.
PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        recovery::Policy policy, const recovery::PolicyOptions& options,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook = {});

// The final trace, every recovery episode, MEND's report, the status and ground truth.
std::string FormatPolicyRun(const PolicyRun& run);

// The record: the trial (tools/trace_json.h), "policy", "status" (success, human_aid,
// aborted, budget_exhausted), recovery's keys (tools/recovery_json.h) and "true_outcome"
// with "true_outcome_description": the labeller's outcome at the failure multiple outcome
// analysis first studied (null when none; scoring only).
nlohmann::json PolicyRunToJson(const sim::TrialConfig& config, const PolicyRun& run);

// Writes the last episode's failure tree as DOT to `path` (and `path` with .svg, when
// graphviz's `dot` is on PATH). Throws UsageError when it cannot write; returns what it wrote.
std::vector<std::string> WriteFailureTreeDot(const PolicyRun& run, const std::string& path);

}  // namespace mend::tools

#endif  // MEND_TOOLS_TRIAL_RUNNER_H_
