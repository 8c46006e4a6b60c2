// The EYE's measurement program: LOCATE and LOCATE-RELATIVE-TO-HAND on random rock
// placements, scored against ground truth (`mend eye-eval`).
#ifndef MEND_SIM_TRUTH_EYE_EVALUATION_H_
#define MEND_SIM_TRUTH_EYE_EVALUATION_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/operative/vec3.h"
#include "sim/physics/world.h"
#include "sim/units/mujoco_eye.h"

namespace mend::sim {

struct EyeEvalConfig {
  int placements = 50;
  uint64_t seed = 1;
  double calibration_sigma = 0;   // m; see ScaledCalibrationError
  double approach_height = 0.15;  // m of the grasp point above the located top (APPROACH)
  std::string rock = "rock1";     // body name
  // half extents (m) of the rock's box instead of the scene's (sim/errors/rock_variation.h)
  std::optional<core::Vec3> rock_size;
  // when not empty, placement k's half extents (m) instead: rock_sizes[k] (the experiment layer
  // draws them from a campaign config's distributions); at least `placements` of them
  std::vector<core::Vec3> rock_sizes;
  EyeConfig eye;              // the EYE (its noise seed is drawn per placement)
  double distance_bin = 0.1;  // m: width of the bins of LOCATE's error against distance
};

// One placement: the truth, and each estimate's errors (m).
struct PlacementScore {
  core::Vec3 truth{};
  double yaw = 0;
  double distance = 0;   // m from the midpoint between the head's cameras to the rock's centre
  bool located = false;  // LOCATE answered COMPLETED
  bool lrth = false;     // APPROACH reached and LOCATE-RELATIVE-TO-HAND answered COMPLETED
  double locate_error = 0, lrth_error = 0;
  double width_error = 0, height_error = 0;  // LOCATE's, signed
  core::Vec3 half_extents{};                 // of the rock's box (m)
  std::string detail;
};

// Statistics over the placements that answered (mm).
struct ErrorStats {
  int count = 0;
  double mean_mm = 0, p50_mm = 0, p95_mm = 0, max_mm = 0;
};

// The errors of the placements whose rock lay [from, to) metres from the head.
struct DistanceBin {
  double from = 0, to = 0;
  ErrorStats locate, lrth;
};

struct EyeEvalSummary {
  std::vector<PlacementScore> placements;
  ErrorStats locate, lrth, width, height;  // width and height: absolute errors
  std::vector<DistanceBin> by_distance;    // the non-empty bins, nearest first
};

// Placement `index` of the program in `world` (a scene holding `config.rock`): a fresh home
// pose, the rock at a random reachable pose in view of both cameras drawn from
// TrialSeed(config.seed, index), a camera calibration error drawn from the seed, LOCATE,
// APPROACH (the hand above the located rock) and LOCATE-RELATIVE-TO-HAND. A pure function of
// (scene, config, index), whatever `world` did before.
PlacementScore ScorePlacement(World* world, const EyeEvalConfig& config, int index);

// The statistics of `placements` (in placement order), with the errors binned by distance in
// bins `distance_bin` m wide (at whole multiples of it).
EyeEvalSummary SummariseEyeEvaluation(std::vector<PlacementScore> placements,
                                      double distance_bin = 0.1);

// Mean, median and 95th percentile (nearest rank) and maximum of `values` (m), in mm.
ErrorStats Summarise(const std::vector<double>& values);

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_EYE_EVALUATION_H_
