#include "tools/cli/campaign_setup.h"

#include <algorithm>
#include <iostream>
#include <set>
#include <sstream>

#include "core/diagnostic.h"
#include "recovery/outcome_model_parser.h"
#include "recovery/policy.h"
#include "sim/physics/robot_index.h"
#include "sim/physics/scene_stations.h"
#include "sim/physics/world.h"
#include "sim/truth/task_score.h"
#include "tools/campaign/config/config_schema.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/trial/campaign_policies.h"
#include "tools/campaign/trial/injection_targets.h"
#include "tools/campaign/trial/outcome_models.h"
#include "tools/campaign/trial/world_sampler.h"
#include "tools/cli/policy_run_text.h"

namespace mend::tools {

using campaign::UsageError;

namespace {

std::vector<std::string> SplitPolicies(const std::string& list,
                                       const campaign::CampaignConfig& config) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  std::set<std::string> seen;
  while (std::getline(in, item, ',')) {
    CheckCampaignPolicy(item, config, "--policy " + list + ": ");
    if (!seen.insert(item).second) throw UsageError("--policy " + list + ": '" + item + "' twice");
    out.push_back(item);
  }
  if (out.empty()) throw UsageError("--policy: name at least one policy");
  return out;
}

// Loads the scene of `config`'s task as its trials will (TrialConfigFor), so that a missing or
// bad scene, a rock that is not in it and a station it lacks are bad input before any trial
// runs (not one failed record per trial).
void CheckTaskScene(const std::filesystem::path& data_dir, const campaign::CampaignConfig& config) {
  const std::string scene = campaign::DefaultScene(config);
  const sim::World world(scene.front() == '/' ? scene : (data_dir / scene).string());
  sim::RequireRock(world.model(), sim::BodyName(config.rock), world.path());
  if (config.plan != "COLLECT") return;
  std::string names;
  for (const core::StationDescriptor& station : sim::SceneStations(world.model())) {
    if (station.name == config.station) return;
    names += (names.empty() ? "" : ", ") + station.name;
  }
  throw campaign::DiagnosticsError(config.path + ": error: task.station: no station " +
                                   core::QuoteInput(config.station) + " in " + world.path() +
                                   " (it has " + (names.empty() ? "none" : names) + ")\n");
}

}  // namespace

campaign::CampaignConfig LoadCampaign(const std::filesystem::path& data_dir,
                                      const CampaignFlags& flags) {
  const std::string path =
      flags.config.empty()
          ? campaign::ResolveDataFile(data_dir, "bench/campaigns/standard.toml").string()
          : flags.config;
  std::vector<campaign::ConfigError> errors;
  std::optional<campaign::CampaignConfig> config = campaign::LoadCampaignConfig(path, &errors);
  if (config) {
    errors = campaign::CheckInjectionTargets(*config);
    for (campaign::ConfigError& e : campaign::CheckCampaignPolicies(*config)) {
      errors.push_back(std::move(e));
    }
  }
  if (!config || !errors.empty()) {
    if (errors.empty()) throw UsageError(path + ": not a campaign config");
    // printed as they are (no second "error:" prefix), the first kMaxPrintedDiagnostics
    std::string text;
    const size_t shown = std::min(errors.size(), core::kMaxPrintedDiagnostics);
    for (size_t i = 0; i < shown; ++i) text += errors[i].ToString() + "\n";
    if (errors.size() > shown) {
      text += std::to_string(errors.size() - shown) + " more errors not shown\n";
    }
    throw campaign::DiagnosticsError(text);
  }
  if (flags.trials) {
    if (*flags.trials < 1)
      throw UsageError("--trials " + std::to_string(*flags.trials) + ": must be at least 1");
    config->trials = *flags.trials;
  }
  if (flags.seed) config->seed = *flags.seed;
  if (!flags.policies.empty()) config->policies = SplitPolicies(flags.policies, *config);
  if (!flags.outcome_model.empty()) {
    std::error_code error;
    const std::filesystem::path full = std::filesystem::absolute(flags.outcome_model, error);
    config->outcome_model =
        (error ? std::filesystem::path(flags.outcome_model) : full).lexically_normal().string();
  }
  CheckTaskScene(data_dir, *config);
  return *config;
}

ShippedKnowledge LoadShippedKnowledge(const std::filesystem::path& data_dir) {
  core::Parsed<core::Knowledge> knowledge =
      core::LoadKnowledgeFiles(core::DefaultKnowledgeFiles(data_dir.string()));
  for (const core::Diagnostic& d : knowledge.diagnostics) {
    if (d.severity == core::DiagnosticSeverity::kError) std::cerr << FormatDiagnostic(d) << "\n";
  }
  if (!knowledge.ok()) throw UsageError("the shipped knowledge base has errors (above)");
  std::optional<recovery::OutcomeModels> models =
      campaign::LoadOutcomeModels(data_dir.string(), *knowledge.value);
  if (!models) throw UsageError("the shipped outcome models have errors (above)");
  return {std::move(*knowledge.value), std::move(*models)};
}

recovery::OutcomeModels WithOutcomeModelFile(const recovery::OutcomeModels& shipped,
                                             const std::string& path, const std::string& action,
                                             const core::Knowledge& knowledge,
                                             const std::string& option) {
  const core::Parsed<recovery::OutcomeModels> loaded =
      recovery::LoadOutcomeModelFiles({path}, knowledge);
  for (const core::Diagnostic& d : loaded.diagnostics) {
    if (d.severity == core::DiagnosticSeverity::kError) std::cerr << FormatDiagnostic(d) << "\n";
  }
  if (!loaded.ok())
    throw UsageError(option + " " + path + ": the outcome model has errors (above)");
  if (!action.empty() && loaded.value->Find(action) == nullptr) {
    throw UsageError(option + " " + path + ": the file has no outcome model of " + action);
  }
  recovery::OutcomeModels models = shipped;
  for (const recovery::OutcomeModel& given : loaded.value->models) {
    bool replaced = false;
    for (recovery::OutcomeModel& model : models.models) {
      if (model.action == given.action && model.applies_to == given.applies_to) {
        model = given;
        replaced = true;
        break;
      }
    }
    if (!replaced) models.models.insert(models.models.begin(), given);
  }
  return models;
}

recovery::OutcomeModels CampaignOutcomeModels(const ShippedKnowledge& shipped,
                                              const campaign::CampaignConfig& config,
                                              const std::string& option) {
  if (config.outcome_model.empty()) return shipped.models;
  return WithOutcomeModelFile(shipped.models, config.outcome_model, "", shipped.knowledge, option);
}

}  // namespace mend::tools
