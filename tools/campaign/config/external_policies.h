// A campaign config's external policies (`[policies.NAME]`): programs that speak the
// external-policy protocol (tools/campaign/external/protocol.md), used in `policies` and
// `--policy` like a built-in.
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_EXTERNAL_POLICIES_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_EXTERNAL_POLICIES_H_

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

class ConfigReader;

// Reads the `[policies]` table of `root` into config->external_policies: each NAME (lower
// case letters, digits and '-'; that it is no registered policy's nor oracle's is checked
// later, trial/campaign_policies.h) with `command` (a
// non-empty array of strings), `dir` (the process's working directory, relative to the
// config's folder; default that folder; held absolute), `decision_timeout_s` (in (0, 3600];
// default 10) and `images` (false: the stereo pair and overview renders of the protocol are
// not implemented yet, and true is refused).
void ReadExternalPolicies(ConfigReader& r, const toml::table& root, CampaignConfig* config);

// The external policy of `config` named `name`, or null.
const ExternalPolicySpec* FindExternalPolicy(const CampaignConfig& config, const std::string& name);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_EXTERNAL_POLICIES_H_
