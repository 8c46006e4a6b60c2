#include "tools/campaign/trial/policy_run.h"

#include <memory>

namespace mend::campaign {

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

}  // namespace mend::campaign
