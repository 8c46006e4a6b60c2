#include "tools/campaign/trial/campaign_policies.h"

#include <algorithm>

#include "core/suggest.h"
#include "recovery/policy.h"
#include "tools/campaign/trial/policy_run.h"

namespace mend::campaign {
namespace {

int LineOf(const CampaignConfig& config, const std::string& key, int fallback) {
  const auto it = config.key_lines.find(key);
  return it != config.key_lines.end() ? it->second : fallback;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<std::string> BuiltInPolicyNames() {
  std::vector<std::string> names = recovery::PolicyNames();
  names.emplace_back(kOraclePolicy);
  return names;
}

std::vector<std::string> CampaignPolicyNames(const CampaignConfig& config) {
  std::vector<std::string> names = BuiltInPolicyNames();
  for (const ExternalPolicySpec& spec : config.external_policies) names.push_back(spec.name);
  return names;
}

std::vector<ConfigError> CheckCampaignPolicies(const CampaignConfig& config) {
  std::vector<ConfigError> errors;
  const std::vector<std::string> builtin = BuiltInPolicyNames();
  for (const ExternalPolicySpec& spec : config.external_policies) {
    if (Contains(builtin, spec.name)) {
      errors.push_back({config.path, spec.line, "policies." + spec.name,
                        "'" + spec.name + "' is a built-in policy's name; choose another"});
    }
  }
  const std::vector<std::string> known = CampaignPolicyNames(config);
  for (std::size_t i = 0; i < config.policies.size(); ++i) {
    const std::string& name = config.policies[i];
    if (Contains(known, name)) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    const std::string key = "campaign.policies[" + std::to_string(i) + "]";
    errors.push_back({config.path, LineOf(config, key, LineOf(config, "campaign.policies", 0)), key,
                      "unknown policy '" + name + "'" + core::DidYouMean(name, known) +
                          "; expected one of " + list});
  }
  return errors;
}

}  // namespace mend::campaign
