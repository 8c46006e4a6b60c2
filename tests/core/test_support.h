// Shared set-up for the core tests: the shipped knowledge and a scripted scene (ROCK1 on the
// ground in front of the robot, STATION1 to its left), as design.md's scenes have them.
#ifndef MEND_TESTS_CORE_TEST_SUPPORT_H_
#define MEND_TESTS_CORE_TEST_SUPPORT_H_

#include <gtest/gtest.h>

#include <string>

#include "core/actions/action_library.h"
#include "core/exec/executive.h"
#include "core/knowledge_loader.h"
#include "core/testing/scripted_arm.h"
#include "core/testing/scripted_eye.h"
#include "core/testing/scripted_world.h"

namespace mend::core::test {

// The repository root (MEND_TEST_DATA_DIR, defined by mend_add_test).
inline std::string DataDir() {
  return MEND_TEST_DATA_DIR;
}

// The shipped actions.kb and plans; fails the test when they do not load.
inline const Knowledge& ShippedKnowledge() {
  static const Parsed<Knowledge> loaded = LoadDefaultKnowledge(DataDir());
  EXPECT_TRUE(loaded.ok()) << (loaded.diagnostics.empty() ? "" : loaded.diagnostics[0].message);
  static const Knowledge empty;
  return loaded.ok() ? *loaded.value : empty;
}

inline constexpr double kMaxSeparation = 0.08;

// A scripted scene with its ARM, EYE and an executive with core's default recovery.
struct ScriptedScene {
  explicit ScriptedScene(double start_separation = kMaxSeparation)
      : arm(&world, HandFrame{{0.3, -0.2, 0.3}, {0, 0, -1}, {0, 1, 0}}, start_separation,
            kMaxSeparation),
        eye(&world, &arm),
        actions(ActionLibrary::Jpl()),
        executive(ShippedKnowledge(), actions, arm, eye, recovery) {
    testing::ScriptedObject rock;
    rock.name = "ROCK1";
    rock.position = {0.5, 0.0, 0.02};
    rock.width = 0.04;
    rock.height = 0.04;
    world.AddObject(rock);
    testing::ScriptedStation station;
    station.name = "STATION1";
    station.top_centre = {0.3, 0.3, 0.05};
    world.AddStation(station);
  }

  // Runs `plan` with `args` and the scene's stations.
  RunResult Run(const std::string& plan, const std::vector<std::string>& args) {
    return executive.Run(PlanRequest{plan, args, world.StationDescriptors(), {}, {}});
  }

  testing::ScriptedWorld world;
  testing::ScriptedArm arm;
  testing::ScriptedEye eye;
  ActionLibrary actions;
  AbortRecoveryHandler recovery;
  Executive executive;
};

}  // namespace mend::core::test

#endif  // MEND_TESTS_CORE_TEST_SUPPORT_H_
