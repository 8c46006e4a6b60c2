// The outputs of `mend discover`: discovery.json (every table and every record) and
// summary.md (the same for a reader), from a campaign and its tables.
#ifndef MEND_TOOLS_CAMPAIGN_DISCOVERY_DISCOVERY_REPORT_H_
#define MEND_TOOLS_CAMPAIGN_DISCOVERY_DISCOVERY_REPORT_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/campaign/discovery/outcome_discovery.h"
#include "tools/campaign/discovery/outcome_discovery_tables.h"
#include "tools/campaign/discovery/state_clusters.h"

namespace mend::campaign {

// What the report says about the run besides the campaign.
struct DiscoveryReportInfo {
  std::string action;  // "MOVE-HAND-TO-GRASP"
  std::string model;   // "MHTG-OUTCOMES"
  int trials = 0;
  uint64_t seed = 0;
  std::string command_line;   // summary.md only (discovery.json is the same for any --jobs)
  std::string distributions;  // DiscoveryDistributions of the config
  // UncataloguedKind -> the snapshot's path relative to the output directory
  std::map<std::string, std::string> snapshots;
  nlohmann::json provenance;  // CampaignProvenance: the build and model files
  StateClusters clusters;     // ClusterUncatalogued of the records
};

// "snapshots/rock-knocked-over.png": where the snapshot of an uncatalogued kind goes.
std::string SnapshotPath(const std::string& kind);

// "The derived entry is 1 if ...": the rule, in words.
std::string DerivedRuleText();

// discovery.json. No timing or thread count: the same for any number of worker threads.
nlohmann::json DiscoveryJson(const DiscoveryReportInfo& info, const DiscoveryCampaign& campaign,
                             const DiscoveryTables& tables);

// One record's JSON (the "records" array's element).
nlohmann::json DiscoveryRecordJson(const DiscoveryRecord& record);

// summary.md.
std::string DiscoverySummaryMarkdown(const DiscoveryReportInfo& info,
                                     const DiscoveryTables& tables);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_DISCOVERY_DISCOVERY_REPORT_H_
