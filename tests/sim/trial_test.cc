// Tests for sim/episodes/trial.cc and sim/truth/task_score.cc: MEND's executive runs plans in
// physics with the MuJoCo ARM and EYE, and ground truth agrees with what MEND believes.
#include "sim/episodes/trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/exec/recovery_handler.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

using ::testing::HasSubstr;

class TrialTest : public ::testing::Test {
 protected:
  TrialResult Run(const std::string& scene, const std::string& plan,
                  const std::vector<std::string>& args, uint64_t seed = 1) {
    TrialConfig config;
    config.scene = testing::MjcfPath(scene);
    config.plan = plan;
    config.args = args;
    config.seed = seed;
    return RunTrial(config, knowledge_, recovery_, {});
  }

  const core::Knowledge& knowledge_ = testing::ShippedKnowledge();
  core::AbortRecoveryHandler recovery_;
};

const core::TraceNode& NodeOf(const core::ExecutionTrace& trace, const std::string& action) {
  for (const core::TraceNode& node : trace.nodes()) {
    if (node.call.action == action) return node;
  }
  throw std::runtime_error("no node " + action);
}

TEST_F(TrialTest, PickupIsAchievedAndTheRockIsReallyLifted) {
  TrialResult result = Run("pickup.xml", "PICKUP", {"ROCK1"});
  EXPECT_EQ(result.run.status, core::RunStatus::kAchieved) << result.run.report;
  ASSERT_TRUE(result.score.scored);
  EXPECT_TRUE(result.score.success) << result.score.verdict;
  EXPECT_GT(result.score.object_position[2], 0.03 + 0.12);  // rose most of LIFT's 15 cm
  EXPECT_TRUE(result.fault.empty());
  // the thesis's marks (3.5): before GRASP, WITHIN-GRASP could not be verified by position
  const core::TraceNode& grasp = NodeOf(result.trace, "GRASP");
  EXPECT_TRUE(result.trace.IsUnverified(grasp.id, {"WITHIN-GRASP", {"ROCK1"}}));
  EXPECT_TRUE(result.trace.IsUnverified(grasp.id, {"GRASPABLE", {"ROCK1"}}));
}

TEST_F(TrialTest, CollectPlacesTheRockOnEachStationWithinItsTolerance) {
  for (const char* station : {"STATION1", "STATION2"}) {
    TrialResult result = Run("collect.xml", "COLLECT", {"ROCK1", station});
    EXPECT_EQ(result.run.status, core::RunStatus::kAchieved)
        << station << ": " << result.run.report;
    EXPECT_TRUE(result.score.success) << station << ": " << result.score.verdict;
    EXPECT_THAT(result.score.verdict, HasSubstr("resting on it, released"));
  }
}

TEST_F(TrialTest, AnUnknownRockAbortsAtLocateWithNotFound) {
  TrialResult result = Run("pickup.xml", "PICKUP", {"ROCK7"});
  EXPECT_EQ(result.run.status, core::RunStatus::kAborted);
  const core::TraceNode& locate = NodeOf(result.trace, "LOCATE");
  ASSERT_TRUE(locate.failure.has_value());
  EXPECT_EQ(locate.failure->completion, core::Completion::kNotFound);
  EXPECT_FALSE(result.score.scored);  // the scene has no rock7 to score
}

TEST_F(TrialTest, TheObstacleSaturatesTheMoveToTheRock) {
  TrialResult result = Run("clutter.xml", "PICKUP", {"ROCK1"});
  EXPECT_EQ(result.run.status, core::RunStatus::kAborted);
  const core::TraceNode& move = NodeOf(result.trace, "MOVE-HAND-TO-GRASP");
  ASSERT_TRUE(move.failure.has_value());
  EXPECT_EQ(move.failure->completion, core::Completion::kSaturation);
  EXPECT_FALSE(result.score.success);
}

TEST_F(TrialTest, SameSeedSameTrial) {
  TrialConfig config;
  config.scene = testing::MjcfPath("pickup.xml");
  config.plan = "PICKUP";
  config.args = {"ROCK1"};
  config.seed = 11;
  config.arm_errors.servo_probability = 0.5;
  config.arm_errors.pot_sigma.fill(0.002);
  TrialResult a = RunTrial(config, knowledge_, recovery_, {});
  TrialResult b = RunTrial(config, knowledge_, recovery_, {});
  ASSERT_EQ(a.trace.nodes().size(), b.trace.nodes().size());
  for (size_t i = 0; i < a.trace.nodes().size(); ++i) {
    EXPECT_EQ(a.trace.nodes()[i].messages, b.trace.nodes()[i].messages) << "node " << i;
  }
  EXPECT_EQ(a.score.object_position, b.score.object_position);
}

TEST(StreamSeedTest, StreamsDifferAndAreStable) {
  EXPECT_NE(StreamSeed(1, RandomStream::kArm), StreamSeed(1, RandomStream::kCamera));
  EXPECT_NE(StreamSeed(1, RandomStream::kArm), StreamSeed(2, RandomStream::kArm));
  EXPECT_EQ(StreamSeed(7, RandomStream::kCamera), StreamSeed(7, RandomStream::kCamera));
  // the trial seeds of a campaign are the pair hash of (campaign seed, index): stable values
  EXPECT_EQ(TrialSeed(7, 3), StreamSeed(7, static_cast<RandomStream>(3)));
  EXPECT_NE(TrialSeed(7, 3), TrialSeed(7, 4));
}

}  // namespace
}  // namespace mend::sim
