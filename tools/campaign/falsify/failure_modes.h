// The counterexamples of a search clustered into failure modes. Trials first split by their
// failure's signature (the first failure's action, trigger, true causes and true outcome; a
// failure without a failure episode, e.g. a false success, by its status), then, within a
// signature, by where they lie: single-linkage clusters (distance below kLinkDistance) on the
// latent scores (standardised world values, latent_world.h) of the keys that define the group.
// A continuous key defines a set of trials when their scores all lie on one side of the nominal
// median and outside the central half (|z| >= kDefiningScore; a single trial: outside the
// central 90%, kSingleScore); a signature's trials are also split on a key where every one of
// them lies at least kSplitScore from the median (two regions on either side); a yes/no or
// group draw defines them when every trial took the same branch and the nominal distribution
// takes it less often than not. A mode's region is the defining keys'
// value ranges and the branches its trials took.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_FAILURE_MODES_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_FAILURE_MODES_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/falsify/latent_world.h"

namespace mend::campaign {

inline constexpr double kLinkDistance = 1.5;  // in latent scores (standard deviations)
inline constexpr double kSplitScore = 1.0;
inline constexpr double kDefiningScore = 0.6744897501960817;  // the quartiles
inline constexpr double kSingleScore = 1.6448536269514722;    // the 5% and 95% points

// A trial of the search as the clustering sees it.
struct SearchedTrial {
  int index = 0;  // its line in falsify.jsonl
  Latent z;
  nlohmann::json record;  // as a campaign writes it
  bool counterexample = false;
};

struct RegionKey {
  std::string key;            // a continuous draw's key (latent_world.h)
  double lo = 0, hi = 0;      // the range of its values among the mode's trials
  double z_lo = 0, z_hi = 0;  // and of their scores
};

struct FailureMode {
  std::string id;            // "mode-1", ... by size
  nlohmann::json signature;  // {"action", "trigger", "true_causes", "true_outcome"}
  std::vector<int> members;  // indices into the trials given
  std::vector<RegionKey> region;
  std::map<std::string, std::string> branches;  // a defining yes/no or group draw -> its branch
  int representative = 0;  // the member whose world is the most probable under the nominal
};

// The modes of `trials`' counterexamples, largest first (ties by signature, then first trial).
std::vector<FailureMode> ClusterFailureModes(const CampaignConfig& config, const LatentSpace& space,
                                             const std::vector<SearchedTrial>& trials);

// What a yes/no or group draw's value decides, e.g. "wedged", "no clutter", "mhtg-lowering",
// "none of group servo".
std::string BranchOf(const CampaignConfig& config, const std::string& key, double u);

// The signature of a counterexample's record.
nlohmann::json FailureSignature(const nlohmann::json& record);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_FAILURE_MODES_H_
