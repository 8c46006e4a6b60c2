// The self-contained HTML report of a campaign (report.html): inline CSS, inline SVG charts
// (tools/campaign/report/svg_chart.h), snapshots as base64 data: URIs; no script, no network, no
// date, so the same campaign directory always gives the same bytes.
//
// Keys read from summary.json (validated by WriteReport; the page shows "n/a" for any other key
// that is missing or of the wrong type):
//   config, name, trials, seed, policies[];
//   per_policy.<p>: trials, successes, success_rate, success_ci[lo,hi], human_aid_rate,
//     false_success_rate, diagnosis_accuracy (or null), diagnoses, moa_accuracy (or null),
//     moa_runs, mean_actions, mean_vision_calls, mean_sim_time_s, failed_trials, status_counts;
//   paired.<name>: a, b, difference, difference_ci[lo,hi], mcnemar_p, both, a_only, b_only,
//     neither;
//   moa_confusion: labels[], counts.<true>.<identified>;
//   outcome_frequencies.<outcome>;
//   sweep (optional): key, values[], per_policy.<p>[]: value, trials, successes, success_rate,
//     success_ci[lo,hi].
// Keys read from each results.jsonl record: trial, policy (both required), info_actions, and
// failures[]: label, action, explanation.kind, explanation.reason (to caption the failure tree
// of each explanation kind with the first trial that has one). results.jsonl is read one line
// at a time into a RecordDigest (tools/campaign/report/record_digest.h): the report of 10^6
// trials needs no more memory than that of 10.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_REPORT_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_REPORT_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "tools/campaign/report/record_digest.h"

namespace mend::campaign {

// One outcome's pair of snapshots; the PNGs are file bytes (empty: that view is absent).
struct ReportSnapshot {
  std::string outcome;
  int trial = -1;      // -1: unknown (no snapshots/index.json entry)
  std::string policy;  // empty: unknown
  std::string overview_png;
  std::string closeup_png;
};

struct ReportInputs {
  nlohmann::json summary;  // summary.json
  RecordDigest records;    // results.jsonl (one object per (trial, policy)), digested
  // explanation kind -> graphviz SVG text; an empty string counts as absent
  std::map<std::string, std::string> failure_trees;
  // explanation kind -> DOT text, shown in a <pre> when there is no SVG of that kind
  std::map<std::string, std::string> failure_tree_dots;
  std::vector<ReportSnapshot> snapshots;
  // problems with optional parts (an unreadable index.json, ...), listed in the overview
  std::vector<std::string> warnings;
};

// The whole page. Never throws on the shape of `in`: a missing section is a sentence saying so.
std::string BuildReportHtml(const ReportInputs& in);

// Reads the campaign directory `dir` (summary.json, results.jsonl, and when present
// trees/KIND.svg|KIND.dot, snapshots/OUTCOME-overview.png|OUTCOME-closeup.png and
// snapshots/index.json [{"outcome","trial","policy"}]) and writes dir/report.html atomically
// (report.html.tmp, then a rename). On a missing or malformed summary.json or results.jsonl,
// or a failed write, returns false with `error` naming the file ("DIR/results.jsonl:3: error:
// ..." for a bad line) and leaves any earlier report.html as it was.
bool WriteReport(const std::string& dir, std::string* error);

// Reads a campaign directory into ReportInputs (what WriteReport renders). Returns false with
// `error` set as WriteReport does.
bool ReadReportInputs(const std::string& dir, ReportInputs* in, std::string* error);

// `bytes` in standard base64 with padding (RFC 4648), for data: URIs.
std::string EncodeBase64(std::string_view bytes);

// The reports' style sheet (the campaign's and the falsifier's).
std::string ReportStyle();

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_REPORT_H_
