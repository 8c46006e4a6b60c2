// Tests for sim/truth/eye_evaluation.cc: the summary's statistics (nearest-rank median and
// 95th percentile), the errors binned by the rock's distance from the head, and a placement
// of a resized rock scored against its own size.
#include "sim/truth/eye_evaluation.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

PlacementScore Score(double distance, double locate_error, bool lrth, double lrth_error) {
  PlacementScore score;
  score.distance = distance;
  score.located = true;
  score.locate_error = locate_error;
  score.lrth = lrth;
  score.lrth_error = lrth_error;
  return score;
}

TEST(EyeEvaluationTest, SummariseGivesTheMedianAndTheNearestRankPercentile) {
  std::vector<double> values;
  for (int i = 1; i <= 20; ++i) values.push_back(0.001 * i);
  const ErrorStats stats = Summarise(values);
  EXPECT_EQ(stats.count, 20);
  EXPECT_DOUBLE_EQ(stats.p50_mm, 10);  // rank ceil(0.5 * 20) = 10
  EXPECT_DOUBLE_EQ(stats.p95_mm, 19);  // rank ceil(0.95 * 20) = 19
  EXPECT_DOUBLE_EQ(stats.max_mm, 20);
  EXPECT_NEAR(stats.mean_mm, 10.5, 1e-9);
}

TEST(EyeEvaluationTest, ErrorsAreBinnedByDistance) {
  const EyeEvalSummary summary =
      SummariseEyeEvaluation({Score(1.23, 0.002, true, 0.001), Score(1.27, 0.004, false, 0),
                              Score(1.41, 0.010, true, 0.003), Score(1.35, 0.006, true, 0.002)},
                             0.1);
  ASSERT_EQ(summary.by_distance.size(), 3u);  // 1.2-1.3, 1.3-1.4, 1.4-1.5; no empty bins
  EXPECT_NEAR(summary.by_distance[0].from, 1.2, 1e-12);
  EXPECT_NEAR(summary.by_distance[0].to, 1.3, 1e-12);
  EXPECT_EQ(summary.by_distance[0].locate.count, 2);
  EXPECT_EQ(summary.by_distance[0].lrth.count, 1);  // one placement had no LRTH answer
  EXPECT_DOUBLE_EQ(summary.by_distance[0].locate.max_mm, 4);
  EXPECT_NEAR(summary.by_distance[1].from, 1.3, 1e-12);
  EXPECT_DOUBLE_EQ(summary.by_distance[1].locate.mean_mm, 6);
  EXPECT_DOUBLE_EQ(summary.by_distance[2].locate.p95_mm, 10);
  EXPECT_EQ(summary.locate.count, 4);
}

// --rock-size: the rock's box takes the given half extents before each placement, and the
// errors are against them: a 4 cm cube is located 4 cm tall and wide (the scene's rock is
// 6 x 5 x 6 cm), on several placements.
TEST(EyeEvaluationTest, AResizedRockIsScoredAgainstItsOwnSize) {
  World world(testing::MjcfPath("pickup.xml"));
  EyeEvalConfig config;
  config.seed = 3;
  config.rock_size = core::Vec3{0.02, 0.02, 0.02};
  for (int index = 0; index < 3; ++index) {
    const PlacementScore score = ScorePlacement(&world, config, index);
    ASSERT_TRUE(score.located) << score.detail;
    const int geom = world.model()->body_geomadr[RequireRock(world.model(), "rock1", world.path())];
    EXPECT_DOUBLE_EQ(world.model()->geom_size[3 * geom + 2], 0.02);
    EXPECT_LT(std::abs(score.height_error), 0.015) << "placement " << index;
    EXPECT_LT(std::abs(score.width_error), 0.015) << "placement " << index;
    EXPECT_LT(score.locate_error, 0.010) << "placement " << index;
  }
}

// Per-placement sizes (eye-eval --rock-sizes-from): placement k gets rock_sizes[k], whatever
// the world held before, and the score names it.
TEST(EyeEvaluationTest, EachPlacementGetsItsOwnRockSize) {
  World world(testing::MjcfPath("pickup.xml"));
  EyeEvalConfig config;
  config.seed = 3;
  config.rock_sizes = {{0.02, 0.03, 0.025}, {0.035, 0.02, 0.045}, {0.02, 0.03, 0.025}};
  for (int index : {1, 0, 2}) {
    const PlacementScore score = ScorePlacement(&world, config, index);
    EXPECT_EQ(score.half_extents, config.rock_sizes[index]) << "placement " << index;
    ASSERT_TRUE(score.located) << score.detail;
    EXPECT_LT(std::abs(score.width_error), 0.015) << "placement " << index;
  }
}

}  // namespace
}  // namespace mend::sim
