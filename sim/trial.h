// One trial: a seeded episode that builds the world with its error sources, runs a plan
// through MEND's executive on the MuJoCo ARM and EYE, and scores it against ground truth.
#ifndef MEND_SIM_TRIAL_H_
#define MEND_SIM_TRIAL_H_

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
#include "sim/camera_calibration_error.h"
#include "sim/error_sources.h"
#include "sim/mujoco_arm.h"
#include "sim/mujoco_eye.h"
#include "sim/rock_placement.h"
#include "sim/rock_variation.h"
#include "sim/task_score.h"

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
  ArmConfig arm;
  EyeConfig eye;
  core::ExecutiveOptions executive;
  core::ActionTuning tuning;  // its eye_position is set from the model's head cameras

  // Injected errors (scenarios): they dominate whatever the seed draws.
  std::map<int, std::array<double, kArm>> servo_injections;  // MOVETO number -> offset
  std::optional<CameraCalibrationError> camera_error_fixed;  // replaces the drawn one
  RockVariation rock;                                        // of the first argument's body
  std::optional<RockPose> rock_pose;              // where the first argument's rock starts
  std::vector<core::PriorObjectKnowledge> prior;  // what MEND knows from earlier tasks
};

struct TrialResult {
  core::RunResult run;         // MEND's view: achieved or aborted, and why
  core::ExecutionTrace trace;  // the final execution trace
  TaskScore score;             // ground truth's view, for scoring only
  double simulated_seconds = 0;
  std::string fault;  // a simulation fault, if the physics failed
};

// Called after every physics step (e.g. to record video); may be empty.
using StepHook = std::function<void(World&)>;

// Called once with the trial's world after it is set up and before MEND runs, for code that
// scores with ground truth while the trial runs (the outcome labeller behind a recovery
// handler, outcome discovery). MEND itself never gets it.
using WorldReady = std::function<void(World*)>;

// Runs one trial with the JPL action library built from `config.tuning`. Throws ModelError for a
// scene that does not load or lacks a named element; task failures are data in the result, never
// exceptions.
TrialResult RunTrial(const TrialConfig& config, const core::Knowledge& knowledge,
                     core::RecoveryHandler& recovery,
                     const std::vector<core::ExecutiveObserver*>& observers,
                     const StepHook& step_hook = {}, const WorldReady& world_ready = {});

// The seeds of a trial's independent error streams, derived from its seed so that adding a
// source never changes the draws of another.
uint64_t StreamSeed(uint64_t trial_seed, uint64_t stream);

}  // namespace mend::sim

#endif  // MEND_SIM_TRIAL_H_
