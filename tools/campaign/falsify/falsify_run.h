// `mend falsify`: a search for the worlds where recovery fails. Runs a Search (search.h) under
// one policy on a config's worlds, writes every trial to DIR/falsify.jsonl as its iteration
// completes, resumes after a kill (the search is told the recorded scores again and must
// propose the recorded worlds), and at the end clusters the counterexamples into modes
// (failure_modes.h), estimates their nominal probabilities, renders each mode's representative
// trial (snapshots, failure tree), replays the counterexamples under a second policy
// (--compare) and writes DIR/modes.json and DIR/report.html.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_RUN_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_RUN_H_

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model.h"
#include "sim/episodes/trial.h"
#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/falsify/search.h"

namespace mend::campaign {

// What a search is: everything that decides its trials (kept in DIR/falsify.json, and checked
// by --resume).
struct FalsifySettings {
  SearchOptions search;
  std::string policy = "mend";
  bool include_constraints = false;
  std::string compare;  // a second policy to replay the counterexamples under; empty: none

  nlohmann::json ToJson() const;
  // The settings of `json` (DIR/falsify.json); throws UsageError naming `path` when it is not.
  static FalsifySettings FromJson(const nlohmann::json& json, const std::string& path);
};

struct FalsifyProgress {
  int done = 0, budget = 0;  // trials
  int iteration = 0;
  int counterexamples = 0;  // so far
  double elapsed_s = 0;
};

struct FalsifyRunOptions {
  std::string out_dir;
  std::string data_dir;  // holds mjcf/
  int jobs = 1;
  bool resume = false;
  bool pictures = true;                                  // each mode's snapshots and failure tree
  const std::atomic<bool>* stop = nullptr;               // set: no new trial starts (SIGINT)
  std::function<void(const FalsifyProgress&)> progress;  // after each trial, serialised
  std::string replay_command;  // how modes.json names a replay: "mend falsify --out DIR"
  // Sharded iterations (falsify_shards.h): `shards` N > 0 and `shard` -1, the coordinator,
  // which joins each iteration's N shard files and waits (returns) at the first that lacks one;
  // `shard` I in 0..N-1, task I, which runs its part of the first iteration falsify.jsonl lacks
  // into its shard file and returns (it needs the directory, takes no lock and writes nothing
  // else).
  int shards = 0;
  int shard = -1;
};

struct FalsifyResult {
  bool interrupted = false;
  int trials = 0;        // in falsify.jsonl
  nlohmann::json modes;  // modes.json (null unless the search ended)
  // the coordinator: the iteration that waits for its shards, and which are missing
  std::optional<int> waiting;
  std::vector<int> missing_shards;
  // a shard task: the file it wrote (or found already written: `shard_existed`), empty when
  // the search needs no more trials; and the trials in it
  std::string shard_file;
  bool shard_existed = false;
  int shard_trials = 0;
};

// Runs (or with options.resume continues) the search `settings` describes on `config` (or, with
// options.shard, one shard of its next iteration). Refuses,
// as UsageError before any simulation, a directory that is not the search's (another config
// or settings, or one that is not mend's) and a falsify.jsonl the search does not reproduce.
FalsifyResult RunFalsify(const CampaignConfig& config, const FalsifySettings& settings,
                         const FalsifyRunOptions& options, const core::Knowledge& knowledge,
                         const recovery::OutcomeModels* models);

// Trial `trial` of the search in `dir` (run on `config`, its config.toml) replayed under
// `policy`: `record` is exactly the record falsify.jsonl holds for it (`recorded`) when the
// policy is the search's. `observers` and `step_hook` watch it. Throws UsageError for a trial
// the search does not have.
struct FalsifyReplay {
  nlohmann::json record;    // the replay's
  nlohmann::json recorded;  // falsify.jsonl's, under the search's policy
};
FalsifyReplay ReplayFalsifyTrial(const CampaignConfig& config, const std::string& dir, int trial,
                                 const std::string& policy, const std::string& data_dir,
                                 const core::Knowledge& knowledge,
                                 const recovery::OutcomeModels* models,
                                 const std::vector<core::ExecutiveObserver*>& observers = {},
                                 const sim::StepHook& step_hook = {});

// DIR/config.toml and DIR/falsify.json of a search directory; throws UsageError when missing.
CampaignConfig FalsifyConfig(const std::string& dir);
FalsifySettings ReadFalsifySettings(const std::string& dir);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_RUN_H_
