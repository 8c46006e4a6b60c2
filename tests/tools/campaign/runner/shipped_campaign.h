// The shipped knowledge, outcome models and a shipped campaign config, loaded once per test
// binary, for the tests that run campaign trials.
#ifndef MEND_TESTS_TOOLS_CAMPAIGN_RUNNER_SHIPPED_CAMPAIGN_H_
#define MEND_TESTS_TOOLS_CAMPAIGN_RUNNER_SHIPPED_CAMPAIGN_H_

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model_parser.h"
#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/records/trial_record.h"
#include "tools/campaign/runner/campaign_trial.h"
#include "tools/campaign/trial/policy_run.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign::testing {

inline const std::string kData = MEND_TEST_DATA_DIR;

struct Shipped {
  core::Knowledge knowledge;
  recovery::OutcomeModels models;
  CampaignConfig config;
};

// `config_file` is a name under bench/campaigns/, e.g. "smoke.toml".
inline const Shipped& LoadShipped(const std::string& config_file) {
  static std::map<std::string, const Shipped*>* loaded = new std::map<std::string, const Shipped*>;
  const Shipped*& shipped = (*loaded)[config_file];
  if (shipped == nullptr) {
    auto knowledge = core::LoadDefaultKnowledge(kData);
    EXPECT_TRUE(knowledge.ok());
    auto models = recovery::LoadOutcomeModelFiles(recovery::DefaultOutcomeModelFiles(kData),
                                                  *knowledge.value);
    std::vector<ConfigError> errors;
    auto config = LoadCampaignConfig(kData + "/bench/campaigns/" + config_file, &errors);
    EXPECT_TRUE(config.has_value()) << config_file;
    shipped = new Shipped{std::move(*knowledge.value), std::move(*models.value), *config};
  }
  return *shipped;
}

// The record of trial `trial` of `config_file` (with campaign seed `seed`, when given) under
// `policy`, as results.jsonl holds it.
inline nlohmann::json TrialRecordOf(const std::string& config_file, int trial,
                                    const std::string& policy, int64_t seed = -1) {
  const Shipped& shipped = LoadShipped(config_file);
  CampaignConfig config = shipped.config;
  if (seed >= 0) config.seed = static_cast<uint64_t>(seed);
  return RunCampaignTrial(config, trial, policy, kData, shipped.knowledge, &shipped.models).record;
}

// The same trial with `adjust` applied to its TrialConfig first (e.g. another ActionTuning),
// run as RunCampaignTrial runs it but without its time limits.
inline nlohmann::json AdjustedTrialRecordOf(const std::string& config_file, int trial,
                                            const std::string& policy, int64_t seed,
                                            const std::function<void(sim::TrialConfig*)>& adjust) {
  const Shipped& shipped = LoadShipped(config_file);
  CampaignConfig config = shipped.config;
  if (seed >= 0) config.seed = static_cast<uint64_t>(seed);
  const WorldSample sample = SampleWorld(config, trial);
  sim::TrialConfig trial_config = TrialConfigFor(config, sample, kData);
  adjust(&trial_config);
  recovery::PolicyOptions options;
  options.fra.max_patches = config.budget;
  options.retry_limit = config.retry_limit;
  options.outcome_models = &shipped.models;
  VisionCounter vision;
  const PolicyRun run =
      RunWithPolicy(trial_config, shipped.knowledge, policy, options, sample, {&vision});
  return TrialRecord(sample, run, vision.calls());
}

}  // namespace mend::campaign::testing

#endif  // MEND_TESTS_TOOLS_CAMPAIGN_RUNNER_SHIPPED_CAMPAIGN_H_
