#include "tools/campaign/discovery/outcome_discovery.h"

#include <cmath>
#include <exception>
#include <mutex>
#include <random>

#include "tools/campaign/config/canonical_toml.h"
#include "tools/campaign/runner/indexed_runner.h"

namespace mend::campaign {

std::string DiscoveryDistributions(const CampaignConfig& config) {
  return "From " + config.path + " (every draw of trial i from sim::TrialSeed(seed, i)):\n" +
         CanonicalToml(config);
}

DiscoverySample SampleDiscoveryTrial(const CampaignConfig& config, int index) {
  DiscoverySample s;
  s.index = index;
  s.world = SampleWorld(config, index);
  s.trial_seed = s.world.seed;
  s.servo_kind = s.world.injections.empty() ? "none" : s.world.injections.front().name;
  return s;
}

DiscoveryRecord RunDiscoveryTrial(const CampaignConfig& config, const DiscoverySample& sample,
                                  const std::string& data_dir, const core::Knowledge& knowledge,
                                  const recovery::OutcomeModel& model,
                                  const SnapshotWanted& snapshot_wanted,
                                  const recovery::OutcomeModels* chain,
                                  const std::optional<recovery::BayesOptions>& bayes,
                                  const std::vector<std::string>& probes) {
  DiscoveryRecord record;
  record.sample = sample;
  const sim::TrialConfig trial = TrialConfigFor(config, sample.world, data_dir);
  DiscoveryHandler handler(model, "rock1", snapshot_wanted, chain, bayes, probes);
  try {
    const sim::TrialResult result = sim::RunTrial(
        trial, knowledge, handler, {&handler}, {},
        [&](sim::World* world, sim::ErrorSources* errors, const sim::ActionServoInjector*,
            const sim::CameraCalibrationError*) { handler.SetWorld(world, errors); });
    record.fault = result.fault;
    if (handler.observation().chain)
      handler.mutable_observation().chain->lifted = result.score.success;
  } catch (const std::exception& e) {
    record.kind = "error";
    record.observation = std::move(handler.mutable_observation());
    record.observation.failure = e.what();
    return record;
  }
  record.observation = std::move(handler.mutable_observation());
  using Kind = DiscoveryObservation::Kind;
  switch (record.observation.kind) {
    case Kind::kActionFailed:
      record.kind = "action-failed";
      break;
    case Kind::kNoFailure:
      record.kind = "no-failure";
      break;
    case Kind::kNotReached:
      record.kind = "other-failure";
      break;
    case Kind::kNotExecuted:
      record.kind = "not-executed";
      break;
  }
  // a fault before the analysis voids the trial (one in an analysis test is on that test)
  if (!record.fault.empty() && record.kind != "action-failed") record.kind = "simulation-fault";
  if (!record.fault.empty() && record.kind == "action-failed" && !record.observation.moa) {
    record.kind = "simulation-fault";
  }
  return record;
}

namespace {

// The first image of each kind of uncatalogued state, shared by the workers.
class SnapshotStore {
 public:
  bool Wants(const std::string& kind, int trial) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = snapshots_.find(kind);
    return it == snapshots_.end() || it->second.trial > trial;
  }
  void Offer(const std::string& kind, int trial, render::CameraImage image) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = snapshots_.find(kind);
    if (it == snapshots_.end() || it->second.trial > trial) {
      snapshots_[kind] = {trial, std::move(image)};
    }
  }
  std::map<std::string, DiscoverySnapshot> Take() { return std::move(snapshots_); }

 private:
  std::mutex mutex_;
  std::map<std::string, DiscoverySnapshot> snapshots_;
};

}  // namespace

DiscoveryCampaign RunDiscovery(const DiscoveryOptions& options, const core::Knowledge& knowledge,
                               const recovery::OutcomeModel& model) {
  DiscoveryCampaign campaign;
  campaign.records.resize(options.config.trials);
  SnapshotStore store;
  std::mutex progress_mutex;
  int done = 0;
  const int trials = options.config.trials;
  RunIndexed(trials, ClampJobs(options.jobs, trials), [&](int i) {
    SnapshotWanted wanted;
    if (options.snapshots) {
      wanted = [&store, i](const std::string& kind) { return store.Wants(kind, i); };
    }
    DiscoveryRecord record =
        RunDiscoveryTrial(options.config, SampleDiscoveryTrial(options.config, i), options.data_dir,
                          knowledge, model, wanted, options.chain, options.bayes, options.probes);
    if (record.observation.snapshot) {
      store.Offer(UncataloguedKind(record.observation.label.description), i,
                  std::move(*record.observation.snapshot));
      record.observation.snapshot.reset();
    }
    campaign.records[i] = std::move(record);
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (options.progress) options.progress(done, trials);
  });
  campaign.snapshots = store.Take();
  return campaign;
}

}  // namespace mend::campaign
