// Tests for sim/episodes/outcome_setup.cc: every outcome case of MOVE-HAND-TO-GRASP and GRASP
// SLIDE-OUT really happens in physics, as the contacts show.
#include "sim/episodes/outcome_setup.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

TEST(OutcomeSetupTest, EveryCaseHappens) {
  World world(testing::MjcfPath("pickup.xml"));
  std::set<std::string> names;
  for (OutcomeCase outcome : AllOutcomeCases()) {
    const OutcomeSetup setup = SetUpOutcome(&world, outcome);
    EXPECT_TRUE(setup.happened) << OutcomeName(outcome) << ": " << setup.evidence;
    EXPECT_FALSE(OutcomeCaption(outcome).empty());
    names.insert(OutcomeName(outcome));
  }
  EXPECT_EQ(names.size(), 8u);
  EXPECT_TRUE(names.count("left-touch") && names.count("slide-out-negative"));
}

TEST(OutcomeSetupTest, LeftTouchIsTheFingerOnThePlusSlidingSide) {
  World world(testing::MjcfPath("pickup.xml"));
  const OutcomeSetup setup = SetUpOutcome(&world, OutcomeCase::kLeftTouch);
  EXPECT_NE(setup.evidence.find("left pad"), std::string::npos) << setup.evidence;
  EXPECT_EQ(setup.evidence.find("right pad"), std::string::npos) << setup.evidence;
}

}  // namespace
}  // namespace mend::sim
