// What the campaign subcommands share: the config with the flags that override it, and the
// shipped knowledge base and outcome models.
#ifndef MEND_TOOLS_CLI_CAMPAIGN_SETUP_H_
#define MEND_TOOLS_CLI_CAMPAIGN_SETUP_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model.h"
#include "tools/campaign/config/campaign_config.h"

namespace mend::tools {

// Flags that override a campaign config (unset: the file's value).
struct CampaignFlags {
  std::string config;  // empty: bench/campaigns/standard.toml
  std::optional<int> trials;
  std::optional<uint64_t> seed;
  std::string policies;       // "none,mend"; empty: the file's
  std::string outcome_model;  // --outcome-model FILE; empty: the file's campaign.outcome_model
};

// The config `flags` name with the flags applied, its task's scene loaded once to check it.
// Throws UsageError with every diagnostic (FILE:LINE: error: KEY: message) for a bad file or
// flag, and ModelError for a bad scene.
campaign::CampaignConfig LoadCampaign(const std::filesystem::path& data_dir,
                                      const CampaignFlags& flags);

// The shipped knowledge base, plans and outcome models under `data_dir`; throws UsageError
// (after printing the diagnostics) when any has an error.
struct ShippedKnowledge {
  core::Knowledge knowledge;
  recovery::OutcomeModels models;
};
ShippedKnowledge LoadShippedKnowledge(const std::filesystem::path& data_dir);

// `shipped`'s outcome models with those of the outcome-model file `path` (e.g. written by
// `mend learn`, checked against `knowledge`) in place of the ones for the same action and
// reasons. Throws UsageError (after printing the file's diagnostics, FILE:LINE: error: ...)
// when it has errors or, with `action` not empty, no model of `action`; `option` names the
// flag or key in the message.
recovery::OutcomeModels WithOutcomeModelFile(const recovery::OutcomeModels& shipped,
                                             const std::string& path, const std::string& action,
                                             const core::Knowledge& knowledge,
                                             const std::string& option);

// The outcome models a campaign of `config` runs with: the shipped ones, or with the models of
// its campaign.outcome_model file in their place; `option` names where the file was given.
recovery::OutcomeModels CampaignOutcomeModels(const ShippedKnowledge& shipped,
                                              const campaign::CampaignConfig& config,
                                              const std::string& option = "campaign.outcome_model");

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CAMPAIGN_SETUP_H_
