// Tests for the true-cause rules of tools/campaign/trial/true_causes.cc in physics, on trials
// of the standard campaign (bench/campaigns/standard.toml, seed 1) under policy mend, several
// worlds for each rule. Each trial was replayed (`mend run --trial K --policy mend --trace`) and
// its failures are described where they are asserted on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "tests/tools/campaign/runner/shipped_campaign.h"

namespace mend::campaign {
namespace {

using ::testing::Contains;
using ::testing::Not;

// The failures of trial `trial` under policy mend (the config's seed 1, or `seed`).
nlohmann::json Failures(int trial, int64_t seed = -1) {
  return testing::TrialRecordOf("standard.toml", trial, "mend", seed)["failures"];
}

std::vector<std::string> Causes(const nlohmann::json& failure) {
  return failure["true_causes"].get<std::vector<std::string>>();
}

// The trial with the approach point straight beyond the rock as the head sees it
// (ActionTuning::look_aside = 0), where APPROACH put it before issue 20's last round.
nlohmann::json FailuresStraightBeyond(int trial, int64_t seed) {
  return testing::AdjustedTrialRecordOf(
      "standard.toml", trial, "mend", seed,
      [](sim::TrialConfig* config) { config->tuning.look_aside = 0; })["failures"];
}

// Rule 7: a MOVE-HAND-TO-GRASP ran the arm into the boulder; the first APPROACH of its recovery
// saturates (or finds the hand not empty) against it without leaving it. The contact began in
// MOVE-HAND-TO-GRASP and lasted: it is that action's COLLISION, not APPROACH's. (A later
// APPROACH that gets free and runs into the boulder again, as in trial 117, is its own.)
TEST(TrueCausesTrialTest, AContactCarriedIntoApproachIsTheCollisionOfTheActionItBeganIn) {
  for (const int trial : {68, 117, 248}) {
    const nlohmann::json failures = Failures(trial);
    ASSERT_GE(failures.size(), 2u) << "trial " << trial;
    EXPECT_EQ(failures[0]["action"], "MOVE-HAND-TO-GRASP(ROCK1)") << "trial " << trial;
    EXPECT_THAT(Causes(failures[0]), Contains("COLLISION@MOVE-HAND-TO-GRASP")) << "trial " << trial;
    EXPECT_EQ(failures[1]["action"], "APPROACH(ROCK1)") << "trial " << trial;
    EXPECT_THAT(Causes(failures[1]), Contains("COLLISION@MOVE-HAND-TO-GRASP")) << "trial " << trial;
    EXPECT_THAT(Causes(failures[1]), Not(Contains("COLLISION@APPROACH"))) << "trial " << trial;
  }
}

// ... and a contact that was there when an APPROACH began counts though the arm got free
// before the APPROACH failed (seed 47: trial 147's second failure, replayed when the rule was
// written; the third failures of its trials 60 and 127, APPROACHes after a collision of
// MOVE-HAND-TO-GRASP, found in the records once issue 20's ground plane had moved the worlds).
TEST(TrueCausesTrialTest, AContactCarriedIntoTheMotionCountsThoughItEndedBeforeTheFailure) {
  const std::vector<std::tuple<int, int64_t, size_t>> failures = {
      {147, 47, 1}, {60, 47, 2}, {127, 47, 2}};
  for (const auto& [trial, seed, index] : failures) {
    const nlohmann::json all = Failures(trial, seed);
    ASSERT_GT(all.size(), index) << "trial " << trial;
    EXPECT_EQ(all[index]["action"], "APPROACH(ROCK1)") << "trial " << trial;
    EXPECT_THAT(Causes(all[index]), Contains("COLLISION@MOVE-HAND-TO-GRASP")) << "trial " << trial;
  }
}

// Rule 1: an mhtg-lowering (trials 287, 299) or mhtg-waist (61) servo error put the hand on
// the ground, the rock or beside it; MEND's recovery begins with OPEN, which stops short there. No
// MOVETO has moved the hand since: the servo error is a cause of the OPEN failure (it was none
// before the rule said while it persists).
TEST(TrueCausesTrialTest, AServoErrorIsACauseWhileTheHandItDisplacedStaysWhereItLeftIt) {
  for (const int trial : {61, 287, 299}) {
    const nlohmann::json failures = Failures(trial);
    bool open_failed = false;
    for (const nlohmann::json& failure : failures) {
      if (failure["action"] != "OPEN") continue;
      open_failed = true;
      EXPECT_THAT(Causes(failure), Contains("SERVO-ERROR@MOVE-HAND-TO-GRASP")) << "trial " << trial;
    }
    EXPECT_TRUE(open_failed) << "trial " << trial;
  }
}

// Rule 2, per failure: a head 7.3-9.4 cm off along -y put an APPROACH straight beyond the rock
// over the wrong place and LOCATE-RELATIVE-TO-HAND does not find the rock. The estimate it
// approached from is LOCATE's, off by as much: LOCATE's INACCURACY (rule 2 was once set only for
// the grasping actions). From the approach point aside, as shipped, the looks find the rock.
TEST(TrueCausesTrialTest, ANotFoundAfterAnApproachFromABiasedLocationIsLocatesInaccuracy) {
  for (const int trial : {92, 121, 153}) {
    bool not_found = false;
    for (const nlohmann::json& failure : FailuresStraightBeyond(trial, 1)) {
      if (failure["action"] != "LOCATE-RELATIVE-TO-HAND(ROCK1)") continue;
      not_found = true;
      EXPECT_EQ(failure["trigger"], "NOT-FOUND") << "trial " << trial;
      EXPECT_THAT(Causes(failure), Contains("INACCURACY@LOCATE")) << "trial " << trial;
    }
    EXPECT_TRUE(not_found) << "trial " << trial;
    for (const nlohmann::json& failure : Failures(trial)) {
      EXPECT_NE(failure["action"], "LOCATE-RELATIVE-TO-HAND(ROCK1)") << "trial " << trial;
    }
  }
}

// Rule 2, per failure: once LOCATE-RELATIVE-TO-HAND has given the location (which cancels the
// calibration error), a failure is not LOCATE's inaccuracy whatever the head's offset. Seed 47
// trial 79 (head 8.7 cm off along -y) and seed 61 trial 51 (9.4 cm along x, 8.6 cm along -y),
// found in the records once the approach point moved aside: the first GRASP used LOCATE's
// estimate, the later failures LRTH's, which was off in its turn: LRTH's own inaccuracy, not
// LOCATE's. (Seed 1 trial 233, where the rule was written, now recovers at the first regrasp.)
TEST(TrueCausesTrialTest, AfterLocateRelativeToHandTheCalibrationErrorIsNoLongerACause) {
  for (const auto& [trial, seed] : std::vector<std::pair<int, int64_t>>{{79, 47}, {51, 61}}) {
    const nlohmann::json failures = Failures(trial, seed);
    ASSERT_GE(failures.size(), 2u) << "trial " << trial;
    EXPECT_THAT(Causes(failures[0]), Contains("INACCURACY@LOCATE")) << "trial " << trial;
    for (size_t i = 1; i < failures.size(); ++i) {
      EXPECT_THAT(Causes(failures[i]), Not(Contains("INACCURACY@LOCATE")))
          << "trial " << trial << " failure " << i;
      EXPECT_THAT(Causes(failures[i]), Contains("INACCURACY@LOCATE-RELATIVE-TO-HAND"))
          << "trial " << trial << " failure " << i;
    }
  }
}

// Rule 8: the wet rock of the slippery-rock variant (friction 0.08, 0.1 kg) passes rule 5's
// balance (the pads' 7.2 N each hold 1.15 N against 0.98 N) yet slips out of the pads on the way
// up; both pads pressed on it at the GRASP, so it slid out of the grip: SLIDE-OUT@LIFT, which
// LIFT's FRA-ROUTINE also names (seed 1's trials 103 and 151, seed 31's 84, 92 and 123).
TEST(TrueCausesTrialTest, ARockLostOnTheWayUpFromBothPadsSlidOutOfTheGrip) {
  const std::vector<std::pair<int, int64_t>> trials = {
      {103, -1}, {151, -1}, {84, 31}, {92, 31}, {123, 31}};
  for (const auto& [trial, seed] : trials) {
    bool lost = false;
    for (const nlohmann::json& failure : Failures(trial, seed)) {
      if (failure["action"] != "LIFT(ROCK1)") continue;
      lost = true;
      EXPECT_THAT(Causes(failure), Contains("SLIDE-OUT@LIFT")) << "trial " << trial;
      EXPECT_EQ(failure["explanation"]["kind"], "SLIDE-OUT@LIFT") << "trial " << trial;
    }
    EXPECT_TRUE(lost) << "trial " << trial << " (seed " << seed << ")";
  }
}

// Rule 9: a wrong LOCATION put the hand beside the rock, a finger against its side (a
// MOVE-HAND-TO-GRASP stopped on it, or a GRASP closed beside it); MEND's recovery begins with
// OPEN, and the rock still against the finger stops it short. No MOVETO has moved the hand
// since: the location's INACCURACY is a cause of the OPEN failure too (it had none before; seed
// 47 trial 299 and seed 2 trial 113 replayed: a finger blocked by the rock's side).
TEST(TrueCausesTrialTest, ALocationErrorIsACauseWhileTheFingerItPutOnTheRockStaysThere) {
  const std::vector<std::pair<int, int64_t>> trials = {{299, 47}, {113, 2}, {280, 61}, {270, 1}};
  for (const auto& [trial, seed] : trials) {
    const nlohmann::json failures = Failures(trial, seed);
    ASSERT_GE(failures.size(), 2u) << "trial " << trial << " (seed " << seed << ")";
    EXPECT_THAT(Causes(failures[0]), Contains("INACCURACY@LOCATE")) << "trial " << trial;
    EXPECT_EQ(failures[1]["action"], "OPEN") << "trial " << trial;
    EXPECT_THAT(Causes(failures[1]), Contains("INACCURACY@LOCATE")) << "trial " << trial;
  }
}

// Rule 2, the palm: seed 1 trial 7 (replayed), an 11 cm rock that slipped out of a LIFT; from
// APPROACH's point LOCATE-RELATIVE-TO-HAND put its centre 12 mm low, and the palm's face, 55 mm
// above the grasp point, came down on the rock's top: the hand stopped 11-12 mm above its goal,
// TOLERANCE-EXCEEDED, twice. That look's INACCURACY (these failures had no true cause before).
TEST(TrueCausesTrialTest, APalmSentOntoATallRocksTopIsTheLooksInaccuracy) {
  const nlohmann::json failures = Failures(7);
  ASSERT_EQ(failures.size(), 4u);
  for (size_t i : {2, 3}) {
    EXPECT_EQ(failures[i]["action"], "MOVE-HAND-TO-GRASP(ROCK1)") << "failure " << i;
    EXPECT_EQ(failures[i]["trigger"], "TOLERANCE-EXCEEDED") << "failure " << i;
    EXPECT_THAT(Causes(failures[i]), Contains("INACCURACY@LOCATE-RELATIVE-TO-HAND"))
        << "failure " << i;
  }
}

// Rule 2 for GRASP: the look's width more than GRASP's 15 mm of tolerance too wide, so its
// IN-HAND check fails on the rock it holds (both replayed). Seed 47 trial 2: LOCATE saw a 41 mm
// wide rock as 60 mm, the pads closed on it to 42.6 mm, twice: LOCATE's INACCURACY, which MEND's
// explanation also names. Seed 53 trial 10's second GRASP, after an approach straight beyond the
// rock: LOCATE-RELATIVE-TO-HAND saw a 45.6 mm side as 63.4 mm, the pads closed to 44.9 mm: that
// look's INACCURACY (MEND named SLIDE-OUT). From the point aside, its first regrasp holds.
TEST(TrueCausesTrialTest, AWidthTooWideForGraspsCheckIsTheLooksInaccuracy) {
  const nlohmann::json seed47 = Failures(2, 47);
  ASSERT_GE(seed47.size(), 2u);
  for (int i : {0, 1}) {
    EXPECT_EQ(seed47[i]["action"], "GRASP(ROCK1)") << "failure " << i;
    EXPECT_THAT(Causes(seed47[i]), Contains("INACCURACY@LOCATE")) << "failure " << i;
    EXPECT_EQ(seed47[i]["diagnosis_correct"], true) << "failure " << i;
  }
  const nlohmann::json seed53 = FailuresStraightBeyond(10, 53);
  ASSERT_GE(seed53.size(), 2u);
  EXPECT_EQ(seed53[1]["action"], "GRASP(ROCK1)");
  EXPECT_THAT(Causes(seed53[1]), Contains("INACCURACY@LOCATE-RELATIVE-TO-HAND"));
}

// Rule 10: after a GRASP closed on nothing, LOCATE-RELATIVE-TO-HAND looks with the hand above
// and straight beyond the rock, and the boom lies across it in the right camera (images dumped
// and looked at for seed 1 trial 116, seed 47 trial 31 and seed 61 trial 14): "the blobs in the
// left and right images do not match". The robot hides 15-93% of the rock from one camera:
// OCCLUDED, which no rule named before (these failures had no true cause). With the approach
// point aside, as shipped, the same trials' looks find the rock.
TEST(TrueCausesTrialTest, ALookThatTheBoomHidTheRockFromWasOccluded) {
  const std::vector<std::pair<int, int64_t>> trials = {{116, 1}, {31, 47}, {14, 61}};
  for (const auto& [trial, seed] : trials) {
    int looks = 0;
    for (const nlohmann::json& failure : FailuresStraightBeyond(trial, seed)) {
      if (failure["action"] != "LOCATE-RELATIVE-TO-HAND(ROCK1)") continue;
      ++looks;
      EXPECT_EQ(failure["trigger"], "NOT-FOUND") << "trial " << trial;
      EXPECT_THAT(Causes(failure), Contains("OCCLUDED@LOCATE-RELATIVE-TO-HAND"))
          << "trial " << trial << " (seed " << seed << ")";
    }
    EXPECT_GE(looks, 2) << "trial " << trial << " (seed " << seed << ")";
    for (const nlohmann::json& failure : Failures(trial, seed)) {
      EXPECT_NE(failure["action"], "LOCATE-RELATIVE-TO-HAND(ROCK1)")
          << "trial " << trial << " (seed " << seed << ")";
    }
  }
}

// ... and LOCATE, whose right camera a head error of 13.6 cm (back and left) put above the mast,
// which then hides the whole rock from it (seed 1 trial 268: "ROCK1 not seen in the right
// image").
TEST(TrueCausesTrialTest, ALocateTheMastHidTheRockFromWasOccluded) {
  const nlohmann::json failures = Failures(268, 1);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0]["action"], "LOCATE(ROCK1)");
  EXPECT_THAT(Causes(failures[0]), Contains("OCCLUDED@LOCATE"));
}

}  // namespace
}  // namespace mend::campaign
