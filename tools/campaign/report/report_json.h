// Tolerant reads of the campaign report's JSON (summary.json and the results.jsonl records):
// a missing key or a value of the wrong type reads as absent, so that the page says "n/a"
// where a number is missing instead of throwing. Internal to tools/campaign/report/report*.cc.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_REPORT_JSON_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_REPORT_JSON_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mend::campaign {

// j[key]; null when `j` is not an object or has no `key`.
const nlohmann::json& Get(const nlohmann::json& j, const std::string& key);

// `j` when it is an object, else an empty one (iterating a number would yield the number).
const nlohmann::json& Obj(const nlohmann::json& j);

// j[key] when it is a number.
std::optional<double> Num(const nlohmann::json& j, const std::string& key);

// j[key] when it is a string, else "".
std::string Str(const nlohmann::json& j, const std::string& key);

// [lo, hi] of j[key] when it is a two-number array; false, leaving both as they were, if not.
bool ReadInterval(const nlohmann::json& j, const std::string& key, std::optional<double>* lo,
                  std::optional<double>* hi);

// summary.policies, or the per_policy keys when it has none.
std::vector<std::string> Policies(const nlohmann::json& summary);

// summary.per_policy.<policy> (null when absent).
const nlohmann::json& Stats(const nlohmann::json& summary, const std::string& policy);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_REPORT_JSON_H_
