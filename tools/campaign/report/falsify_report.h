// The falsifier's report (`mend falsify`, tools/campaign/falsify/): DIR/report.html from
// DIR/modes.json and DIR/iterations.jsonl alone: the failure-probability estimate beside plain
// Monte Carlo's, the search's progress per iteration, every mode with its region, probability,
// replay command and pictures, and the comparison with a second policy.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_FALSIFY_REPORT_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_FALSIFY_REPORT_H_

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace mend::campaign {

// The page for `modes` (modes.json) and `iterations` (iterations.jsonl's lines); `pictures`:
// the pictures' paths (relative to the directory) that exist, linked from the page.
std::string BuildFalsifyReportHtml(const nlohmann::json& modes,
                                   const std::vector<nlohmann::json>& iterations,
                                   const std::set<std::string>& pictures);

// Writes DIR/report.html whole; false with `error` set when an input is unreadable or the page
// cannot be written.
bool WriteFalsifyReport(const std::string& dir, std::string* error);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_FALSIFY_REPORT_H_
