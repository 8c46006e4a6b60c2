// The sections of the campaign report (tools/campaign/report/report.h), in page order: each is one
// `<section id="ID">` with its chart and table, or a sentence saying what is absent. They read
// the summary tolerantly (tools/campaign/report/report_json.h) and never throw on its shape.
// Internal to tools/campaign/report/report*.cc.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_REPORT_SECTIONS_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_REPORT_SECTIONS_H_

#include <nlohmann/json.hpp>
#include <string>

#include "tools/campaign/report/report.h"

namespace mend::campaign {

// "overview": the campaign's name, config, trials, seed, policies and swept parameter, the
// number of records, and the warnings of `in`.
std::string OverviewSection(const ReportInputs& in);

// "success": success rate by policy with its interval, and the counts of each status.
std::string SuccessSection(const nlohmann::json& summary);

// "paired": the paired differences in success rate with their McNemar p.
std::string PairedSection(const nlohmann::json& summary);

// "human_aid" and "vision_calls": the human aid rate and the mean vision calls by policy.
std::string RateSections(const nlohmann::json& summary);

// "actions": mean actions by policy, with the mean info actions of the records.
std::string ActionsSection(const ReportInputs& in);

// "diagnosis": diagnosis and MOA accuracy by policy.
std::string DiagnosisSection(const nlohmann::json& summary);

// "sweep": success rate against the swept parameter, one line per policy.
std::string SweepSection(const nlohmann::json& summary);

// "confusion": the MOA confusion matrix as a heat map.
std::string ConfusionSection(const nlohmann::json& summary);

// "outcomes": how often each outcome happened, most frequent first.
std::string OutcomesSection(const nlohmann::json& summary);

// "trees": the failure tree of each explanation kind (inline SVG, else DOT text), captioned
// with the first trial that has one.
std::string TreesSection(const ReportInputs& in);

// "snapshots": each outcome's overview and close-up PNGs as data: URIs.
std::string SnapshotsSection(const ReportInputs& in);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_REPORT_SECTIONS_H_
