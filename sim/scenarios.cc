#include "sim/scenarios.h"

#include <random>

namespace mend::sim {
namespace {

// MOVETO numbers in PICKUP: MOVE-HAND-TO-GRASP moves to the approach point (0), then down to
// the grasp frame (1).
constexpr int kGraspDescent = 1;

// The world the seed varies: everything but the injected error.
TrialConfig Background(uint64_t seed) {
  TrialConfig config;
  config.seed = seed;
  config.arm_errors.servo_probability = 1.0;
  config.arm_errors.servo_sigma = {0.0004, 0.0004, 0.0004, 0.001, 0.001, 0.001};
  config.arm_errors.pot_sigma = {0.0002, 0.0002, 0.0002, 0.0005, 0.0005, 0.0005, 0.0002, 0.0002};
  std::mt19937_64 rng(StreamSeed(seed, 100));
  std::uniform_real_distribution<double> shift(-0.02, 0.02), yaw(-0.15, 0.15);
  config.rock_pose = RockPose{0.6 + shift(rng), shift(rng), yaw(rng)};
  return config;
}

// 4.6.2 and 4.6.3 assume the rock "had been previously picked up indicating that it is both
// GRASPABLE and MOVABLE".
std::vector<core::PriorObjectKnowledge> PickedUpBefore() {
  return {{"ROCK1", true, true}};
}

}  // namespace

const std::vector<Scenario>& Scenarios() {
  static const std::vector<Scenario> scenarios = {
      {"operational", "4.6.1",
       "servo error: the waist ends 0.04 rad off on MOVE-HAND-TO-GRASP's descent",
       "TOLERANCE-EXCEEDED without SATURATION: operational SERVO-ERROR of MOVE-HAND-TO-GRASP; "
       "patch MHTG-REC-PLAN1 (MOVE-HAND-TO-GRASP again); success"},
      {"information", "4.6.2",
       "robot-eye position error: the stereo head sits 6 cm off its calibration along y, so "
       "LOCATE places the rock 6 cm off along the sliding vector",
       "a finger bumps onto the rock (SATURATION, TOLERANCE-EXCEEDED), no error along the "
       "sliding vector: LOCATION incorrectly provided by LOCATE (untriggered INACCURACY); patch "
       "APPROACH, LOCATE-RELATIVE-TO-HAND, MOVE-HAND-TO-GRASP; success"},
      {"anomalous", "4.6.3",
       "a stone the colour of the ground lies where a finger comes down beside the rock",
       "the bump recurs after LOC-ACC; the location now traces to LOCATE-RELATIVE-TO-HAND, which "
       "has no untriggered failure: no explanation; human aid"},
      {"multiple-explanations", "4.6.4",
       "robot-eye position error: the head sits 6 cm off along x, so LOCATE places the rock 6 "
       "cm off across the sliding vector",
       "MOVE-HAND-TO-GRASP triggers nothing, GRASP closes on nothing; SLIDE-OUT and WITHIN-GRASP "
       "never achieved (LOCATION incorrectly provided by LOCATE) survive; severity prefers the "
       "latter; patch OPEN, APPROACH, LOCATE-RELATIVE-TO-HAND, MOVE-HAND-TO-GRASP, GRASP; success"},
      {"constraint", "4.6.5", "the rock is wedged in the ground: the arm cannot move it",
       "TRANSPORT saturates with the touch sensors on and the hand unmoved: constraint MOVABLE "
       "of TRANSPORT; human aid"},
  };
  return scenarios;
}

const Scenario* FindScenario(std::string_view name) {
  for (const Scenario& scenario : Scenarios()) {
    if (scenario.name == name) return &scenario;
  }
  return nullptr;
}

TrialConfig ScenarioTrial(const Scenario& scenario, uint64_t seed, const std::string& mjcf_dir) {
  TrialConfig config = Background(seed);
  config.scene = mjcf_dir + "/pickup.xml";
  config.plan = "PICKUP";
  config.args = {"ROCK1"};
  if (scenario.name == "operational") {
    config.servo_injections[kGraspDescent] = {0.04, 0, 0, 0, 0, 0};
  } else if (scenario.name == "information") {
    config.camera_error_fixed = CameraCalibrationError::Fixed({0, 0, 0}, {0, 0.06, 0});
    config.prior = PickedUpBefore();
  } else if (scenario.name == "anomalous") {
    config.scene = mjcf_dir + "/hidden_stone.xml";
    config.rock_pose = RockPose{};  // the stone lies beside the rock's nominal place
    config.prior = PickedUpBefore();
  } else if (scenario.name == "multiple-explanations") {
    config.camera_error_fixed = CameraCalibrationError::Fixed({0, 0, 0}, {0.06, 0, 0});
  } else if (scenario.name == "constraint") {
    config.scene = mjcf_dir + "/collect.xml";
    config.plan = "COLLECT";
    config.args = {"ROCK1", "STATION1"};
    config.rock.anchored = true;
  }
  return config;
}

}  // namespace mend::sim
