// Tests for LIFT's FRA-ROUTINE (core/actions/lift.cc, 4.6.5) in physics, on trials of the
// standard campaign (bench/campaigns/standard.toml) under policy mend: rocks heavier than the
// 3 kg the arm lifts, on several seeds. Each trial was replayed (`mend run --config ... --trial K
// --policy mend --trace`) when the test was written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tests/tools/campaign/runner/shipped_campaign.h"

namespace mend::campaign {
namespace {

using ::testing::Contains;

// The shoulder saturates on the way up while the pads slide up the rock's sides: the hand rose
// 10-21 mm before it stopped (seed 1 trial 135: 13 mm; seed 2 trial 194: 21 mm; seed 47 trial
// 215: 11 mm; seed 53 trial 178: 14 mm), less than the 45-80 mm the pads can slide before the
// fingertips pass the rock's believed top. The hand has not carried the rock: FRA leaves only
// the constraint MOVABLE and MEND asks for human aid at the first failure. (With a fixed 1 cm
// for "the hand has not moved" FRA said COLLISION and MEND lifted again until its budget was
// spent, three times on each of these trials.)
TEST(LiftTrialTest, ARockTooHeavyToLiftIsNotMovableThoughTheHandRoseAsThePadsSlid) {
  const std::vector<std::pair<int, int64_t>> trials = {{135, 1}, {194, 2}, {215, 47}, {178, 53}};
  for (const auto& [trial, seed] : trials) {
    const nlohmann::json record = testing::TrialRecordOf("standard.toml", trial, "mend", seed);
    const nlohmann::json& failures = record["failures"];
    int lift_failures = 0;
    for (const nlohmann::json& failure : failures) {
      if (failure["action"] != "LIFT(ROCK1)") continue;
      ++lift_failures;
      EXPECT_EQ(failure["trigger"], "SATURATION") << "seed " << seed << " trial " << trial;
      EXPECT_THAT(failure["true_causes"], Contains("MOVABLE@LIFT"))
          << "seed " << seed << " trial " << trial;
      EXPECT_EQ(failure["explanation"]["kind"], "MOVABLE@LIFT")
          << "seed " << seed << " trial " << trial;
      EXPECT_EQ(failure["decision"], "human_aid") << "seed " << seed << " trial " << trial;
    }
    EXPECT_EQ(lift_failures, 1) << "seed " << seed << " trial " << trial;
    EXPECT_EQ(record["status"], "human_aid") << "seed " << seed << " trial " << trial;
  }
}

}  // namespace
}  // namespace mend::campaign
