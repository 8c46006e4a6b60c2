#include "tools/campaign/runner/campaign_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <set>

#include "core/text_file.h"
#include "sim/errors/random_stream.h"
#include "tools/campaign/config/canonical_toml.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/campaign/runner/campaign_dir.h"
#include "tools/campaign/runner/provenance.h"

namespace mend::campaign {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The bytes of a file this program wrote (core::ReadTextFile: regular files only, bounded).
std::string ReadWhole(const std::string& path) {
  core::Parsed<std::string> text =
      core::ReadTextFile(path, core::kMaxConfigFileBytes, core::TextMode::kBytes);
  if (!text.ok()) throw UsageError(path + ": " + text.diagnostics.front().message);
  return std::move(*text.value);
}

std::string ReadIfPresent(const std::string& path) {
  return fs::exists(path) ? ReadWhole(path) : std::string();
}

// Records read back (--resume, --merge) must have what the runner and the merge use: an object
// with an integer "trial" >= 0, a string "policy" and (results, not timings) a boolean "success".
void CheckRecordShape(const json& r, const JsonLineReader& reader, bool results = true) {
  const bool ok = r.is_object() && r.contains("trial") && r["trial"].is_number_integer() &&
                  r["trial"].get<long long>() >= 0 &&
                  r["trial"].get<long long>() <= std::numeric_limits<int>::max() &&
                  r.contains("policy") && r["policy"].is_string() &&
                  (!results || (r.contains("success") && r["success"].is_boolean()));
  if (!ok) {
    throw UsageError(reader.path() + ":" + std::to_string(reader.line()) +
                     ": not a campaign record (an object with an integer \"trial\" >= 0, a "
                     "string \"policy\"" +
                     (results ? " and a boolean \"success\")" : ")"));
  }
}

// "trial 3 under mend"
std::string ItemName(const json& record) {
  return "trial " + record["trial"].dump() + " under " + record["policy"].get<std::string>();
}
std::string ItemName(const WorkItem& item) {
  return "trial " + std::to_string(item.trial) + " under " + item.policy;
}

// Refuses `dir` (for `what`: "--resume", "--merge") unless its provenance.json names the build
// and model files `provenance` does.
void CheckProvenance(const std::string& dir, const json& provenance, const std::string& what) {
  const std::string path = dir + "/provenance.json";
  const json found = ReadProvenance(dir);
  if (found.is_null()) {
    if (fs::exists(dir + "/" + kMarkerFileName)) {
      throw UsageError(what + ": " + dir +
                       " has no readable provenance.json: the run that made it stopped before "
                       "its first files were written (a full disk?); run it again without "
                       "--resume");
    }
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

// The length of the complete lines of the file at `path` (up to and including its last
// newline), read backwards from its end; 0 when it is missing.
std::uint64_t CompleteLength(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size == 0) return 0;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return 0;
  char block[65536];
  std::uint64_t end = size;
  std::uint64_t found = 0;
  while (end > 0 && found == 0) {
    const std::uint64_t start = end > sizeof block ? end - sizeof block : 0;
    const size_t n = static_cast<size_t>(end - start);
    if (std::fseek(file, static_cast<long>(start), SEEK_SET) != 0 ||
        std::fread(block, 1, n, file) != n) {
      break;
    }
    for (size_t i = n; i-- > 0;) {
      if (block[i] == '\n') {
        found = start + i + 1;
        break;
      }
    }
    end = start;
  }
  std::fclose(file);
  return found;
}

// Cuts `path` back to its first `keep` bytes (a torn last line).
void Truncate(const std::string& path, std::uint64_t keep) {
  std::error_code ec;
  if (fs::exists(path, ec) && fs::file_size(path, ec) > keep) fs::resize_file(path, keep, ec);
  if (ec) throw UsageError(path + ": cannot cut its torn last line: " + ec.message());
}

// `config_text` parsed (it was written by CanonicalToml).
CampaignConfig ParseWritten(const std::string& config_text, const std::string& path) {
  std::vector<ConfigError> errors;
  std::optional<CampaignConfig> config = ParseCampaignConfig(config_text, path, &errors);
  if (!config) {
    throw UsageError(path + " does not parse" +
                     (errors.empty() ? "" : ": " + errors.front().ToString()));
  }
  return *config;
}

}  // namespace

ShardPlan::ShardPlan(int trials, const std::vector<std::string>& policies, int index, int count)
    : policies_(policies), index_(index), count_(count) {
  const int shard_trials = index < trials ? (trials - index + count - 1) / count : 0;
  size_ = shard_trials * static_cast<int>(policies.size());
}

WorkItem ShardPlan::At(int k) const {
  const int p = static_cast<int>(policies_.size());
  return {index_ + (k / p) * count_, policies_[static_cast<size_t>(k % p)]};
}

std::string ForeignRecordReason(const json& record, const CampaignConfig& config) {
  const long long trial = record["trial"].get<long long>();
  if (trial >= config.trials) {
    return "trial " + std::to_string(trial) + " is not one of the campaign's (0.." +
           std::to_string(config.trials - 1) + ")";
  }
  const std::string& policy = record["policy"].get_ref<const std::string&>();
  if (std::find(config.policies.begin(), config.policies.end(), policy) == config.policies.end()) {
    std::string known;
    for (const std::string& p : config.policies) known += (known.empty() ? "" : ", ") + p;
    return "policy " + core::QuoteInput(policy) + " is not one of the config's (" + known + ")";
  }
  const uint64_t expected = sim::TrialSeed(config.seed, static_cast<uint64_t>(trial));
  const json& seed = record.contains("seed") ? record["seed"] : json();
  if (!seed.is_number_unsigned() || seed.get<uint64_t>() != expected) {
    return "trial " + std::to_string(trial) + " has seed " + seed.dump() + ", not " +
           std::to_string(expected) + " (the trial's seed under campaign seed " +
           std::to_string(config.seed) + "): a record of another campaign";
  }
  return "";
}

int PrepareCampaignDir(const std::string& dir, const CampaignConfig& config, const ShardPlan& plan,
                       const std::string& shard, const json& provenance, bool resume,
                       const std::function<void(const json&)>& on_done) {
  if (!IsCampaignDir(dir)) {
    throw UsageError(dir + ": not claimed as a campaign directory (ClaimCampaignDir)");
  }
  const std::string config_text = CanonicalToml(config);
  const std::string results = dir + "/results.jsonl", timing = dir + "/timing.jsonl";
  if (resume) {
    if (!fs::exists(dir + "/config.toml")) {
      throw UsageError("--resume: " + dir +
                       " holds no campaign's config.toml: the run that made it stopped before "
                       "its first files were written; run it again without --resume");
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
    if (!fs::exists(results)) return 0;
    JsonLineReader reader(results, /*drop_torn=*/true);
    int done = 0;
    for (json record; reader.Next(&record); ++done) {
      CheckRecordShape(record, reader);
      if (done >= plan.size()) {
        throw UsageError("--resume: " + results + " holds more records than the campaign");
      }
      const WorkItem item = plan.At(done);
      if (record["trial"] != item.trial || record["policy"] != item.policy) {
        throw UsageError("--resume: " + results + ":" + std::to_string(reader.line()) +
                         ": expected " + ItemName(item) + "; the file is not this campaign's");
      }
      const std::string foreign = ForeignRecordReason(record, config);
      if (!foreign.empty()) {
        throw UsageError("--resume: " + results + ":" + std::to_string(reader.line()) + ": " +
                         foreign);
      }
      on_done(record);
    }
    // every check passed: only now cut the torn last lines
    Truncate(results, reader.complete_bytes());
    Truncate(timing, CompleteLength(timing));
    return done;
  }
  std::error_code ec;
  if (fs::exists(results, ec) && fs::file_size(results, ec) > 0) {
    throw UsageError("--out " + dir +
                     ": already holds a campaign's results; use --resume to continue it, or "
                     "another directory");
  }
  RemoveOwnOutputs(dir);
  WriteFileAtomically(dir + "/config.toml", config_text);
  WriteFileAtomically(dir + "/provenance.json", provenance.dump(2) + "\n");
  if (!shard.empty()) WriteFileAtomically(dir + "/shard.txt", shard);
  return 0;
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

namespace {

// A file written line by line beside its target and renamed over it by Commit(); removed
// when destroyed uncommitted (a refused merge leaves nothing).
class StagedFile {
 public:
  explicit StagedFile(const std::string& target)
      : target_(target), temp_(target + ".tmp-" + std::to_string(::getpid())) {
    file_ = std::fopen(temp_.c_str(), "wb");
    if (!file_) throw UsageError("cannot write " + temp_ + ": " + std::strerror(errno));
  }
  ~StagedFile() {
    if (file_) std::fclose(file_);
    std::error_code ec;
    if (!committed_) fs::remove(temp_, ec);
  }
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  void Write(const std::string& line) {
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
      throw UsageError("cannot write " + temp_ + ": " + std::strerror(errno) + " (disk full?)");
    }
  }
  void Commit() {
    const bool ok = std::fflush(file_) == 0 && ::fsync(fileno(file_)) == 0;
    const int error = errno;
    std::fclose(file_);
    file_ = nullptr;
    if (!ok) throw UsageError("cannot write " + temp_ + ": " + std::strerror(error));
    std::error_code ec;
    fs::rename(temp_, target_, ec);
    if (ec) throw UsageError("cannot write " + target_ + ": " + ec.message());
    committed_ = true;
  }

 private:
  std::string target_, temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// One shard of a merge: its records read one at a time, each checked as it is read.
struct ShardInput {
  std::string dir;
  int index = 0, count = 1;
  std::unique_ptr<JsonLineReader> reader;
  json head;                    // the record read last, not yet merged
  std::int64_t key = -1;        // its position in the unsharded order: trial * policies + policy
  std::int64_t read = 0;        // records read
  ShardPlan plan{0, {}, 0, 1};  // its items (set once its index and count are known)
};

// The shard "I/N" of `dir` (shard.txt; an unsharded run is 0/1).
std::pair<int, int> ShardOf(const std::string& dir) {
  const std::string text = ReadIfPresent(dir + "/shard.txt");
  if (text.empty()) return {0, 1};
  const size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      const int i = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
      if (0 <= i && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw UsageError("--merge: " + dir + "/shard.txt: expected I/N, found " + core::QuoteInput(text));
}

class Merger {
 public:
  Merger(const CampaignConfig& config, bool allow_partial)
      : config_(config), allow_partial_(allow_partial) {
    for (size_t i = 0; i < config.policies.size(); ++i) order_[config.policies[i]] = int(i);
  }

  std::int64_t Key(const json& r) const {
    return r["trial"].get<std::int64_t>() * std::int64_t(order_.size()) +
           order_.at(r["policy"].get<std::string>());
  }

  // Reads the next record of `s` into its head, checked; false at its end.
  bool Advance(ShardInput* s) {
    const std::int64_t previous = s->key;
    if (!s->reader->Next(&s->head)) {
      if (!allow_partial_ && s->read < s->plan.size()) {
        const WorkItem missing = s->plan.At(int(s->read));
        throw UsageError("--merge: " + s->reader->path() + " holds " + std::to_string(s->read) +
                         " of the shard's " + std::to_string(s->plan.size()) + " records (" +
                         ItemName(missing) +
                         " is missing): resume the shard, or merge it with --allow-partial");
      }
      return false;
    }
    const std::string where =
        "--merge: " + s->reader->path() + ":" + std::to_string(s->reader->line()) + ": ";
    CheckRecordShape(s->head, *s->reader);
    const std::string foreign = ForeignRecordReason(s->head, config_);
    if (!foreign.empty()) throw UsageError(where + foreign);
    const int trial = s->head["trial"].get<int>();
    if (trial % s->count != s->index) {
      throw UsageError(where + "trial " + std::to_string(trial) + " is of shard " +
                       std::to_string(trial % s->count) + "/" + std::to_string(s->count) +
                       ", not of this shard " + std::to_string(s->index) + "/" +
                       std::to_string(s->count));
    }
    s->key = Key(s->head);
    if (s->key <= previous) {
      throw UsageError(where + ItemName(s->head) +
                       (s->key == previous ? " comes twice" : " is out of (trial, policy) order"));
    }
    if (!allow_partial_) {
      const WorkItem expected = s->plan.At(int(s->read));
      if (expected.trial != trial || expected.policy != s->head["policy"]) {
        throw UsageError(where + "expected " + ItemName(expected) + ", found " + ItemName(s->head) +
                         " (" + ItemName(expected) +
                         " is missing; merge with --allow-partial to join what is there)");
      }
    }
    ++s->read;
    return true;
  }

 private:
  const CampaignConfig& config_;
  bool allow_partial_;
  std::map<std::string, int> order_;
};

// Streams the shards' records into `out` in unsharded order; returns how many.
std::int64_t MergeRecords(std::vector<ShardInput>* shards, Merger* merger, StagedFile* out) {
  using Head = std::pair<std::int64_t, size_t>;  // (key, shard)
  std::priority_queue<Head, std::vector<Head>, std::greater<>> heads;
  for (size_t i = 0; i < shards->size(); ++i) {
    if (merger->Advance(&(*shards)[i])) heads.push({(*shards)[i].key, i});
  }
  std::int64_t written = 0;
  while (!heads.empty()) {
    const size_t i = heads.top().second;
    heads.pop();
    ShardInput& s = (*shards)[i];
    out->Write(s.head.dump() + "\n");
    ++written;
    if (merger->Advance(&s)) heads.push({s.key, i});
  }
  return written;
}

// Streams the shards' timing.jsonl (torn last lines dropped) into `out` in unsharded order.
void MergeTimings(const std::vector<std::string>& dirs, const Merger& merger, StagedFile* out) {
  struct Timing {
    std::unique_ptr<JsonLineReader> reader;
    json head;
  };
  std::vector<Timing> inputs;
  using Head = std::pair<std::int64_t, size_t>;
  std::priority_queue<Head, std::vector<Head>, std::greater<>> heads;
  const auto advance = [&](size_t i) {
    Timing& t = inputs[i];
    if (!t.reader->Next(&t.head)) return;
    CheckRecordShape(t.head, *t.reader, /*results=*/false);
    try {
      heads.push({merger.Key(t.head), i});
    } catch (const std::out_of_range&) {
      throw UsageError(t.reader->path() + ":" + std::to_string(t.reader->line()) + ": policy " +
                       core::QuoteInput(t.head["policy"].get<std::string>()) +
                       " is not one of the config's");
    }
  };
  for (const std::string& dir : dirs) {
    if (!fs::exists(dir + "/timing.jsonl")) continue;
    inputs.push_back({std::make_unique<JsonLineReader>(dir + "/timing.jsonl", true), json()});
  }
  for (size_t i = 0; i < inputs.size(); ++i) advance(i);
  while (!heads.empty()) {
    const size_t i = heads.top().second;
    heads.pop();
    out->Write(inputs[i].head.dump() + "\n");
    advance(i);
  }
}

}  // namespace

MergeResult MergeShards(const std::vector<std::string>& dirs, const std::string& out,
                        const std::string& data_dir, bool allow_partial) {
  if (dirs.empty()) throw UsageError("--merge: name at least one shard directory");
  MergeResult result;
  std::error_code ec;
  for (const std::string& dir : dirs) {
    if (fs::equivalent(dir, out, ec)) {
      throw UsageError("--merge: " + dir + " is --out itself; merge into another directory");
    }
    const std::string text = ReadWhole(dir + "/config.toml");
    if (result.config_text.empty()) result.config_text = text;
    if (text != result.config_text) {
      throw UsageError("--merge: " + dir + "/config.toml differs from " + dirs.front() +
                       "/config.toml: the shards are of different campaigns");
    }
  }
  const CampaignConfig config = ParseWritten(result.config_text, dirs.front() + "/config.toml");
  const json provenance = CampaignProvenance(config, data_dir);
  std::vector<ShardInput> shards;
  std::map<int, std::string> seen;  // shard index -> directory
  for (const std::string& dir : dirs) {
    CheckProvenance(dir, provenance, "--merge");
    ShardInput s;
    s.dir = dir;
    std::tie(s.index, s.count) = ShardOf(dir);
    if (!shards.empty() && s.count != shards.front().count) {
      throw UsageError("--merge: " + dir + " is shard " + std::to_string(s.index) + "/" +
                       std::to_string(s.count) + " but " + shards.front().dir + " is of " +
                       std::to_string(shards.front().count) + " shards");
    }
    if (auto [it, added] = seen.emplace(s.index, dir); !added) {
      throw UsageError("--merge: " + dir + " and " + it->second + " are both shard " +
                       std::to_string(s.index) + "/" + std::to_string(s.count));
    }
    s.plan = ShardPlan(config.trials, config.policies, s.index, s.count);
    shards.push_back(std::move(s));
  }
  const int count = shards.front().count;
  for (int i = 0; i < count && !allow_partial; ++i) {
    if (!seen.count(i)) {
      throw UsageError("--merge: shard " + std::to_string(i) + "/" + std::to_string(count) +
                       " is missing (give every shard, or --allow-partial)");
    }
  }
  result.expected = std::int64_t(config.trials) * std::int64_t(config.policies.size());
  if (fs::exists(out + "/results.jsonl", ec) && fs::file_size(out + "/results.jsonl", ec) > 0) {
    throw UsageError("--out " + out +
                     ": already holds a campaign's results; merge into another directory");
  }
  for (ShardInput& s : shards) {
    s.reader = std::make_unique<JsonLineReader>(s.dir + "/results.jsonl", /*drop_torn=*/false);
  }
  Merger merger(config, allow_partial);
  StagedFile results(out + "/results.jsonl"), timing(out + "/timing.jsonl");
  result.records = MergeRecords(&shards, &merger, &results);
  MergeTimings(dirs, merger, &timing);
  const ShardPlan whole(config.trials, config.policies, 0, 1);
  PrepareCampaignDir(out, config, whole, "", provenance, false, {});
  results.Commit();
  timing.Commit();
  return result;
}

}  // namespace mend::campaign
