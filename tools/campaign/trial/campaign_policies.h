// The policies a campaign config may name: those registered (recovery/policy.h), the upper
// bound oracle, and the config's external policies ([policies.NAME]); and the check of a
// config's names against them, after parsing (the config layer knows no recovery/).
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_CAMPAIGN_POLICIES_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_CAMPAIGN_POLICIES_H_

#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// The registered policies in rank order, then oracle.
std::vector<std::string> BuiltInPolicyNames();

// BuiltInPolicyNames, then the external policies of `config` in file order.
std::vector<std::string> CampaignPolicyNames(const CampaignConfig& config);

// One error per name of `config.policies` that is no campaign policy ("unknown policy 'mned';
// did you mean 'mend'?") and per [policies.NAME] whose NAME is a built-in's, each
// "FILE:LINE: error: KEY: ...". Empty when every name is good.
std::vector<ConfigError> CheckCampaignPolicies(const CampaignConfig& config);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_CAMPAIGN_POLICIES_H_
