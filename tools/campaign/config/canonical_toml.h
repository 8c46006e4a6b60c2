// A campaign config as canonical TOML text: what a campaign directory keeps of its config.
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_CANONICAL_TOML_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_CANONICAL_TOML_H_

#include <string>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// The effective config as canonical TOML text (every key in a fixed order, numbers in their
// shortest form, flags applied): written into a campaign's directory and hashed to refuse a
// --resume with another config. Parsing it gives `config` back.
std::string CanonicalToml(const CampaignConfig& config);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_CANONICAL_TOML_H_
