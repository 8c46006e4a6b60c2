// DIR/modes.json of a search: its totals (every trial, every failure, the failures excluded as
// constraints, the counterexamples), the failure-probability estimate with its interval beside
// plain Monte Carlo's on the search's nominal iteration, and each mode: its signature, size,
// statuses, region, nominal probability, representative trial with its replay command, its
// pictures, and (--compare) how the second policy did on its worlds; then the reverse: the
// second policy's counterexamples where the first succeeded, clustered the same way.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_MODES_JSON_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_MODES_JSON_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/falsify/failure_modes.h"
#include "tools/campaign/falsify/falsify_run.h"
#include "tools/campaign/falsify/search.h"

namespace mend::campaign {

struct ModesInput {
  const CampaignConfig& config;
  const FalsifySettings& settings;
  const LatentSpace& space;
  const std::vector<SearchedTrial>& trials;
  const std::vector<nlohmann::json>& lines;  // falsify.jsonl
  const std::vector<FailureMode>& modes;
  const Search& search;
  std::string out_dir;                  // where the pictures are (paths are relative to it)
  std::string replay_command;           // e.g. "mend falsify --out f"
  std::vector<bool> replay_matches;     // per mode: its replay gave the recorded record
  std::vector<nlohmann::json> compare;  // per trial: its line under settings.compare
};

nlohmann::json ModesJson(const ModesInput& input);

// An estimate as JSON: {"p", "lo", "hi", "ess" (or null), "trusted", "warning", "how"}.
nlohmann::json EstimateJson(const ProbabilityEstimate& estimate);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_MODES_JSON_H_
