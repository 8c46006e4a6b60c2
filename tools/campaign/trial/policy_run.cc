#include "tools/campaign/trial/policy_run.h"

#include <memory>
#include <stdexcept>
#include <string>

#include "tools/campaign/trial/oracle_recovery_handler.h"
#include "tools/campaign/trial/true_causes.h"

namespace mend::campaign {
namespace {

// What the oracle's truth source reads, set once the trial's truth exists.
struct TrialTruth {
  const sim::OutcomeTruth* truth = nullptr;
  const recovery::RecordingRecoveryHandler* handler = nullptr;
};

using TruthHandlerFactory =
    std::function<std::unique_ptr<recovery::RecordingRecoveryHandler>(const TrialTruth&)>;

PolicyRun Run(const sim::TrialConfig& config, const core::Knowledge& knowledge,
              const std::string& policy, const TruthHandlerFactory& make,
              const std::vector<core::ExecutiveObserver*>& observers,
              const sim::StepHook& step_hook) {
  TrialTruth seen;
  const std::unique_ptr<recovery::RecordingRecoveryHandler> handler = make(seen);
  const std::string object = config.args.empty() ? std::string() : config.args[0];
  sim::OutcomeTruth truth(*handler, object.empty() ? object : sim::BodyName(object), object);
  seen = {&truth, handler.get()};
  std::vector<core::ExecutiveObserver*> all = observers;
  all.push_back(&truth);
  PolicyRun run;
  run.policy = policy;
  const sim::StepHook steps = [&](sim::World& world) {
    truth.OnStep();
    if (step_hook) step_hook(world);
  };
  run.result = sim::RunTrial(config, knowledge, truth, all, steps, truth.Ready());
  run.episodes = handler->episodes();
  run.true_outcomes = truth.outcomes();
  run.failure_facts = truth.facts();
  run.status = recovery::StatusOf(run.result.run, run.episodes);
  return run;
}

// The oracle's truth at the failure of `context`: the true causes of a run so far (the
// episodes before it and this failure), and the labeller's outcome.
OracleTruth TruthNow(const WorldSample& sample, const sim::OutcomeTruth& truth,
                     const recovery::RecordingRecoveryHandler& handler,
                     const core::RecoveryContext& context) {
  PolicyRun so_far;
  so_far.episodes = handler.episodes();
  recovery::RecoveryEpisode now;
  now.failed_node = context.failed_node;
  now.failure = core::ToString(context.failure);
  if (const core::TraceNode* node = context.trace.Find(context.failed_node)) {
    now.failed_action = core::ToString(node->call);
  }
  so_far.episodes.push_back(now);
  so_far.failure_facts = truth.facts();
  so_far.true_outcomes = truth.outcomes();
  so_far.result.fired_injections = truth.fired();
  so_far.result.trace = context.trace;
  OracleTruth answer;
  answer.causes = TrueCauses(sample, so_far, so_far.episodes.size() - 1);
  if (const sim::TrueOutcome* outcome = sim::FindTrueOutcome(truth.outcomes(), now.failed_node)) {
    answer.outcome = outcome->label.outcome;
  }
  return answer;
}

}  // namespace

PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        const std::string& policy, const recovery::PolicyOptions& options,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook) {
  if (recovery::FindPolicy(policy) == nullptr) {
    throw std::invalid_argument("unknown policy '" + policy + "'");
  }
  return Run(
      config, knowledge, policy,
      [&](const TrialTruth&) { return recovery::MakeRecoveryHandler(policy, options); }, observers,
      step_hook);
}

PolicyRun RunWithHandler(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                         const std::string& name, const HandlerFactory& make,
                         const std::vector<core::ExecutiveObserver*>& observers,
                         const sim::StepHook& step_hook) {
  return Run(
      config, knowledge, name, [&](const TrialTruth&) { return make(); }, observers, step_hook);
}

PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        const std::string& policy, const recovery::PolicyOptions& options,
                        const WorldSample& sample,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook) {
  if (policy != kOraclePolicy) {
    return RunWithPolicy(config, knowledge, policy, options, observers, step_hook);
  }
  return Run(
      config, knowledge, policy,
      [&](const TrialTruth& seen) {
        return std::make_unique<OracleRecoveryHandler>(
            options.outcome_models, options.fra,
            [&sample, &seen](const core::RecoveryContext& context) {
              return TruthNow(sample, *seen.truth, *seen.handler, context);
            });
      },
      observers, step_hook);
}

}  // namespace mend::campaign
