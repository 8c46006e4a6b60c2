// A campaign's summary from its records: per policy the success rate with its Wilson 95%
// interval, human aid, false success, diagnosis and MOA accuracy and the means; per pair of
// policies the paired difference, its interval and the exact McNemar p-value; the MOA
// confusion matrix, the outcome and first-failure frequencies, and the sweep.
#ifndef MEND_TOOLS_CAMPAIGN_SUMMARY_CAMPAIGN_SUMMARY_H_
#define MEND_TOOLS_CAMPAIGN_SUMMARY_CAMPAIGN_SUMMARY_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// summary.json for `records` (results.jsonl, in (trial, policy) order) of `config`.
nlohmann::json Summarise(const CampaignConfig& config, const std::vector<nlohmann::json>& records);

// The summary as a table for the terminal: one line per policy, then the paired differences
// of each policy against none.
std::string SummaryTable(const nlohmann::json& summary);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_SUMMARY_CAMPAIGN_SUMMARY_H_
