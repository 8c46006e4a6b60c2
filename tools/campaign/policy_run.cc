#include "tools/campaign/policy_run.h"

#include <iostream>

#include "recovery/outcome_model_parser.h"
#include "sim/truth/task_score.h"
#include "tools/campaign/atomic_file.h"
#include "tools/campaign/data_dir.h"
#include "tools/campaign/recovery_json.h"
#include "tools/campaign/trace_json.h"

namespace mend::campaign {

std::optional<recovery::OutcomeModels> LoadOutcomeModels(const std::string& data_dir,
                                                         const core::Knowledge& knowledge) {
  core::Parsed<recovery::OutcomeModels> models =
      recovery::LoadOutcomeModelFiles(recovery::DefaultOutcomeModelFiles(data_dir), knowledge);
  for (const core::Diagnostic& d : models.diagnostics) std::cerr << FormatDiagnostic(d) << "\n";
  if (!models.ok()) return std::nullopt;
  return std::move(*models.value);
}

PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        recovery::Policy policy, const recovery::PolicyOptions& options,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook) {
  std::unique_ptr<recovery::RecordingRecoveryHandler> handler =
      recovery::MakeRecoveryHandler(policy, options);
  sim::OutcomeTruth truth(*handler,
                          config.args.empty() ? std::string() : sim::BodyName(config.args[0]));
  std::vector<core::ExecutiveObserver*> all = observers;
  all.push_back(&truth);
  PolicyRun run;
  run.policy = policy;
  run.result = sim::RunTrial(config, knowledge, truth, all, step_hook, truth.Ready());
  run.episodes = handler->episodes();
  run.true_outcomes = truth.outcomes();
  run.failure_facts = truth.facts();
  run.status = recovery::StatusOf(run.result.run, run.episodes);
  return run;
}

nlohmann::json PolicyRunToJson(const sim::TrialConfig& config, const PolicyRun& run) {
  nlohmann::json record = TrialToJson(config, run.result);
  record["mend_status"] = record["status"];
  record["policy"] = std::string(recovery::PolicyName(run.policy));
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
