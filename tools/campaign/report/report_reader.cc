#include "tools/campaign/report/report_reader.h"

#include <algorithm>
#include <map>
#include <string_view>
#include <system_error>
#include <utility>

#include "core/text_file.h"
#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/report/report_json.h"

namespace mend::campaign {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// core::ReadTextFile: a regular file only (a FIFO does not block), at most kMaxRecordFileBytes.
bool ReadFile(const fs::path& path, std::string* text) {
  core::Parsed<std::string> read =
      core::ReadTextFile(path.string(), core::kMaxRecordFileBytes, core::TextMode::kBytes);
  if (!read.ok()) return false;
  *text = std::move(*read.value);
  return true;
}

// "parse error at line 1, column 5: syntax error ..." without nlohmann's "[json.exception...] "
std::string ParseMessage(const json::parse_error& e) {
  const std::string what = e.what();
  const std::size_t start = what.find("] ");
  return start == std::string::npos ? what : what.substr(start + 2);
}

// "" when `s` has the keys and types the report relies on, or else what is wrong
std::string SummaryProblem(const json& s) {
  if (!s.is_object()) return "must hold a JSON object";
  if (!Get(s, "trials").is_number_integer()) return "\"trials\" must be an integer";
  if (!Get(s, "seed").is_number_unsigned()) return "\"seed\" must be an unsigned integer";
  const json& policies = Get(s, "policies");
  if (!policies.is_array() || policies.empty() ||
      !std::all_of(policies.begin(), policies.end(), [](const json& p) { return p.is_string(); })) {
    return "\"policies\" must be a non-empty array of strings";
  }
  const json& per_policy = Get(s, "per_policy");
  if (!per_policy.is_object()) return "\"per_policy\" must be an object";
  for (const json& p : policies) {
    if (!Get(per_policy, p.get<std::string>()).is_object()) {
      return "\"per_policy\" has no object for policy \"" + p.get<std::string>() + "\"";
    }
  }
  for (const char* key : {"paired", "moa_confusion", "outcome_frequencies", "sweep"}) {
    const json& v = Get(s, key);
    if (!v.is_null() && !v.is_object()) return std::string("\"") + key + "\" must be an object";
  }
  return "";
}

// Adds the record of the non-blank results.jsonl line `line` to `records`; "" when it is one,
// or else what is wrong.
std::string AddRecord(std::string_view line, RecordDigest* records) {
  if (!JsonNestsAtMost(line)) {
    return "not valid JSON: arrays and objects nest more than " + std::to_string(kMaxJsonDepth) +
           " deep";
  }
  json record;
  try {
    record = json::parse(line);
  } catch (const json::parse_error& e) {
    return "not valid JSON: column " + std::to_string(e.byte) + ": " +
           ParseMessage(e).substr(ParseMessage(e).find(": ") + 2);
  }
  if (!record.is_object()) return "a record must be a JSON object";
  if (!Get(record, "trial").is_number_integer()) return "\"trial\" must be an integer";
  if (!Get(record, "policy").is_string()) return "\"policy\" must be a string";
  records->Add(record);
  return "";
}

// the files of `dir` (sorted by name; directory order is not deterministic)
std::vector<fs::path> SortedFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

bool ReadSummary(const fs::path& path, json* summary, std::string* error) {
  std::string text;
  if (!ReadFile(path, &text)) {
    *error = path.string() + ": error: cannot read it (missing or unreadable)";
    return false;
  }
  if (!JsonNestsAtMost(text)) {
    *error = path.string() + ": error: not valid JSON: arrays and objects nest more than " +
             std::to_string(kMaxJsonDepth) + " deep";
    return false;
  }
  try {
    *summary = json::parse(text);
  } catch (const json::parse_error& e) {
    *error = path.string() + ": error: not valid JSON: " + ParseMessage(e);
    return false;
  }
  const std::string problem = SummaryProblem(*summary);
  if (!problem.empty()) *error = path.string() + ": error: " + problem;
  return problem.empty();
}

bool ReadRecords(const fs::path& path, RecordDigest* records, std::string* error) {
  const std::string unreadable = path.string() + ": error: cannot read it (missing or unreadable)";
  try {
    JsonLineReader reader(path.string(), false);
    std::string_view line;
    bool complete = false;
    while (reader.NextLine(&line, &complete)) {
      if (!complete && !line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
      const std::string where = path.string() + ":" + std::to_string(reader.line()) + ": error: ";
      const std::string problem = AddRecord(line, records);
      if (!problem.empty()) {
        *error = where + problem;
        return false;
      }
    }
  } catch (const JsonLineError& e) {
    *error = e.line() == 0
                 ? unreadable
                 : path.string() + ":" + std::to_string(e.line()) + ": error: " + e.reason();
    return false;
  }
  return true;
}

void ReadTrees(const fs::path& dir, ReportInputs* in) {
  for (const fs::path& file : SortedFiles(dir)) {
    const std::string ext = file.extension().string(), kind = file.stem().string();
    if (ext != ".svg" && ext != ".dot") continue;
    std::string text;
    if (!ReadFile(file, &text)) {
      in->warnings.push_back("cannot read " + file.string());
      continue;
    }
    (ext == ".svg" ? in->failure_trees : in->failure_tree_dots)[kind] = text;
  }
}

void ReadSnapshots(const fs::path& dir, ReportInputs* in) {
  std::vector<std::string> outcomes;
  std::map<std::string, ReportSnapshot> by_outcome;
  std::string text;
  if (ReadFile(dir / "index.json", &text)) {
    const json index =
        JsonNestsAtMost(text) ? json::parse(text, nullptr, false) : json(json::value_t::discarded);
    if (!index.is_array())
      in->warnings.push_back((dir / "index.json").string() +
                             " is not a JSON array; captions lack trials");
    for (const json& e : index.is_array() ? index : json::array()) {
      const std::string outcome = Str(e, "outcome");
      if (outcome.empty() || by_outcome.count(outcome)) continue;
      outcomes.push_back(outcome);
      const json& trial = Get(e, "trial");
      by_outcome[outcome] = {outcome, trial.is_number_integer() ? trial.get<int>() : -1,
                             Str(e, "policy"), "", ""};
    }
  }
  std::vector<std::string> unindexed;
  for (const fs::path& file : SortedFiles(dir)) {
    const std::string name = file.filename().string();
    for (const std::string suffix : {"-overview.png", "-closeup.png"}) {
      if (name.size() <= suffix.size() || !name.ends_with(suffix)) continue;
      const std::string outcome = name.substr(0, name.size() - suffix.size());
      if (!by_outcome.count(outcome)) unindexed.push_back(outcome);
      ReportSnapshot& s = by_outcome[outcome];
      s.outcome = outcome;
      if (!ReadFile(file, suffix == "-overview.png" ? &s.overview_png : &s.closeup_png)) {
        in->warnings.push_back("cannot read " + file.string());
      }
    }
  }
  std::sort(unindexed.begin(), unindexed.end());
  unindexed.erase(std::unique(unindexed.begin(), unindexed.end()), unindexed.end());
  outcomes.insert(outcomes.end(), unindexed.begin(), unindexed.end());
  for (const std::string& outcome : outcomes) in->snapshots.push_back(by_outcome[outcome]);
}

}  // namespace mend::campaign
