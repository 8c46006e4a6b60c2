#include "tools/campaign/campaign_trial.h"

#include <exception>

#include "tools/campaign/trial_record.h"
#include "tools/campaign/world_sampler.h"

namespace mend::campaign {

CampaignTrial RunCampaignTrial(const CampaignConfig& config, int trial, const std::string& policy,
                               const std::string& data_dir, const core::Knowledge& knowledge,
                               const recovery::OutcomeModels* models,
                               const std::vector<core::ExecutiveObserver*>& observers,
                               const sim::StepHook& step_hook) {
  const WorldSample sample = SampleWorld(config, trial);
  CampaignTrial out;
  try {
    recovery::PolicyOptions options;
    options.fra.max_patches = config.budget;
    options.retry_limit = config.retry_limit;
    options.outcome_models = models;
    VisionCounter vision;
    std::vector<core::ExecutiveObserver*> all = observers;
    all.push_back(&vision);
    out.run = RunWithPolicy(TrialConfigFor(config, sample, data_dir), knowledge,
                            *recovery::ParsePolicy(policy), options, all, step_hook);
    out.record = TrialRecord(sample, *out.run, vision.calls());
  } catch (const std::exception& e) {
    out.run.reset();
    out.record = ErrorRecord(sample, policy, e.what());
  }
  return out;
}

}  // namespace mend::campaign
