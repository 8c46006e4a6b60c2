#include "tools/campaign/runner/campaign_trial.h"

#include <mujoco/mujoco.h>

#include <chrono>
#include <exception>
#include <memory>

#include "tools/campaign/config/distribution.h"
#include "tools/campaign/config/external_policies.h"
#include "tools/campaign/external/external_recovery_handler.h"
#include "tools/campaign/records/trial_record.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign {
namespace {

// How often (in physics steps) the wall clock is read.
constexpr int kWallCheckSteps = 256;

// `hook`, then the trial's limits: past either, the world is stopped with a "timeout: ..."
// fault, so that MEND's next command fails and the trial ends.
sim::StepHook WithLimits(const CampaignConfig& config, const sim::StepHook& hook) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point started = Clock::now();
  auto steps = std::make_shared<int>(0);
  return [&config, hook, started, steps](sim::World& world) {
    if (hook) hook(world);
    if (world.stopped()) return;
    if (world.data()->time > config.trial_sim_limit_s) {
      world.Stop("timeout: the trial passed its simulated-time limit of " +
                 ExactNumber(config.trial_sim_limit_s) + " s (campaign.trial_sim_limit_s)");
    } else if (++*steps % kWallCheckSteps == 0 &&
               std::chrono::duration<double>(Clock::now() - started).count() >
                   config.trial_wall_limit_s) {
      world.Stop("timeout: the trial passed its wall-time limit of " +
                 ExactNumber(config.trial_wall_limit_s) + " s (campaign.trial_wall_limit_s)");
    }
  };
}

}  // namespace

CampaignTrial RunCampaignTrial(const CampaignConfig& config, int trial, const std::string& policy,
                               const std::string& data_dir, const core::Knowledge& knowledge,
                               const recovery::OutcomeModels* models,
                               const std::vector<core::ExecutiveObserver*>& observers,
                               const sim::StepHook& step_hook, const std::string& policy_logs) {
  return RunCampaignTrial(config, SampleWorld(config, trial), policy, data_dir, knowledge, models,
                          observers, step_hook, policy_logs);
}

CampaignTrial RunCampaignTrial(const CampaignConfig& config, const WorldSample& sample,
                               const std::string& policy, const std::string& data_dir,
                               const core::Knowledge& knowledge,
                               const recovery::OutcomeModels* models,
                               const std::vector<core::ExecutiveObserver*>& observers,
                               const sim::StepHook& step_hook, const std::string& policy_logs) {
  const int trial = sample.trial;
  CampaignTrial out;
  try {
    recovery::PolicyOptions options;
    options.fra.max_patches = config.budget;
    options.retry_limit = config.retry_limit;
    options.outcome_models = models;
    VisionCounter vision;
    std::vector<core::ExecutiveObserver*> all = observers;
    all.push_back(&vision);
    const sim::TrialConfig trial_config = TrialConfigFor(config, sample, data_dir);
    if (const ExternalPolicySpec* spec = FindExternalPolicy(config, policy)) {
      const std::string log = policy_logs.empty() ? "" : policy_logs + "/" + policy + ".stderr.log";
      out.run = RunWithHandler(
          trial_config, knowledge, policy,
          [&] { return MakeExternalHandler(*spec, log, knowledge, options, trial, sample.seed); },
          all, WithLimits(config, step_hook));
    } else {
      out.run = RunWithPolicy(trial_config, knowledge, policy, options, sample, all,
                              WithLimits(config, step_hook));
    }
    out.record = TrialRecord(sample, *out.run, vision.calls());
  } catch (const PolicyFault& fault) {  // the policy could not be started or reset
    out.run.reset();
    out.record = ErrorRecord(sample, policy, fault.what(),
                             fault.timeout() ? "policy_timeout" : "policy_error");
  } catch (const std::exception& e) {
    out.run.reset();
    out.record = ErrorRecord(sample, policy, e.what());
  }
  return out;
}

}  // namespace mend::campaign
