// A scripted scene for the recovery tests and benchmarks (ROCK1 on the ground in front of the
// robot, STATION1 to its left), run by the executive with a recovery policy, and the error
// sources that make it play each scenario of thesis 4.6. No GoogleTest here.
#ifndef MEND_TESTS_RECOVERY_RECOVERY_SCENE_H_
#define MEND_TESTS_RECOVERY_RECOVERY_SCENE_H_

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/actions/action_library.h"
#include "core/exec/executive.h"
#include "core/knowledge_loader.h"
#include "core/testing/scripted_arm.h"
#include "core/testing/scripted_eye.h"
#include "core/testing/scripted_failures.h"
#include "core/testing/scripted_world.h"
#include "recovery/policy.h"

namespace mend::recovery::test {

inline constexpr double kMaxSeparation = 0.08;

//----------------------------------------------------------------------------------------------
// A scripted scene run by the executive with a recovery policy

struct RecoveryScene {
  // The scene, run with `knowledge` (not owned) and a new handler for `policy`.
  explicit RecoveryScene(const core::Knowledge& knowledge, std::string_view policy = "fra",
                         PolicyOptions options = {})
      : arm(&world, core::HandFrame{{0.3, -0.2, 0.3}, {0, 0, -1}, {0, 1, 0}}, kMaxSeparation,
            kMaxSeparation),
        faulty_arm(&arm),
        eye(&world, &arm),
        faulty_eye(&eye),
        actions(core::ActionLibrary::Jpl()),
        handler(MakeRecoveryHandler(policy, options)),
        executive(knowledge, actions, faulty_arm, faulty_eye, *handler) {
    AddRock("ROCK1", {0.5, 0.0, 0.02});
    core::testing::ScriptedStation station;
    station.name = "STATION1";
    station.top_centre = {0.3, 0.3, 0.05};
    world.AddStation(station);
  }

  core::testing::ScriptedObject& AddRock(const std::string& name, const core::Vec3& at) {
    core::testing::ScriptedObject rock;
    rock.name = name;
    rock.position = at;
    return world.AddObject(rock);
  }

  // Runs `plan` with `args` and the scene's stations.
  core::RunResult Run(const std::string& plan, const std::vector<std::string>& args) {
    return executive.Run(core::PlanRequest{plan, args, world.StationDescriptors(), {}, {}});
  }

  // The calls of the trace as it ended, in order.
  std::vector<std::string> TraceCalls() const {
    std::vector<std::string> calls;
    for (const core::TraceNode& node : executive.trace().nodes()) {
      calls.push_back(core::ToString(node.call));
    }
    return calls;
  }

  const std::vector<RecoveryEpisode>& episodes() const { return handler->episodes(); }

  core::testing::ScriptedWorld world;
  core::testing::ScriptedArm arm;
  core::testing::FaultyArm faulty_arm;
  core::testing::ScriptedEye eye;
  core::testing::FaultyEye faulty_eye;
  core::ActionLibrary actions;
  std::unique_ptr<RecordingRecoveryHandler> handler;
  core::Executive executive;
};

//----------------------------------------------------------------------------------------------
// The scenarios of thesis 4.6

// LOCATE's calibration error along the sliding vector (y): the hand comes down with its right
// finger on the rock (4.6.2).
inline constexpr core::Vec3 kBumpingBias{0, 0.045, 0};

// The names `mend scenario` takes, in thesis order (4.6.1 ... 4.6.5).
inline const std::vector<std::string>& ScenarioNames() {
  static const std::vector<std::string> names = {"operational", "information", "anomalous",
                                                 "multiple-explanations", "constraint"};
  return names;
}

// What a scenario runs.
struct ScenarioRequest {
  std::string plan;
  std::vector<std::string> args;
};

// Places the error sources of scenario `name` in `scene` and returns what to run. Throws
// std::invalid_argument for an unknown name.
inline ScenarioRequest SetUpScenario(const std::string& name, RecoveryScene* scene) {
  if (name == "operational") {  // the grasp MOVETO (after the via point) ends 15 mm along the
    // sliding vector: TOLERANCE-EXCEEDED without SATURATION, with PESV
    scene->faulty_arm.FailMove(2, core::Completion::kToleranceExceeded, {0, 0.015, 0});
  } else if (name == "information") {  // SATURATION near the destination, no PESV
    scene->eye.SetBias(kBumpingBias);
  } else if (name == "anomalous") {  // and LOCATE-RELATIVE-TO-HAND is as wrong
    scene->eye.SetBias(kBumpingBias);
    scene->faulty_eye.SetRelativeToHandBias(kBumpingBias);
  } else if (name == "multiple-explanations") {  // the hand misses the rock: nothing triggers
    scene->eye.SetBias({0, 0.1, 0});
  } else if (name == "constraint") {  // TRANSPORT of an immovable rock
    scene->AddRock("ROCK2", {0.45, -0.15, 0.02}).movable = false;
    return {"COLLECT", {"ROCK2", "STATION1"}};
  } else {
    throw std::invalid_argument("unknown scenario " + name);
  }
  return {"PICKUP", {"ROCK1"}};
}

}  // namespace mend::recovery::test

#endif  // MEND_TESTS_RECOVERY_RECOVERY_SCENE_H_
