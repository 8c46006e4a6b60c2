#include "tools/campaign/falsify/falsify_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "core/text_file.h"
#include "render/image_io.h"
#include "sim/errors/random_stream.h"
#include "tools/campaign/config/canonical_toml.h"
#include "tools/campaign/external/policy_connection.h"
#include "tools/campaign/falsify/failure_modes.h"
#include "tools/campaign/falsify/falsify_lines.h"
#include "tools/campaign/falsify/falsify_modes_json.h"
#include "tools/campaign/falsify/falsify_shards.h"
#include "tools/campaign/falsify/trial_score.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/campaign/pictures/failure_tree_files.h"
#include "tools/campaign/pictures/outcome_pictures.h"
#include "tools/campaign/report/falsify_report.h"
#include "tools/campaign/runner/campaign_dir.h"
#include "tools/campaign/runner/campaign_trial.h"
#include "tools/campaign/runner/indexed_runner.h"
#include "tools/campaign/runner/provenance.h"
#include "tools/campaign/trial/true_causes.h"

namespace mend::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Appends `text` to `path` and makes it durable before returning.
void AppendDurably(const std::string& path, const std::string& text) {
  std::FILE* file = std::fopen(path.c_str(), "ab");
  if (!file) throw UsageError(path + ": cannot open for appending");
  const bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size() &&
                  std::fflush(file) == 0 && ::fsync(fileno(file)) == 0;
  std::fclose(file);
  if (!ok) throw UsageError(path + ": cannot write (disk full?)");
}

// Where external policies' stderr goes: DIR/policies, or a shard task's own folder in it
// (tasks may run at once).
std::string PolicyLogDir(const FalsifyRunOptions& options) {
  if (options.shard < 0) return options.out_dir + "/policies";
  return options.out_dir + "/policies/shard-" + std::to_string(options.shard) + "-of-" +
         std::to_string(options.shards);
}

// One trial of the search run under `policy`: its falsify.jsonl line.
json RunSearchTrial(const CampaignConfig& config, const LatentSpace& space,
                    const FalsifySettings& settings, const std::string& policy, int index,
                    int iteration, const Latent& z, const std::optional<double>& weight,
                    const FalsifyRunOptions& options, const core::Knowledge& knowledge,
                    const recovery::OutcomeModels* models) {
  const uint64_t seed = sim::TrialSeed(config.seed, static_cast<uint64_t>(index));
  const WorldSample sample = LatentWorld(config, space, index, seed, z);
  CampaignTrial trial = RunCampaignTrial(config, sample, policy, options.data_dir, knowledge,
                                         models, {}, {}, PolicyLogDir(options));
  const TrialScore score = ScoreTrial(trial.record, trial.run ? &trial.run->result.score : nullptr,
                                      config.budget, knowledge.kb, settings.include_constraints);
  return {{"trial", index},
          {"iteration", iteration},
          {"latent", LatentToJson(space, z)},
          {"weight", weight ? json(*weight) : json(nullptr)},
          {"score", score.score},
          {"objective", score.objective},
          {"counterexample", score.counterexample},
          {"constraint", score.constraint},
          {"record", std::move(trial.record)}};
}

void PrepareDir(const std::string& dir, const CampaignConfig& config,
                const FalsifySettings& settings, const std::string& data_dir, bool resume) {
  const std::string toml = CanonicalToml(config);
  json wanted = settings.ToJson();
  wanted.erase("compare");  // --compare only changes the end: a resume may add it
  const json provenance = CampaignProvenance(config, data_dir);
  if (!resume) {
    if (fs::exists(dir + "/falsify.jsonl")) {
      throw UsageError("--out " + dir +
                       ": already holds a search; use --resume to continue it, or another "
                       "directory");
    }
    WriteFileAtomically(dir + "/config.toml", toml);
    WriteFileAtomically(dir + "/falsify.json", wanted.dump(2) + "\n");
    WriteFileAtomically(dir + "/provenance.json", provenance.dump(2) + "\n");
    return;
  }
  if (!fs::exists(dir + "/falsify.json") || !fs::exists(dir + "/config.toml")) {
    throw UsageError("--resume: " + dir + " holds no search (no falsify.json)");
  }
  const core::Parsed<std::string> found_toml =
      core::ReadTextFile(dir + "/config.toml", core::kMaxConfigFileBytes, core::TextMode::kBytes);
  if (!found_toml.ok() || *found_toml.value != toml) {
    throw UsageError("--resume: " + dir + "/config.toml is another config than this one");
  }
  json found = ReadFalsifySettings(dir).ToJson();
  found.erase("compare");
  if (found != wanted) {
    throw UsageError("--resume: " + dir + "/falsify.json holds other settings: " + found.dump() +
                     ", not " + wanted.dump());
  }
  const std::string difference = ProvenanceDifference(ReadProvenance(dir), provenance);
  if (!difference.empty()) {
    throw UsageError("--resume: " + dir + " was searched by another build or model: " + difference);
  }
}

// The recorded lines, grouped by iteration in order, checked to be numbered 0, 1, ...
std::vector<std::vector<json>> RecordedIterations(const std::string& path) {
  std::vector<std::vector<json>> iterations;
  if (!fs::exists(path)) return iterations;
  int next = 0;
  for (json& line : ReadJsonLines(path, true)) {
    const std::string at = path + ":" + std::to_string(next + 1) + ": ";
    if (!line.is_object() || !line.contains("trial") || !line["trial"].is_number_integer() ||
        line["trial"].get<int>() != next) {
      throw UsageError(at + "not the search's line (trial " + std::to_string(next) + " expected)");
    }
    const std::string problem = SearchLineProblem(line);
    if (!problem.empty()) throw UsageError(at + problem);
    const int iteration = line["iteration"].get<int>();
    if (iteration == static_cast<int>(iterations.size())) iterations.emplace_back();
    if (iteration != static_cast<int>(iterations.size()) - 1) {
      throw UsageError(at + "iteration out of order");
    }
    iterations.back().push_back(std::move(line));
    ++next;
  }
  return iterations;
}

// Whether the recorded lines are exactly the worlds `batch` proposes.
bool Matches(const std::vector<json>& lines, const std::vector<Latent>& batch,
             const LatentSpace& space) {
  if (lines.size() != batch.size()) return false;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!SameWorld(lines[i], batch[i], space)) return false;
  }
  return true;
}

// The representative trial of each mode replayed twice: as its replay command runs it, which
// must give the recorded record (the tree comes from this run), and with its snapshot at the first
// failure (rendering there may change what follows, not the moment it shows). Returns whether
// each replay gave the recorded record.
std::vector<bool> RenderModes(const CampaignConfig& config, const FalsifySettings& settings,
                              const LatentSpace& space, const std::vector<FailureMode>& modes,
                              const std::vector<SearchedTrial>& trials,
                              const FalsifyRunOptions& options, const core::Knowledge& knowledge,
                              const recovery::OutcomeModels* models) {
  std::vector<char> same(modes.size(), 0);
  fs::create_directories(options.out_dir + "/modes");
  const std::string logs = options.out_dir + "/policies";
  RunIndexed(
      static_cast<int>(modes.size()), ClampJobs(options.jobs, int(modes.size())), [&](int m) {
        const SearchedTrial& t = trials[modes[m].representative];
        const WorldSample sample =
            LatentWorld(config, space, t.index,
                        sim::TrialSeed(config.seed, static_cast<uint64_t>(t.index)), t.z);
        const std::string base = options.out_dir + "/modes/" + modes[m].id;
        const CampaignTrial plain = RunCampaignTrial(
            config, sample, settings.policy, options.data_dir, knowledge, models, {}, {}, logs);
        same[m] = plain.record == t.record;
        if (plain.run) {
          for (const recovery::RecoveryEpisode& episode : plain.run->episodes) {
            if (!episode.chosen) continue;
            WriteFailureTreeFiles(episode.tree, &*episode.chosen, base + "-tree.dot");
            break;
          }
        }
        const json& failures = t.record.at("failures");
        if (failures.empty()) return;
        SnapshotAtFailure snapshot(failures[0].at("node").get<int>());
        const sim::StepHook hook = [&](sim::World& world) { snapshot.SetWorld(&world); };
        RunCampaignTrial(config, sample, settings.policy, options.data_dir, knowledge, models,
                         {&snapshot}, hook, logs);
        if (snapshot.taken()) {
          render::WritePngAtomic(base + "-overview.png", snapshot.pictures().overview);
          render::WritePngAtomic(base + "-closeup.png", snapshot.pictures().closeup);
        }
      });
  CloseThreadConnections();
  return {same.begin(), same.end()};
}

// Every trial of the search replayed under `policy`: DIR/compare.jsonl, and the lines.
std::vector<json> ReplayAll(const CampaignConfig& config, const FalsifySettings& settings,
                            const LatentSpace& space, const std::vector<SearchedTrial>& trials,
                            const FalsifyRunOptions& options, const core::Knowledge& knowledge,
                            const recovery::OutcomeModels* models) {
  std::vector<json> lines(trials.size());
  RunIndexed(
      static_cast<int>(trials.size()), ClampJobs(options.jobs, int(trials.size())),
      [&](int i) {
        lines[i] = RunSearchTrial(config, space, settings, settings.compare, trials[i].index, -1,
                                  trials[i].z, std::nullopt, options, knowledge, models);
        lines[i].erase("iteration");
        lines[i].erase("weight");
        lines[i].erase("latent");
      },
      options.stop);
  CloseThreadConnections();
  for (const json& line : lines) {
    if (line.is_null()) return {};  // interrupted: compare.jsonl is written whole or not at all
  }
  WriteFileAtomically(options.out_dir + "/compare.jsonl", LinesText(lines));
  return lines;
}

}  // namespace

json FalsifySettings::ToJson() const {
  return {{"method", search.method},
          {"budget", search.budget},
          {"seed", search.seed},
          {"policy", policy},
          {"include_constraints", include_constraints},
          {"compare", compare},
          {"ce",
           {{"samples", search.ce_samples},
            {"elite", search.elite},
            {"smoothing", search.fit.smoothing},
            {"correlated", search.fit.correlated},
            {"shrinkage", search.fit.shrinkage},
            {"min_sigma", search.fit.min_sigma}}},
          {"ams",
           {{"particles", search.particles},
            {"kill", search.kill},
            {"steps", search.steps},
            {"rho", search.rho}}}};
}

FalsifySettings FalsifySettings::FromJson(const json& j, const std::string& path) {
  try {
    FalsifySettings s;
    s.search.method = j.at("method");
    s.search.budget = j.at("budget");
    s.search.seed = j.at("seed");
    s.policy = j.at("policy");
    s.include_constraints = j.at("include_constraints");
    s.compare = j.value("compare", "");
    const json& ce = j.at("ce");
    s.search.ce_samples = ce.at("samples");
    s.search.elite = ce.at("elite");
    s.search.fit.smoothing = ce.at("smoothing");
    s.search.fit.correlated = ce.at("correlated");
    s.search.fit.shrinkage = ce.at("shrinkage");
    s.search.fit.min_sigma = ce.at("min_sigma");
    const json& ams = j.at("ams");
    s.search.particles = ams.at("particles");
    s.search.kill = ams.at("kill");
    s.search.steps = ams.at("steps");
    s.search.rho = ams.at("rho");
    return s;
  } catch (const json::exception& e) {
    throw UsageError(path + ": not a search's settings: " + e.what());
  }
}

FalsifySettings ReadFalsifySettings(const std::string& dir) {
  const std::string path = dir + "/falsify.json";
  const core::Parsed<std::string> file = core::ReadTextFile(path, core::kMaxConfigFileBytes);
  if (!file.ok()) throw UsageError(path + ": cannot read the search's settings");
  json j;
  try {
    j = json::parse(*file.value);
  } catch (const json::exception& e) {
    throw UsageError(path + ": not JSON: " + e.what());
  }
  return FalsifySettings::FromJson(j, path);
}

CampaignConfig FalsifyConfig(const std::string& dir) {
  std::vector<ConfigError> errors;
  std::optional<CampaignConfig> config = LoadCampaignConfig(dir + "/config.toml", &errors);
  if (!config) {
    std::string text = dir + "/config.toml: not a search's config";
    for (const ConfigError& e : errors) text += "\n" + e.ToString();
    throw UsageError(text);
  }
  return *config;
}

FalsifyResult RunFalsify(const CampaignConfig& config, const FalsifySettings& settings,
                         const FalsifyRunOptions& options, const core::Knowledge& knowledge,
                         const recovery::OutcomeModels* models) {
  const bool shard_task = options.shard >= 0;
  std::unique_ptr<CampaignDirClaim> claim;  // a shard task writes its own file only: no lock
  if (!shard_task) {
    claim = ClaimCampaignDir("--out", options.out_dir,
                             options.resume ? Claim::kExisting : Claim::kCreate);
  }
  PrepareDir(options.out_dir, config, settings, options.data_dir, options.resume || shard_task);
  if (claim) claim->Keep();
  if (!config.external_policies.empty()) fs::create_directories(PolicyLogDir(options));

  const LatentSpace space = LatentSpace::Of(config);
  const std::unique_ptr<Search> search = MakeSearch(space, settings.search);
  const std::string jsonl = options.out_dir + "/falsify.jsonl";
  std::vector<std::vector<json>> recorded = RecordedIterations(jsonl);
  std::vector<json> lines, progress;
  FalsifyProgress report;
  report.budget = settings.search.budget;
  double search_s = 0, trials_s = 0, tasks_s = 0;  // tasks_s: sharded trials, in their tasks
  const Clock::time_point started = Clock::now();
  bool interrupted = false, truncated = false;
  std::mutex mutex;
  FalsifyResult result;
  for (int iteration = 0; report.done < settings.search.budget; ++iteration) {
    Clock::time_point t0 = Clock::now();
    const std::vector<Latent> batch = search->Propose(settings.search.budget - report.done);
    const std::vector<std::optional<double>> weights = search->LastWeights();
    search_s += Seconds(t0);
    if (batch.empty()) break;
    // the trials at `positions` of this iteration; a null line for each that did not run (SIGINT)
    const auto run = [&](const std::vector<int>& positions) {
      std::vector<json> out(positions.size());
      int finished = 0;
      const Clock::time_point begun = Clock::now();
      RunIndexed(
          static_cast<int>(positions.size()), ClampJobs(options.jobs, int(positions.size())),
          [&](int k) {
            const int i = positions[k];
            json line = RunSearchTrial(config, space, settings, settings.policy, report.done + i,
                                       iteration, batch[i], weights[i], options, knowledge, models);
            std::lock_guard<std::mutex> lock(mutex);
            FalsifyProgress now = report;
            now.done += ++finished;
            now.iteration = iteration;
            report.counterexamples += line.at("counterexample").get<bool>();
            now.counterexamples = report.counterexamples;
            now.elapsed_s = Seconds(started);
            out[k] = std::move(line);
            if (options.progress) options.progress(now);
          },
          options.stop);
      trials_s += Seconds(begun);
      return out;
    };
    const auto whole = [](const std::vector<json>& out) {
      return std::none_of(out.begin(), out.end(), [](const json& l) { return l.is_null(); });
    };
    std::vector<json> done;
    if (iteration < static_cast<int>(recorded.size()) &&
        Matches(recorded[iteration], batch, space)) {
      done = std::move(recorded[iteration]);
      for (const json& line : done) report.counterexamples += line.at("counterexample").get<bool>();
    } else {
      const bool torn = iteration < static_cast<int>(recorded.size());
      // a kill within this iteration's append: its lines go, the whole iteration runs again
      if (torn && (iteration + 1 < static_cast<int>(recorded.size()) ||
                   recorded[iteration].size() >= batch.size())) {
        throw UsageError("--resume: " + jsonl + " iteration " + std::to_string(iteration) +
                         " is not the worlds this search proposes (another build?)");
      }
      const int size = static_cast<int>(batch.size());
      if (shard_task) {  // run this task's part of the iteration into its file, and stop
        const ShardOfIteration shard{iteration, options.shard, options.shards, report.done, size};
        result.shard_file = shard.Path(options.out_dir);
        result.trials = report.done;
        if (const auto found = ReadShardFile(options.out_dir, shard, batch, space)) {
          result.shard_existed = true;
          result.shard_trials = static_cast<int>(found->size());
          return result;
        }
        std::vector<json> out = run(shard.Positions());
        CloseThreadConnections();
        result.interrupted = !whole(out);
        if (result.interrupted) return result;
        WriteShardFile(options.out_dir, shard, out, trials_s);
        result.shard_trials = static_cast<int>(out.size());
        return result;
      }
      std::vector<json> out;
      if (options.shards > 0) {
        std::optional<std::vector<json>> joined =
            JoinShardFiles(options.out_dir, iteration, options.shards, report.done, batch, space,
                           &result.missing_shards, &tasks_s);
        if (!joined) {
          result.waiting = iteration;
          break;
        }
        out = std::move(*joined);
      } else {
        std::vector<int> all(batch.size());
        for (int i = 0; i < size; ++i) all[i] = i;
        out = run(all);
        if (!whole(out)) {
          interrupted = true;  // the iteration's trials are dropped; --resume runs it again
          break;
        }
      }
      if (torn && !truncated) {
        WriteFileAtomically(jsonl, LinesText(lines));
        truncated = true;
      }
      AppendDurably(jsonl, LinesText(out));
      RemoveShardFiles(options.out_dir, iteration);  // a sharded one's, or any a task left
      done = std::move(out);
    }
    std::vector<Observed> observed;
    for (const json& line : done) {
      std::string error;
      const std::optional<Latent> z = LatentFromJson(space, line.at("latent"), &error);
      observed.push_back({*z, line.at("objective").get<double>()});
    }
    t0 = Clock::now();
    search->Observe(observed);
    json step = search->Progress();
    search_s += Seconds(t0);
    step["iteration"] = iteration;
    step["first_trial"] = report.done;
    progress.push_back(step);
    for (json& line : done) lines.push_back(std::move(line));
    report.done = static_cast<int>(lines.size());
    if (!shard_task) {
      WriteFileAtomically(options.out_dir + "/iterations.jsonl", LinesText(progress));
    }
  }
  CloseThreadConnections();
  result.trials = report.done;
  result.interrupted = interrupted || (options.stop && options.stop->load());
  // a shard task with nothing left to run, or the coordinator waiting for its shards
  if (shard_task || result.waiting) return result;
  if (result.interrupted) return result;

  // the end: modes, estimates, pictures, the comparison, modes.json and the report
  const Clock::time_point t0 = Clock::now();
  std::vector<SearchedTrial> trials;
  for (const json& line : lines) {
    std::string error;
    trials.push_back({line.at("trial").get<int>(),
                      *LatentFromJson(space, line.at("latent"), &error), line.at("record"),
                      line.at("counterexample").get<bool>()});
  }
  const std::vector<FailureMode> modes = ClusterFailureModes(config, space, trials);
  ModesInput input{config, settings, space, trials, lines, modes, *search, {}, {}, {}, {}};
  input.out_dir = options.out_dir;
  input.replay_command = options.replay_command;
  search_s += Seconds(t0);
  if (options.pictures) {
    input.replay_matches =
        RenderModes(config, settings, space, modes, trials, options, knowledge, models);
  }
  if (!settings.compare.empty()) {
    input.compare = ReplayAll(config, settings, space, trials, options, knowledge, models);
    if (options.stop && options.stop->load()) {  // SIGINT within the replays: no modes.json
      result.interrupted = true;
      return result;
    }
  }
  const Clock::time_point t1 = Clock::now();
  result.modes = ModesJson(input);
  search_s += Seconds(t1);
  WriteFileAtomically(options.out_dir + "/modes.json", result.modes.dump(2) + "\n");
  WriteFileAtomically(
      options.out_dir + "/timing.json",
      json{{"trials_s", trials_s + tasks_s},
           {"search_s", search_s},
           {"overhead", trials_s + tasks_s > 0 ? search_s / (trials_s + tasks_s) : 0.0},
           {"shards", options.shards},
           {"note",
            "this run's wall time only (a resumed run's earlier trials are not "
            "counted); with shards, trials_s sums the wall time of the tasks "
            "joined by this run, each running its part; search_s: proposing, "
            "fitting, weighting, clustering and estimating"}}
              .dump(2) +
          "\n");
  std::string error;
  if (!WriteFalsifyReport(options.out_dir, &error)) throw UsageError(error);
  return result;
}

FalsifyReplay ReplayFalsifyTrial(const CampaignConfig& config, const std::string& dir, int trial,
                                 const std::string& policy, const std::string& data_dir,
                                 const core::Knowledge& knowledge,
                                 const recovery::OutcomeModels* models,
                                 const std::vector<core::ExecutiveObserver*>& observers,
                                 const sim::StepHook& step_hook) {
  const std::string path = dir + "/falsify.jsonl";
  if (!fs::exists(path)) throw UsageError("--out " + dir + ": holds no falsify.jsonl");
  const std::vector<json> lines = ReadJsonLines(path, true);
  if (trial < 0 || trial >= static_cast<int>(lines.size())) {
    throw UsageError("--replay " + std::to_string(trial) + ": the search has " +
                     std::to_string(lines.size()) + " trials (0.." +
                     std::to_string(static_cast<int>(lines.size()) - 1) + ")");
  }
  const LatentSpace space = LatentSpace::Of(config);
  std::string error;
  const json& line = lines[trial];
  const std::optional<Latent> z = line.is_object() && line.contains("latent")
                                      ? LatentFromJson(space, line.at("latent"), &error)
                                      : (error = "the line has no \"latent\"", std::nullopt);
  if (!z) throw UsageError(path + ":" + std::to_string(trial + 1) + ": " + error);
  const WorldSample sample = LatentWorld(
      config, space, trial, sim::TrialSeed(config.seed, static_cast<uint64_t>(trial)), *z);
  return {RunCampaignTrial(config, sample, policy, data_dir, knowledge, models, observers,
                           step_hook, dir + "/policies")
              .record,
          line.value("record", json())};
}

}  // namespace mend::campaign
