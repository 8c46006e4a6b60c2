#include "sim/truth/eye_evaluation.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "core/actions/grasp_geometry.h"
#include "render/camera_model.h"
#include "sim/errors/camera_calibration_error.h"
#include "sim/errors/random_stream.h"
#include "sim/errors/rock_placement.h"
#include "sim/errors/rock_variation.h"
#include "sim/physics/robot_geometry.h"
#include "sim/truth/ground_truth.h"
#include "sim/units/mujoco_arm.h"
#include "sim/units/mujoco_eye.h"

namespace mend::sim {
namespace {

using core::operator+;
using core::operator-;
using core::operator*;

// The true extent of box geom `geom` along unit `direction` (m).
double TrueExtent(const World& world, int geom, const core::Vec3& direction) {
  const double* size = world.model()->geom_size + 3 * geom;
  const double* r = world.data()->geom_xmat + 9 * geom;
  double extent = 0;
  for (int k = 0; k < 3; ++k) {
    const double along = direction[0] * r[k] + direction[1] * r[3 + k] + direction[2] * r[6 + k];
    extent += 2 * size[k] * std::abs(along);
  }
  return extent;
}

// APPROACH then LOCATE-RELATIVE-TO-HAND: the hand at APPROACH's point (core::ApproachFrame)
// over what LOCATE saw, `height` above its top (so that, seen from the head, neither the hand
// nor the boom hides the object).
bool ApproachAndLocate(const World& world, MujocoArm* arm, MujocoEye* eye,
                       const std::string& object, const core::LocateResult& located, double height,
                       core::Vec3* estimate, std::string* detail) {
  core::ActionTuning tuning = WithRobotGeometry(world, core::ActionTuning{});
  tuning.look_height = height;
  core::ObjectDescriptor seen;
  seen.location = located.location;
  seen.grasp_direction = located.grasp_direction;
  seen.height = located.height;
  seen.support_level = located.support_level;
  const core::HandFrame above = core::ApproachFrame(seen, tuning);
  const core::ArmFeedback moved = arm->MoveTo(above);
  if (moved.completion != core::Completion::kCompleted) {
    *detail =
        "APPROACH: " + std::string(core::CompletionName(moved.completion)) + " " + moved.detail;
    return false;
  }
  const core::LocateResult relative = eye->LocateRelativeToHand(object);
  if (relative.completion != core::Completion::kCompleted) {
    *detail = "LOCATE-RELATIVE-TO-HAND: " + relative.detail;
    return false;
  }
  *estimate = relative.location;
  *detail = relative.detail;
  return true;
}

// The distance from the midpoint between the head's cameras (as the model places them) to
// `point`.
double HeadDistance(const World& world, const core::Vec3& point) {
  const double* left = world.data()->cam_xpos + 3 * world.index().eye_left;
  const double* right = world.data()->cam_xpos + 3 * world.index().eye_right;
  const core::Vec3 head{0.5 * (left[0] + right[0]), 0.5 * (left[1] + right[1]),
                        0.5 * (left[2] + right[2])};
  return core::Norm(point - head);
}

// LOCATE's and LOCATE-RELATIVE-TO-HAND's errors in bins of `width` m of the distance.
std::vector<DistanceBin> BinByDistance(const std::vector<PlacementScore>& placements,
                                       double width) {
  std::map<long, std::pair<std::vector<double>, std::vector<double>>> bins;
  for (const PlacementScore& score : placements) {
    auto& bin = bins[static_cast<long>(std::floor(score.distance / width))];
    if (score.located) bin.first.push_back(score.locate_error);
    if (score.lrth) bin.second.push_back(score.lrth_error);
  }
  std::vector<DistanceBin> result;
  for (const auto& [index, errors] : bins) {
    DistanceBin bin;
    bin.from = index * width;
    bin.to = (index + 1) * width;
    bin.locate = Summarise(errors.first);
    bin.lrth = Summarise(errors.second);
    result.push_back(bin);
  }
  return result;
}

}  // namespace

ErrorStats Summarise(const std::vector<double>& values) {
  ErrorStats stats;
  stats.count = static_cast<int>(values.size());
  if (values.empty()) return stats;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  for (double v : sorted) sum += v;
  stats.mean_mm = 1000 * sum / sorted.size();
  auto nearest_rank = [&sorted](double q) {
    const size_t rank = static_cast<size_t>(std::ceil(q * sorted.size()));
    return 1000 * sorted[std::max<size_t>(rank, 1) - 1];
  };
  stats.p50_mm = nearest_rank(0.50);
  stats.p95_mm = nearest_rank(0.95);
  stats.max_mm = 1000 * sorted.back();
  return stats;
}

PlacementScore ScorePlacement(World* world, const EyeEvalConfig& config, int index) {
  const int body = RequireRock(world->model(), config.rock, world->path());
  const int geom = world->model()->body_geomadr[body];
  std::string object = config.rock;
  std::transform(object.begin(), object.end(), object.begin(), ::toupper);
  const uint64_t trial_seed = TrialSeed(config.seed, static_cast<uint64_t>(index));
  if (!config.rock_sizes.empty() || config.rock_size) {
    RockVariation resized;
    resized.size = config.rock_sizes.empty() ? *config.rock_size
                                             : config.rock_sizes.at(static_cast<size_t>(index));
    ApplyRockVariation(world, body, resized);
  }
  world->ResetToHome(0.1);
  RockPose pose =
      SampleVisibleRockPose(*world, body, StreamSeed(trial_seed, RandomStream::kEyePlacement));
  PlaceRock(world, body, pose);
  const CameraCalibrationError calibration(ScaledCalibrationError(config.calibration_sigma),
                                           StreamSeed(trial_seed, RandomStream::kCamera));
  ErrorSources no_arm_errors;
  MujocoArm arm(world, &no_arm_errors);
  EyeConfig eye_config = config.eye;
  eye_config.noise_seed = StreamSeed(trial_seed, RandomStream::kImageNoise);
  MujocoEye eye(world, &arm, &calibration, eye_config);

  PlacementScore score;
  score.truth = TrueBodyPosition(*world, body);
  score.yaw = pose.yaw;
  for (int k = 0; k < 3; ++k) score.half_extents[k] = world->model()->geom_size[3 * geom + k];
  score.distance = HeadDistance(*world, score.truth);
  const core::LocateResult located = eye.Locate(object);
  score.located = located.completion == core::Completion::kCompleted;
  if (!score.located) {
    score.detail = "LOCATE: " + located.detail;
    return score;
  }
  score.locate_error = core::Norm(located.location - score.truth);
  score.width_error = located.width - TrueExtent(*world, geom, located.grasp_direction);
  score.height_error = located.height - TrueExtent(*world, geom, {0, 0, 1});
  core::Vec3 relative{};
  score.lrth = ApproachAndLocate(*world, &arm, &eye, object, located, config.approach_height,
                                 &relative, &score.detail);
  // the hand may have nudged the rock: score against where it is now
  if (score.lrth) score.lrth_error = core::Norm(relative - TrueBodyPosition(*world, body));
  return score;
}

EyeEvalSummary SummariseEyeEvaluation(std::vector<PlacementScore> placements, double distance_bin) {
  EyeEvalSummary summary;
  summary.by_distance = BinByDistance(placements, distance_bin);
  std::vector<double> locate, lrth, width, height;
  for (const PlacementScore& score : placements) {
    if (score.located) {
      locate.push_back(score.locate_error);
      width.push_back(std::abs(score.width_error));
      height.push_back(std::abs(score.height_error));
    }
    if (score.lrth) lrth.push_back(score.lrth_error);
  }
  summary.placements = std::move(placements);
  summary.locate = Summarise(locate);
  summary.lrth = Summarise(lrth);
  summary.width = Summarise(width);
  summary.height = Summarise(height);
  return summary;
}

}  // namespace mend::sim
