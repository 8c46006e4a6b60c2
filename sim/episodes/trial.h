// One trial: a seeded episode that builds the world with its error sources, runs a plan
// through MEND's executive on the MuJoCo ARM and EYE, and scores it against ground truth.
#ifndef MEND_SIM_EPISODES_TRIAL_H_
#define MEND_SIM_EPISODES_TRIAL_H_

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/actions/action_library.h"
#include "core/exec/executive.h"
#include "core/knowledge_loader.h"
#include "sim/errors/action_servo_injector.h"
#include "sim/errors/camera_calibration_error.h"
#include "sim/errors/error_sources.h"
#include "sim/errors/random_stream.h"
#include "sim/errors/rock_placement.h"
#include "sim/errors/rock_variation.h"
#include "sim/errors/station_survey.h"
#include "sim/truth/task_score.h"
#include "sim/units/mujoco_arm.h"
#include "sim/units/mujoco_eye.h"

namespace mend::sim {

// Everything a trial depends on besides the knowledge and the recovery policy. A trial is a
// pure function of this (and them): the same config gives the same trial, byte for byte.
struct TrialConfig {
  std::string scene;  // path of the MJCF scene
  std::string plan;   // e.g. "PICKUP"
  std::vector<std::string> args;
  uint64_t seed = 1;
  ErrorConfig arm_errors;               // servo and potentiometer errors (none by default)
  CalibrationErrorConfig camera_error;  // robot-eye position error (none by default)
  StationSurveyConfig station_survey;   // how well MEND knows the stations' places
  ArmConfig arm;
  EyeConfig eye;
  core::ExecutiveOptions executive;
  core::ActionTuning tuning;  // eye_position, waist_position are set from the model

  // Injected errors (scenarios): they dominate whatever the seed draws.
  std::map<int, std::array<double, kArm>> servo_injections;  // MOVETO number -> offset
  std::optional<CameraCalibrationError> camera_error_fixed;  // replaces the drawn one
  // Potentiometer offsets that replace the drawn ones (campaigns draw them from a config).
  std::optional<std::array<double, kPotChannels>> pot_offsets;
  // Servo errors of one motion of an action's first execution (campaigns).
  std::vector<ActionServoInjection> action_servo_injections;
  // Where the scene's boulder (body "obstacle1", mjcf/clutter.xml) stands: (x, y) in m.
  std::optional<std::array<double, 2>> obstacle_position;
  RockVariation rock;                             // of the first argument's body
  std::optional<RockPose> rock_pose;              // where the first argument's rock starts
  std::vector<core::PriorObjectKnowledge> prior;  // what MEND knows from earlier tasks
};

struct TrialResult {
  core::RunResult run;         // MEND's view: achieved or aborted, and why
  core::ExecutionTrace trace;  // the final execution trace
  TaskScore score;             // ground truth's view, for scoring only
  double simulated_seconds = 0;
  std::string fault;     // a simulation fault, if the physics failed
  bool stopped = false;  // the fault is a World::Stop (a trial limit), not the physics
  std::vector<FiredInjection> fired_injections;  // the action servo injections armed
};

// Called after every physics step (e.g. to record video); may be empty.
using StepHook = std::function<void(World&)>;

// Called once with the trial's world, the arm's error sources, the action servo injector and
// the camera calibration error after they are set up and before MEND runs, for code that
// scores with ground truth while the trial runs (the outcome labeller behind a recovery
// handler, outcome discovery, which saves and restores the first two; the upper-bound policy
// oracle, which asks the injector what it has fired; the failure witness, which needs the
// cameras' true poses). MEND itself never gets them.
using WorldReady = std::function<void(World*, ErrorSources*, const ActionServoInjector*,
                                      const CameraCalibrationError*)>;

// Runs one trial with the JPL action library built from `config.tuning`. Throws ModelError for a
// scene that does not load or lacks a named element; task failures are data in the result, never
// exceptions.
TrialResult RunTrial(const TrialConfig& config, const core::Knowledge& knowledge,
                     core::RecoveryHandler& recovery,
                     const std::vector<core::ExecutiveObserver*>& observers,
                     const StepHook& step_hook = {}, const WorldReady& world_ready = {});

}  // namespace mend::sim

#endif  // MEND_SIM_EPISODES_TRIAL_H_
