// Outcome discovery (`mend discover`): MOVE-HAND-TO-GRASP run many times in physics under
// sampled errors, each failure labelled with what really happened and every test of the
// outcome model read in that state, so the model (thesis Fig 5.2, 5.4) can be checked against
// physics. Trial i is a pure function of (seed, i); the records do not depend on the number of
// worker threads.
//
// The sampled worlds come from a campaign config (bench/campaigns/discover-mhtg.toml by
// default: the rock's pose and size, the servo errors at MOVE-HAND-TO-GRASP's descent, the
// background servo and potentiometer errors, the camera calibration offsets), drawn as a
// campaign draws them (tools/campaign/trial/world_sampler.h).
#ifndef MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_H_
#define MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_H_

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/knowledge_loader.h"
#include "recovery/bayes_outcome_analysis.h"
#include "recovery/outcome_model.h"
#include "sim/episodes/trial.h"
#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/discovery/outcome_discovery_handler.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign {

// The distributions of `config`, as canonical TOML (for reports).
std::string DiscoveryDistributions(const CampaignConfig& config);

// What trial `index` of a discovery run drew.
struct DiscoverySample {
  int index = 0;
  uint64_t trial_seed = 0;  // sim::TrialSeed(seed, index): the trial's own seed
  WorldSample world;
  std::string servo_kind;  // the servo injection that happened ("none": none did)
};

// The draws of trial `index` of `config`.
DiscoverySample SampleDiscoveryTrial(const CampaignConfig& config, int index);

// One trial's result.
struct DiscoveryRecord {
  DiscoverySample sample;
  // "action-failed" (MOA ran), "no-failure", "not-executed" (the action failed before it
  // moved), "other-failure" (the plan ended before the action), "simulation-fault", "error"
  // (an exception: `failure` says which)
  std::string kind;
  DiscoveryObservation observation;  // its snapshot is moved out into the campaign's
  std::string fault;                 // the simulation fault, if any
};

// Runs one trial of `sample` with the knowledge and `model` (whose action is the plan's
// MOVE-HAND-TO-GRASP). Never throws for a task or simulation failure; an exception of the
// trial is recorded as kind "error".
DiscoveryRecord RunDiscoveryTrial(const CampaignConfig& config, const DiscoverySample& sample,
                                  const std::string& data_dir, const core::Knowledge& knowledge,
                                  const recovery::OutcomeModel& model,
                                  const SnapshotWanted& snapshot_wanted = {},
                                  const recovery::OutcomeModels* chain = nullptr,
                                  const std::optional<recovery::BayesOptions>& bayes = {},
                                  const std::vector<std::string>& probes = {});

struct DiscoveryOptions {
  CampaignConfig config;  // the worlds (its trials and seed: the run's)
  int jobs = 1;           // worker threads, each with its own sim::World and GL context
  std::string data_dir;   // holds mjcf/
  bool snapshots = true;  // render one overview image per kind of uncatalogued state
  // With models: also run MEND's whole chain (FRA, DECIDER, MOA) on each failure (policy mend)
  const recovery::OutcomeModels* chain = nullptr;
  // Set: MOA (alone and in the chain) is the probabilistic one (policies moa-bayes, mend-bayes)
  std::optional<recovery::BayesOptions> bayes;
  // Information-gathering probes read from each failure state after the model's tests
  // (core/actions/outcome_probes.h): what the search for a separating test measures
  std::vector<std::string> probes;
  // Called after each trial, serialised, with the number done (progress reports).
  std::function<void(int done, int total)> progress;
};

// The overview image of the first trial (lowest index) showing a kind of uncatalogued state.
struct DiscoverySnapshot {
  int trial = 0;
  render::CameraImage image;
};

struct DiscoveryCampaign {
  std::vector<DiscoveryRecord> records;                // by trial index
  std::map<std::string, DiscoverySnapshot> snapshots;  // UncataloguedKind -> first image
};

// Runs trials 0..trials-1 on `options.jobs` threads. Deterministic: the records and the
// snapshots' trials do not depend on the number of threads.
DiscoveryCampaign RunDiscovery(const DiscoveryOptions& options, const core::Knowledge& knowledge,
                               const recovery::OutcomeModel& model);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_H_
