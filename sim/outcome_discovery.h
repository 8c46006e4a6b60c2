// Outcome discovery (`mend discover`): MOVE-HAND-TO-GRASP run many times in physics under
// sampled errors, each failure labelled with what really happened and every test of the
// outcome model read in that state, so the model (thesis Fig 5.2, 5.4) can be checked against
// physics. Trial i is a pure function of (seed, i); the records do not depend on the number of
// worker threads.
//
// The sampled world of trial i (every draw from StreamSeed(seed, i)), scene mjcf/pickup.xml,
// plan PICKUP(ROCK1):
// - the rock's pose: centre (0.6 + U(-0.03, 0.03), U(-0.03, 0.03)) m, yaw U(-pi/2, pi/2);
// - the servo error at MOVE-HAND-TO-GRASP's descent (MOVETO 1), a mixture:
//     none       25%
//     lowering   45%: {0, 0.05, 0.04, 0, 0, 0} (shoulder rad, boom m) times U(0.5, 1.5): the
//                     hand ends 1.5-4.5 cm lower than planned (onto the ground, the palm on
//                     a tall rock)
//     hand-roll  30%: the hand roll U(2.0, 2.8) rad off (either sign): with a long rock the
//                     fingers come down on its top across its length (DOUBLE-TOUCH). A quarter
//                     turn is too little: the roll error grows along the descent, and at a
//                     quarter turn the pads reach the top only half turned, go down the rock's
//                     sides and jam; from the approach point on (MOVETO 0 too) the hand stops
//                     turned in the air (orientation TOLERANCE-EXCEEDED before the descent)
//   and a background servo error at every MOVETO (normal, sigma 0.4 mrad / 0.4 mm on the
//   waist, shoulder and boom, 1 mrad on the wrist joints) and potentiometer offsets (sigma
//   0.2 mrad / 0.5 mrad);
// - the rock's half extents (m): footprint U(0.018, 0.04) x U(0.018, 0.04), half height
//   U(0.02, 0.055) (above 0.04 the rock is taller than the 8 cm fingers); with hand-roll the
//   rock is long: one footprint half extent U(0.064, 0.075) (longer than the 13 cm open
//   hand), the other U(0.018, 0.03);
// - the camera calibration error: no rotation, offset (dx, dy, dz) with dz U(-0.005, 0.005)
//   (the feedback tests compare heights with the believed support and top to 15-20 mm, so
//   the vertical belief error stays small) and (dx, dy) a mixture: small 40% (each
//   U(-0.01, 0.01)), large 60% (each U(-0.1, 0.1)); hand-roll trials always draw small.
#ifndef MEND_SIM_OUTCOME_DISCOVERY_H_
#define MEND_SIM_OUTCOME_DISCOVERY_H_

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model.h"
#include "sim/outcome_discovery_handler.h"
#include "sim/trial.h"

namespace mend::sim {

// The distributions above, in words (for reports).
std::string DiscoveryDistributions();

// What trial `index` of a campaign drew.
struct DiscoverySample {
  int index = 0;
  uint64_t trial_seed = 0;  // StreamSeed(seed, index): the trial's own seed
  RockPose rock_pose;
  core::Vec3 rock_size{0, 0, 0};                  // half extents (m)
  core::Vec3 camera_offset{0, 0, 0};              // m
  std::string camera_kind;                        // "small", "large"
  std::string servo_kind;                         // "none", "lowering", "hand-roll"
  double servo_scale = 0;                         // lowering: the factor; hand-roll: the sign (+-1)
  std::map<int, std::array<double, kArm>> servo;  // MOVETO number -> injected offset
};

// The draws of trial `index` of a campaign seeded `seed`.
DiscoverySample SampleDiscoveryTrial(uint64_t seed, int index);

// The trial that `sample` describes, with scenes from `mjcf_dir`.
TrialConfig DiscoveryTrialConfig(const DiscoverySample& sample, const std::string& mjcf_dir);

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
DiscoveryRecord RunDiscoveryTrial(const DiscoverySample& sample, const std::string& mjcf_dir,
                                  const core::Knowledge& knowledge,
                                  const recovery::OutcomeModel& model,
                                  const SnapshotWanted& snapshot_wanted = {});

struct DiscoveryOptions {
  int trials = 1;
  uint64_t seed = 1;
  int jobs = 1;           // worker threads, each with its own World and GL context
  std::string mjcf_dir;   // holds pickup.xml
  bool snapshots = true;  // render one overview image per kind of uncatalogued state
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

}  // namespace mend::sim

#endif  // MEND_SIM_OUTCOME_DISCOVERY_H_
