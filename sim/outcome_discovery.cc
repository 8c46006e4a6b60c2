#include "sim/outcome_discovery.h"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <random>
#include <thread>

namespace mend::sim {
namespace {

// MOVETO numbers in PICKUP: MOVE-HAND-TO-GRASP goes to the approach point (0), then down (1).
constexpr int kDescent = 1;
constexpr int kHandRoll = 5;
constexpr std::array<double, kArm> kLowerHand = {0, 0.05, 0.04, 0, 0, 0};
// The hand-roll error (rad): a quarter turn during the descent jams the fingers against a long
// rock's sides before the turn completes; from about 2 rad on they come down on its top.
constexpr double kRollMin = 2.0, kRollMax = 2.8;

// The mixture of servo errors at the descent, and of camera offsets.
constexpr double kServoNone = 0.25, kServoLowering = 0.45;  // hand-roll: the rest
constexpr double kCameraSmall = 0.4;                        // large: the rest

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace

std::string DiscoveryDistributions() {
  return "Scene mjcf/pickup.xml, plan PICKUP(ROCK1); every draw of trial i from "
         "StreamSeed(seed, i). Rock pose: centre (0.6 + U(-0.03, 0.03), U(-0.03, 0.03)) m, yaw "
         "U(-pi/2, pi/2). Servo error at MOVE-HAND-TO-GRASP's descent (MOVETO 1), a mixture: "
         "none 25%; lowering 45%: {0, 0.05 rad, 0.04 m, 0, 0, 0} (shoulder, boom) times "
         "U(0.5, 1.5), the hand 1.5-4.5 cm lower than planned; hand-roll 30%: the hand roll "
         "U(2.0, 2.8) rad off, either sign (a long rock: the fingers come down on its top). "
         "Background: a servo error at every MOVETO (normal, sigma "
         "0.4 mrad/0.4 mm on waist, shoulder, boom and 1 mrad on the wrist joints) and "
         "potentiometer offsets (sigma 0.2/0.5 mrad). Rock half extents: footprint "
         "U(0.018, 0.04) m each, half height U(0.02, 0.055) m (above 0.04 taller than the 8 cm "
         "fingers); with hand-roll a long rock: one footprint half extent U(0.064, 0.075) m "
         "(longer than the 13 cm open hand), the other U(0.018, 0.03) m. Camera calibration "
         "error: no rotation; offset dz U(-0.005, 0.005) m and (dx, dy) small 40% (each "
         "U(-0.01, 0.01) m) or large 60% (each U(-0.1, 0.1) m); hand-roll trials always small.";
}

DiscoverySample SampleDiscoveryTrial(uint64_t seed, int index) {
  DiscoverySample s;
  s.index = index;
  s.trial_seed = StreamSeed(seed, static_cast<uint64_t>(index));
  // draw in a fixed order from the trial's own stream, whatever the mixture component
  std::mt19937_64 rng(StreamSeed(s.trial_seed, 200));
  s.rock_pose = {0.6 + Uniform(rng, -0.03, 0.03), Uniform(rng, -0.03, 0.03),
                 Uniform(rng, -M_PI / 2, M_PI / 2)};
  const double component = Uniform(rng, 0, 1);
  const double scale = Uniform(rng, 0.5, 1.5);
  const double sign = Uniform(rng, 0, 1) < 0.5 ? -1 : 1;
  const double roll = Uniform(rng, kRollMin, kRollMax);
  const double footprint[2] = {Uniform(rng, 0.018, 0.04), Uniform(rng, 0.018, 0.04)};
  const double half_height = Uniform(rng, 0.02, 0.055);
  const double long_side = Uniform(rng, 0.064, 0.075), short_side = Uniform(rng, 0.018, 0.03);
  const bool long_along_x = Uniform(rng, 0, 1) < 0.5;
  const double camera = Uniform(rng, 0, 1);
  const double small[2] = {Uniform(rng, -0.01, 0.01), Uniform(rng, -0.01, 0.01)};
  const double large[2] = {Uniform(rng, -0.1, 0.1), Uniform(rng, -0.1, 0.1)};
  const double dz = Uniform(rng, -0.005, 0.005);

  s.rock_size = {footprint[0], footprint[1], half_height};
  if (component < kServoNone) {
    s.servo_kind = "none";
  } else if (component < kServoNone + kServoLowering) {
    s.servo_kind = "lowering";
    s.servo_scale = scale;
    std::array<double, kArm> offset{};
    for (int j = 0; j < kArm; ++j) offset[j] = scale * kLowerHand[j];
    s.servo[kDescent] = offset;
  } else {
    s.servo_kind = "hand-roll";
    s.servo_scale = sign * roll;
    std::array<double, kArm> offset{};
    offset[kHandRoll] = sign * roll;
    s.servo[kDescent] = offset;
    s.rock_size = long_along_x ? core::Vec3{long_side, short_side, half_height}
                               : core::Vec3{short_side, long_side, half_height};
  }
  const bool is_small = camera < kCameraSmall || s.servo_kind == "hand-roll";
  s.camera_kind = is_small ? "small" : "large";
  const double* horizontal = is_small ? small : large;
  s.camera_offset = {horizontal[0], horizontal[1], dz};
  return s;
}

TrialConfig DiscoveryTrialConfig(const DiscoverySample& sample, const std::string& mjcf_dir) {
  TrialConfig config;
  config.scene = mjcf_dir + "/pickup.xml";
  config.plan = "PICKUP";
  config.args = {"ROCK1"};
  config.seed = sample.trial_seed;
  config.arm_errors.servo_probability = 1.0;
  config.arm_errors.servo_sigma = {0.0004, 0.0004, 0.0004, 0.001, 0.001, 0.001};
  config.arm_errors.pot_sigma = {0.0002, 0.0002, 0.0002, 0.0005, 0.0005, 0.0005, 0.0002, 0.0002};
  config.servo_injections = sample.servo;
  config.camera_error_fixed = CameraCalibrationError::Fixed({0, 0, 0}, sample.camera_offset);
  config.rock.size = sample.rock_size;
  config.rock_pose = sample.rock_pose;
  return config;
}

DiscoveryRecord RunDiscoveryTrial(const DiscoverySample& sample, const std::string& mjcf_dir,
                                  const core::Knowledge& knowledge,
                                  const recovery::OutcomeModel& model,
                                  const SnapshotWanted& snapshot_wanted) {
  DiscoveryRecord record;
  record.sample = sample;
  const TrialConfig config = DiscoveryTrialConfig(sample, mjcf_dir);
  DiscoveryHandler handler(model, "rock1", snapshot_wanted);
  try {
    const TrialResult result = RunTrial(config, knowledge, handler, {&handler}, {},
                                        [&](World* world) { handler.SetWorld(world); });
    record.fault = result.fault;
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
  campaign.records.resize(options.trials);
  SnapshotStore store;
  std::atomic<int> next{0};
  std::mutex progress_mutex;
  int done = 0;
  auto work = [&] {
    for (int i = next++; i < options.trials; i = next++) {
      SnapshotWanted wanted;
      if (options.snapshots) {
        wanted = [&store, i](const std::string& kind) { return store.Wants(kind, i); };
      }
      DiscoveryRecord record = RunDiscoveryTrial(SampleDiscoveryTrial(options.seed, i),
                                                 options.mjcf_dir, knowledge, model, wanted);
      if (record.observation.snapshot) {
        store.Offer(UncataloguedKind(record.observation.label.description), i,
                    std::move(*record.observation.snapshot));
        record.observation.snapshot.reset();
      }
      campaign.records[i] = std::move(record);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (options.progress) options.progress(done, options.trials);
    }
  };
  const int jobs = std::max(1, std::min(options.jobs, options.trials));
  if (jobs == 1) {
    work();
  } else {
    std::vector<std::thread> workers;
    for (int j = 0; j < jobs; ++j) workers.emplace_back(work);
    for (std::thread& worker : workers) worker.join();
  }
  campaign.snapshots = store.Take();
  return campaign;
}

}  // namespace mend::sim
