#include "tools/campaign/runner/campaign_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>

#include "core/text_file.h"
#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/campaign/runner/provenance.h"

namespace mend::campaign {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The bytes of a file this program wrote (core::ReadTextFile: regular files only, bounded).
std::string ReadWhole(const std::string& path) {
  core::Parsed<std::string> text =
      core::ReadTextFile(path, core::kMaxRecordFileBytes, core::TextMode::kBytes);
  if (!text.ok()) throw UsageError(path + ": " + text.diagnostics.front().message);
  return std::move(*text.value);
}

// Records read back (--resume, --merge) must have what the runner and the merge use: an object
// with an integer "trial" >= 0, a string "policy" and (results, not timings) a boolean "success".
void CheckRecordShapes(const std::vector<json>& records, const std::string& path,
                       bool results = true) {
  for (size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    const bool ok = r.is_object() && r.contains("trial") && r["trial"].is_number_integer() &&
                    r["trial"].get<long long>() >= 0 &&
                    r["trial"].get<long long>() <= std::numeric_limits<int>::max() &&
                    r.contains("policy") && r["policy"].is_string() &&
                    (!results || (r.contains("success") && r["success"].is_boolean()));
    if (!ok) {
      throw UsageError(path + ":" + std::to_string(i + 1) +
                       ": not a campaign record (an object with an integer \"trial\" >= 0, a "
                       "string \"policy\"" +
                       (results ? " and a boolean \"success\")" : ")"));
    }
  }
}

std::string ReadIfPresent(const std::string& path) {
  return fs::exists(path) ? ReadWhole(path) : std::string();
}

// Refuses `dir` (for `what`: "--resume", "--merge") unless its provenance.json names the build
// and model files `provenance` does.
void CheckProvenance(const std::string& dir, const json& provenance, const std::string& what) {
  const std::string path = dir + "/provenance.json";
  const json found = ReadProvenance(dir);
  if (found.is_null()) {
    throw UsageError(what + ": " + dir +
                     " has no readable provenance.json: it was made by an older mend, or is no "
                     "campaign directory");
  }
  const std::string difference = found.is_object() ? ProvenanceDifference(found, provenance)
                                                   : std::string("the file is not a JSON object");
  if (!difference.empty()) {
    throw UsageError(what + ": " + path + ": made by another build or model (" + difference +
                     "); rerun into a new directory");
  }
}

// Cuts `path` back to its first `keep` bytes (a torn last line).
void Truncate(const std::string& path, uintmax_t keep) {
  if (fs::exists(path) && fs::file_size(path) > keep) fs::resize_file(path, keep);
}

// The length of the complete lines of `text` (up to and including its last newline).
size_t CompleteLength(const std::string& text) {
  const size_t last = text.rfind('\n');
  return last == std::string::npos ? 0 : last + 1;
}

}  // namespace

std::vector<WorkItem> ShardItems(int trials, const std::vector<std::string>& policies, int index,
                                 int count) {
  std::vector<WorkItem> items;
  for (int t = index; t < trials; t += count) {
    for (const std::string& policy : policies) items.push_back({t, policy});
  }
  return items;
}

std::vector<json> PrepareCampaignDir(const std::string& dir, const std::string& config_text,
                                     const std::string& shard, const json& provenance,
                                     bool resume) {
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    throw UsageError("--out " + dir + ": exists and is not a directory");
  }
  const std::string results = dir + "/results.jsonl", timing = dir + "/timing.jsonl";
  if (resume) {
    if (!fs::exists(dir + "/config.toml")) {
      throw UsageError("--resume: " + dir + " holds no campaign (no config.toml)");
    }
    if (ReadWhole(dir + "/config.toml") != config_text) {
      throw UsageError("--resume: " + dir +
                       "/config.toml is another campaign's config (the config, --trials, --seed "
                       "and --policy must be those of the run being resumed)");
    }
    if (ReadIfPresent(dir + "/shard.txt") != shard) {
      throw UsageError("--resume: " + dir + " was run as another shard");
    }
    CheckProvenance(dir, provenance, "--resume");
    if (!fs::exists(results)) return {};
    const std::string text = ReadWhole(results);  // read once: truncated, then parsed
    Truncate(results, CompleteLength(text));
    std::vector<json> done = ParseJsonLines(text, results, true);
    CheckRecordShapes(done, results);
    const std::string timing_text = ReadIfPresent(timing);
    Truncate(timing, CompleteLength(timing_text));
    return done;
  }
  if (fs::exists(results) && fs::file_size(results) > 0) {
    throw UsageError("--out " + dir +
                     ": already holds a campaign's results; use --resume to continue it, or "
                     "another directory");
  }
  fs::create_directories(dir, ec);
  if (ec) throw UsageError("--out " + dir + ": cannot create the directory: " + ec.message());
  for (const char* stale : {"summary.json", "report.html", "results.jsonl", "timing.jsonl"}) {
    fs::remove(dir + "/" + stale, ec);
  }
  fs::remove_all(dir + "/trees", ec);
  fs::remove_all(dir + "/snapshots", ec);
  WriteFileAtomically(dir + "/config.toml", config_text);
  WriteFileAtomically(dir + "/provenance.json", provenance.dump(2) + "\n");
  if (shard.empty()) {
    fs::remove(dir + "/shard.txt", ec);
  } else {
    WriteFileAtomically(dir + "/shard.txt", shard);
  }
  return {};
}

RecordWriter::RecordWriter(const std::string& dir) {
  results_ = std::fopen((dir + "/results.jsonl").c_str(), "ab");
  timing_ = std::fopen((dir + "/timing.jsonl").c_str(), "ab");
  if (!results_ || !timing_) throw UsageError(dir + ": cannot open results.jsonl for writing");
}

RecordWriter::~RecordWriter() {
  if (results_) std::fclose(results_);
  if (timing_) std::fclose(timing_);
}

void RecordWriter::Append(const json& record, double wall_time_s) {
  const std::string line = record.dump() + "\n";
  json timing = {
      {"trial", record["trial"]}, {"policy", record["policy"]}, {"wall_time_s", wall_time_s}};
  const std::string timing_line = timing.dump() + "\n";
  if (std::fwrite(line.data(), 1, line.size(), results_) != line.size() ||
      std::fflush(results_) != 0) {
    throw UsageError("results.jsonl: write failed (disk full?)");
  }
  fdatasync(fileno(results_));
  std::fwrite(timing_line.data(), 1, timing_line.size(), timing_);
  std::fflush(timing_);
}

std::vector<json> MergeShards(const std::vector<std::string>& shards, const std::string& out,
                              const std::string& data_dir, std::string* config_text) {
  if (shards.empty()) throw UsageError("--merge: name at least one shard directory");
  std::vector<json> records, timings;
  for (const std::string& shard : shards) {
    const std::string text = ReadWhole(shard + "/config.toml");
    if (config_text->empty()) *config_text = text;
    if (text != *config_text) {
      throw UsageError("--merge: " + shard + "/config.toml differs from " + shards.front() +
                       "/config.toml: the shards are of different campaigns");
    }
    std::vector<json> shard_records = ReadJsonLines(shard + "/results.jsonl", false);
    CheckRecordShapes(shard_records, shard + "/results.jsonl");
    for (json& r : shard_records) records.push_back(std::move(r));
    if (fs::exists(shard + "/timing.jsonl")) {
      std::vector<json> shard_timings = ReadJsonLines(shard + "/timing.jsonl", true);
      CheckRecordShapes(shard_timings, shard + "/timing.jsonl", /*results=*/false);
      for (json& t : shard_timings) timings.push_back(std::move(t));
    }
  }
  std::vector<ConfigError> errors;
  std::optional<CampaignConfig> config = ParseCampaignConfig(*config_text, "config.toml", &errors);
  if (!config) throw UsageError("--merge: " + shards.front() + "/config.toml does not parse");
  const json provenance = CampaignProvenance(*config, data_dir);
  for (const std::string& shard : shards) CheckProvenance(shard, provenance, "--merge");
  std::map<std::string, int> order;
  for (size_t i = 0; i < config->policies.size(); ++i) order[config->policies[i]] = int(i);
  const auto key = [&](const json& r) {
    return std::make_pair(r["trial"].get<int>(), order[r["policy"].get<std::string>()]);
  };
  const auto by_key = [&](const json& a, const json& b) { return key(a) < key(b); };
  std::stable_sort(records.begin(), records.end(), by_key);
  std::stable_sort(timings.begin(), timings.end(), by_key);
  for (size_t i = 1; i < records.size(); ++i) {
    if (key(records[i]) == key(records[i - 1])) {
      throw UsageError("--merge: trial " + records[i]["trial"].dump() + " under policy " +
                       records[i]["policy"].get<std::string>() + " is in two shards");
    }
  }
  PrepareCampaignDir(out, *config_text, "", provenance, false);
  std::string results, timing;
  for (const json& r : records) results += r.dump() + "\n";
  for (const json& t : timings) timing += t.dump() + "\n";
  WriteFileAtomically(out + "/results.jsonl", results);
  WriteFileAtomically(out + "/timing.jsonl", timing);
  return records;
}

}  // namespace mend::campaign
