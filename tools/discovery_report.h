// The outputs of `mend discover`: discovery.json (every table and every record) and
// summary.md (the same for a reader), from a campaign and its tables.
#ifndef MEND_TOOLS_DISCOVERY_REPORT_H_
#define MEND_TOOLS_DISCOVERY_REPORT_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/outcome_discovery.h"
#include "sim/outcome_discovery_tables.h"

namespace mend::tools {

// What the report says about the run besides the campaign.
struct DiscoveryReportInfo {
  std::string action;  // "MOVE-HAND-TO-GRASP"
  std::string model;   // "MHTG-OUTCOMES"
  int trials = 0;
  uint64_t seed = 0;
  std::string command_line;  // summary.md only (discovery.json is the same for any --jobs)
  // UncataloguedKind -> the snapshot's path relative to the output directory
  std::map<std::string, std::string> snapshots;
};

// "snapshots/rock-knocked-over.png": where the snapshot of an uncatalogued kind goes.
std::string SnapshotPath(const std::string& kind);

// "The derived entry is 1 if ...": the rule, in words.
std::string DerivedRuleText();

// discovery.json. No timing or thread count: the same for any number of worker threads.
nlohmann::json DiscoveryJson(const DiscoveryReportInfo& info,
                             const sim::DiscoveryCampaign& campaign,
                             const sim::DiscoveryTables& tables);

// One record's JSON (the "records" array's element).
nlohmann::json DiscoveryRecordJson(const sim::DiscoveryRecord& record);

// summary.md.
std::string DiscoverySummaryMarkdown(const DiscoveryReportInfo& info,
                                     const sim::DiscoveryTables& tables);

}  // namespace mend::tools

#endif  // MEND_TOOLS_DISCOVERY_REPORT_H_
