// Tests for tools/campaign/trial/true_causes.cc, LocateInaccuracy and WidthInaccuracy: when the
// estimate of a rock that a failed action used misplaces its grasp or fails GRASP's IN-HAND
// check (true-cause rule 2). The physics behind
// the rules is tested on campaign trials in tests/tools/campaign/runner/true_causes_trial_test.cc.
#include "tools/campaign/trial/true_causes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace mend::campaign {
namespace {

using ::testing::HasSubstr;

// A 6 x 5 x 6 cm box on the ground at (0.6, 0), unrotated.
sim::GeomShape Rock(double half_x = 0.03, double half_y = 0.025, double half_z = 0.03) {
  sim::GeomShape rock;
  rock.type = mjGEOM_BOX;
  rock.size = {half_x, half_y, half_z};
  rock.xmat = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  rock.centre = {0.6, 0, half_z};
  return rock;
}

// What a perfect LOCATE of `rock` says, closing across its y extent.
core::ObjectDescriptor Exact(const sim::GeomShape& rock) {
  core::ObjectDescriptor estimate;
  estimate.name = "ROCK1";
  estimate.located = true;
  estimate.location = rock.centre;
  estimate.grasp_direction = {0, 1, 0};
  estimate.width = 2 * rock.size[1];
  estimate.height = 2 * rock.size[2];
  estimate.support_level = 0;
  estimate.located_by = "LOCATE";
  return estimate;
}

TEST(LocateInaccuracyTest, AnExactEstimateIsGoodEnough) {
  EXPECT_EQ(LocateInaccuracy(Exact(Rock()), Rock(), 0.05), "");
}

TEST(LocateInaccuracyTest, TheCentreMayBeOffByWhatTheOpenHandAbsorbs) {
  core::ObjectDescriptor estimate = Exact(Rock());
  estimate.location[1] += 0.014;
  EXPECT_EQ(LocateInaccuracy(estimate, Rock(), 0.05), "");
  estimate.location[1] += 0.003;  // 17 mm
  EXPECT_EQ(LocateInaccuracy(estimate, Rock(), 0.05), "centre 17 mm off horizontally");
}

TEST(LocateInaccuracyTest, ASupportLevelTooLowSendsTheFingertipsUnderTheRock) {
  // a 4 cm rock: the grasp centre at support + 25 + 10 mm, the fingertips 10 mm above it
  const sim::GeomShape rock = Rock(0.03, 0.025, 0.02);
  core::ObjectDescriptor estimate = Exact(rock);
  estimate.support_level = -0.008;
  estimate.location[2] = 0.012;
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05), "");
  estimate.support_level = -0.015;
  estimate.location[2] = 0.005;
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05), "fingertips sent 5 mm below the rock's bottom");
}

TEST(LocateInaccuracyTest, AnEstimateTooHighSendsTheFingertipsOverTheRock) {
  const sim::GeomShape rock = Rock();  // 6 cm tall: its centre 30 mm, the fingertips at 5 mm
  core::ObjectDescriptor estimate = Exact(rock);
  estimate.location[2] += 0.045;  // the fingertips at 50 mm, 10 mm under the top
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05), "");
  estimate.location[2] += 0.007;  // 3 mm under the top: less than the 5 mm they must reach past
  EXPECT_THAT(LocateInaccuracy(estimate, rock, 0.05), HasSubstr("from the rock's top"));
}

TEST(LocateInaccuracyTest, ACentreTooLowSendsThePalmOntoATallRocksTop) {
  const sim::GeomShape rock = Rock(0.03, 0.025, 0.055);  // 11 cm tall: the palm clears by 0
  core::ObjectDescriptor estimate = Exact(rock);
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05), "");
  estimate.location[2] -= 0.008;  // the hand stops 8 mm short: within MOVETO's tolerance
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05), "");
  estimate.location[2] -= 0.004;  // 12 mm (seed 1 trial 7)
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05), "the palm sent 12 mm into the rock's top");
  // a rock the palm reaches whatever the estimate: not the estimate's inaccuracy
  const sim::GeomShape taller = Rock(0.03, 0.025, 0.075);
  estimate = Exact(taller);
  estimate.location[2] -= 0.012;
  EXPECT_EQ(LocateInaccuracy(estimate, taller, 0.05), "");
}

TEST(LocateInaccuracyTest, AHeadingAlongTheLongSideDoesNotFitTheOpenHand) {
  const sim::GeomShape rock = Rock(0.1, 0.025, 0.03);  // 20 x 5 cm
  core::ObjectDescriptor estimate = Exact(rock);
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05), "");
  estimate.grasp_direction = {1, 0, 0};
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.05),
            "the rock 200 mm long across the believed grasp direction");
  // a rock that fits no way round is rule 3's (GRASPABLE), not LOCATE's
  EXPECT_EQ(LocateInaccuracy(estimate, rock, 0.14), "");
}

// GRASP's IN-HAND check lets the fingers stop 15 mm narrower than the believed width: an
// estimate wider than that over the rock's narrower footprint fails it on a rock held.
TEST(WidthInaccuracyTest, AWidthMoreThanTheInHandToleranceTooWideIsAnInaccuracy) {
  core::ObjectDescriptor estimate = Exact(Rock());  // 50 mm, the narrower footprint
  EXPECT_EQ(WidthInaccuracy(estimate, 0.05), "");
  estimate.width = 0.065;  // 15 mm over: still passes the check
  EXPECT_EQ(WidthInaccuracy(estimate, 0.05), "");
  estimate.width = 0.066;
  EXPECT_EQ(WidthInaccuracy(estimate, 0.05), "width 66 mm believed, 50 mm between the pads");
  estimate.width = 0.02;  // too narrow: the fingers stop wider than believed, which passes
  EXPECT_EQ(WidthInaccuracy(estimate, 0.05), "");
}

}  // namespace
}  // namespace mend::campaign
