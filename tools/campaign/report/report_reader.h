// Reading a campaign directory for its report (tools/campaign/report/report.h, ReadReportInputs):
// summary.json and results.jsonl, which must be there and well formed, and the optional
// trees/ and snapshots/, whose problems become warnings on the page. Internal to
// tools/campaign/report/report*.cc.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_REPORT_READER_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_REPORT_READER_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/report/report.h"

namespace mend::campaign {

// Reads summary.json at `path` and checks the keys and types the report relies on (trials,
// seed, policies, per_policy.<p>, and the optional objects). Returns false with `error` set
// ("PATH: error: ...") when it is missing, not JSON or of the wrong shape.
bool ReadSummary(const std::filesystem::path& path, nlohmann::json* summary, std::string* error);

// Adds the records of results.jsonl at `path` to `records`, one line at a time (JsonLineReader):
// one JSON object per non-blank line, each with an integer "trial" and a string "policy".
// Returns false with `error` set ("PATH:LINE: error: ...") at the first bad line (a line of
// more than kMaxJsonLineBytes bytes included), or when the file cannot be read.
bool ReadRecords(const std::filesystem::path& path, RecordDigest* records, std::string* error);

// Reads each KIND.svg and KIND.dot in the trees/ directory `dir` (absent: nothing) into
// in->failure_trees and in->failure_tree_dots; an unreadable file is a warning.
void ReadTrees(const std::filesystem::path& dir, ReportInputs* in);

// Reads the snapshots/ directory `dir` into in->snapshots: the outcomes of index.json in its
// order, then outcomes with PNGs but no entry, by name. An index that is not a JSON array or an
// unreadable PNG is a warning.
void ReadSnapshots(const std::filesystem::path& dir, ReportInputs* in);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_REPORT_READER_H_
