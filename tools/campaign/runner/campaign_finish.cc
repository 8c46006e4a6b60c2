#include "tools/campaign/runner/campaign_finish.h"

#include <filesystem>
#include <map>

#include "render/image_io.h"
#include "tools/campaign/external/policy_connection.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/campaign/pictures/failure_tree_files.h"
#include "tools/campaign/pictures/outcome_pictures.h"
#include "tools/campaign/report/report.h"
#include "tools/campaign/runner/campaign_dir.h"
#include "tools/campaign/runner/campaign_files.h"
#include "tools/campaign/runner/campaign_trial.h"
#include "tools/campaign/runner/indexed_runner.h"
#include "tools/campaign/runner/provenance.h"
#include "tools/campaign/summary/campaign_summary.h"
#include "tools/campaign/trial/true_causes.h"

namespace mend::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// What to replay: the first record (in file order) showing each explanation kind or true
// outcome, and the failure node it shows it at.
struct Replay {
  std::string name;   // the kind or the outcome
  bool tree = false;  // a failure tree (else a snapshot)
  int trial = 0;
  std::string policy;
  int node = -1;
};

// Picks what to replay from the records, read one at a time in file order.
class FirstOfEach {
 public:
  void Add(const json& r) {
    for (const json& f : r.at("failures")) {
      const Replay base{"", false, r.at("trial").get<int>(), r.at("policy").get<std::string>(),
                        f.at("node").get<int>()};
      if (f.at("explanation").is_object()) {
        const std::string kind = f.at("explanation").at("kind");
        if (!trees_.count(kind))
          trees_[kind] = base, trees_[kind].name = kind, trees_[kind].tree = true;
      }
      if (f.at("true_outcome").is_string()) {
        const std::string outcome = f.at("true_outcome");
        if (!snapshots_.count(outcome))
          snapshots_[outcome] = base, snapshots_[outcome].name = outcome;
      }
    }
  }
  // The trees by kind, then the snapshots by outcome.
  std::vector<Replay> Replays() const {
    std::vector<Replay> all;
    for (const auto& [k, r] : trees_) all.push_back(r);
    for (const auto& [k, r] : snapshots_) all.push_back(r);
    return all;
  }

 private:
  std::map<std::string, Replay> trees_, snapshots_;
};

void WriteTree(const PolicyRun& run, const Replay& replay, const std::string& dir) {
  for (const recovery::RecoveryEpisode& episode : run.episodes) {
    if (!episode.chosen || CauseKey(*episode.chosen) != replay.name) continue;
    WriteFailureTreeFiles(episode.tree, &*episode.chosen, dir + "/trees/" + replay.name + ".dot");
    return;
  }
}

void RunReplays(const CampaignConfig& config, const FinishOptions& options,
                const core::Knowledge& knowledge, const recovery::OutcomeModels* models,
                const std::vector<Replay>& replays) {
  json index = json::array();
  std::vector<json> entries(replays.size());
  RunIndexed(static_cast<int>(replays.size()), ClampJobs(options.jobs, int(replays.size())),
             [&](int i) {
               const Replay& replay = replays[i];
               SnapshotAtFailure snapshot(replay.node);
               std::vector<core::ExecutiveObserver*> observers;
               if (!replay.tree) observers.push_back(&snapshot);
               const sim::StepHook hook = [&](sim::World& world) { snapshot.SetWorld(&world); };
               CampaignTrial trial = RunCampaignTrial(
                   config, replay.trial, replay.policy, options.data_dir, knowledge, models,
                   observers, replay.tree ? sim::StepHook() : hook, options.dir + "/policies");
               if (!trial.run) return;
               if (replay.tree) {
                 WriteTree(*trial.run, replay, options.dir);
               } else if (snapshot.taken()) {
                 const std::string base = options.dir + "/snapshots/" + replay.name;
                 render::WritePngAtomic(base + "-overview.png", snapshot.pictures().overview);
                 render::WritePngAtomic(base + "-closeup.png", snapshot.pictures().closeup);
                 entries[i] = {
                     {"outcome", replay.name}, {"trial", replay.trial}, {"policy", replay.policy}};
               }
             });
  CloseThreadConnections();  // the external policies this thread replayed (--jobs 1)
  for (json& entry : entries) {
    if (!entry.is_null()) index.push_back(std::move(entry));
  }
  WriteFileAtomically(options.dir + "/snapshots/index.json", index.dump(2) + "\n");
}

}  // namespace

json FinishCampaign(const CampaignConfig& config, const FinishOptions& options,
                    const core::Knowledge& knowledge, const recovery::OutcomeModels* models) {
  // one pass over results.jsonl, a record at a time: memory does not grow with the campaign
  SummaryAccumulator summariser(config);
  FirstOfEach replays;
  JsonLineReader results(options.dir + "/results.jsonl", false);
  long long held = 0;
  for (json record; results.Next(&record); ++held) {
    summariser.Add(record);
    replays.Add(record);
  }
  json summary = summariser.Finish();
  const json provenance = ReadProvenance(options.dir);
  if (provenance.is_object()) summary["provenance"] = provenance;
  if (held < options.expected_records) {
    summary["incomplete"] = {{"records", held}, {"expected", options.expected_records}};
  }
  WriteFileAtomically(options.dir + "/summary.json", summary.dump(2) + "\n");
  RemovePictures(options.dir);
  if (options.pictures) {
    fs::create_directories(options.dir + "/trees");
    fs::create_directories(options.dir + "/snapshots");
    RunReplays(config, options, knowledge, models, replays.Replays());
  }
  std::string error;
  if (!WriteReport(options.dir, &error)) throw UsageError(error);
  return summary;
}

}  // namespace mend::campaign
