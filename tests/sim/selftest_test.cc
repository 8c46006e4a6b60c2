// Tests for sim/episodes/selftest.cc: the scripted pick lifts the rock.
#include "sim/episodes/selftest.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

TEST(SelftestTest, ScriptedPickLiftsTheRock) {
  World world(testing::MjcfPath("pickup.xml"));
  std::ostringstream log;
  SelftestResult result = RunScriptedPick(&world, "rock1", 0.2, log);
  EXPECT_TRUE(result.lifted) << result.failure << "\n" << log.str();
  EXPECT_GT(result.lift_height, 0.18);
  EXPECT_GT(result.left_touch, 1.0);
  EXPECT_GT(result.right_touch, 1.0);
  EXPECT_NE(log.str().find("grasp"), std::string::npos);
}

TEST(SelftestTest, NoRockNoLift) {
  World world(testing::MjcfPath("pickup.xml"));
  std::ostringstream log;
  EXPECT_THROW(RunScriptedPick(&world, "rock9", 0.2, log), ModelError);
}

}  // namespace
}  // namespace mend::sim
