// The probe family of core/actions/outcome_probes.h: names, and what the probes send and read
// through a scripted gatherer that stands a box-shaped rock under the hand (no physics).
#include "core/actions/outcome_probes.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/actions/fra_tests.h"
#include "core/actions/outcome_tests.h"

namespace mend::core {
namespace {

TEST(ProbeNames, EveryFamilyMemberRoundTrips) {
  const std::vector<std::string> family = ProbeFamily();
  ASSERT_GE(family.size(), 10u);
  for (const std::string& name : family) {
    const std::optional<ProbeSpec> spec = ParseProbe(name);
    ASSERT_TRUE(spec) << name;
    EXPECT_EQ(ProbeName(*spec), name);
  }
  const std::optional<ProbeSpec> along = ParseProbe("ALONG-PROBE-7");
  ASSERT_TRUE(along);
  EXPECT_EQ(along->kind, ProbeSpec::Kind::kAlong);
  EXPECT_EQ(along->millimetres, -7);
  EXPECT_EQ(ParseProbe("TOUCH-PROBE+20")->millimetres, 20);
}

TEST(ProbeNames, OnlyOneSpellingOfEachMember) {
  for (const char* bad : {"ALONG-PROBE", "ALONG-PROBE6", "ALONG-PROBE+", "ALONG-PROBE+6MM",
                          "ALONG-PROBE+100", "ALONG-PROBE-0", "ALONG-PROBE-07", "TOUCH-PROBE-5",
                          "along-probe+6", "SIDEWAYS-PROBE+6", "TOUCH-TEST"}) {
    EXPECT_FALSE(ParseProbe(bad)) << bad;
  }
}

// A rock spanning [lo, hi] along y (the sliding vector) and across all x, `top` high: a MOVETO
// whose fingertips would go below its top with the closed fingers' footprint over it stops on
// its top, saturated. Records each MOVETO's y and where it ended.
class BoxRockGatherer : public InformationGatherer {
 public:
  BoxRockGatherer(WorldModel* world, const ActionTuning& tuning, double lo, double hi, double top)
      : world_(world), tuning_(tuning), lo_(lo), hi_(hi), top_(top) {}
  PrimitiveReply Acquire(const Primitive& primitive) override {
    PrimitiveReply reply;
    reply.request = primitive;
    ArmFeedback& arm = reply.arm;
    arm.hand = world_->hand().frame;
    arm.finger_separation = world_->hand().finger_separation;
    if (primitive.kind == PrimitiveKind::kMoveTo) {
      arm.hand = primitive.frame;
      const double y = primitive.frame.position[1];
      const double half = arm.finger_separation / 2 + tuning_.pad_thickness;
      const bool over = y + half > lo_ && y - half < hi_;
      const double tip_offset = tuning_.fingertip_beyond_grasp;  // approach straight down
      if (over && primitive.frame.position[2] - tip_offset < top_) {
        arm.hand.position[2] = top_ + tip_offset;
        reply.completion = Completion::kSaturation;
      }
      moves.push_back(y);
    } else if (primitive.kind == PrimitiveKind::kSeparate) {
      arm.finger_separation = primitive.width;
      separations.push_back(primitive.width);
    }
    arm.planned = primitive.kind == PrimitiveKind::kMoveTo ? primitive.frame : arm.hand;
    world_->UpdateHand(arm);
    return reply;
  }
  std::vector<double> moves, separations;

 private:
  WorldModel* world_;
  ActionTuning tuning_;
  double lo_, hi_, top_;
};

class AlongProbe : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.SetMaxSeparation(kOpen);
    failure_.position = {0.6, 0, kTop + tuning_.fingertip_beyond_grasp};
    failure_.approach = {0, 0, -1};
    failure_.sliding = {0, 1, 0};
    ArmFeedback feedback;
    feedback.hand = failure_;
    feedback.planned = failure_;
    feedback.finger_separation = kOpen;
    world_.UpdateHand(feedback);
    LocateResult rock;
    rock.location = {0.6, 0, kTop / 2};
    rock.grasp_direction = {0, 1, 0};
    rock.width = 0.14;
    rock.height = kTop;
    rock.support_level = 0;
    world_.RecordLocation("ROCK1", rock, "LOCATE");
  }

  // The reading of `probe` on a rock spanning [lo, hi] along the sliding vector.
  TestReading Read(const std::string& probe, double lo, double hi, BoxRockGatherer* out = nullptr) {
    BoxRockGatherer gatherer(&world_, tuning_, lo, hi, kTop);
    const MoaInput input{call_, replies_, failure_, failure_reason_};
    const TestReading reading =
        RunHandToGraspInformationTest(probe, input, gatherer, &world_, tuning_);
    if (out != nullptr) *out = gatherer;
    return reading;
  }

  static constexpr double kOpen = 0.13, kTop = 0.08;
  WorldModel world_;
  HandFrame failure_;
  ActionTuning tuning_;
  const ActionCall call_{"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""};
  const std::vector<PrimitiveReply> replies_{};
  const NodeFailure failure_reason_{FailureSource::kCompletionMessage, Completion::kSaturation, "",
                                    ""};
};

TEST_F(AlongProbe, BumpsOnBothSidesOfARockThatSpansTheOpenHand) {
  // the rock reaches 10 mm past each pad's inner face (at +-65 mm)
  const TestReading reading = Read("ALONG-PROBE+0", -0.075, 0.075);
  ASSERT_EQ(reading.status, TestReading::Status::kRead);
  EXPECT_TRUE(reading.value) << reading.detail;
  EXPECT_NE(reading.detail.find("spans"), std::string::npos);
}

TEST_F(AlongProbe, MissesOnTheSideWhereTheRockEndsShortOfThePad) {
  // Fig 5.8: long, but it ends 5 mm short of the right pad's inner face (at -65 mm)
  const TestReading near = Read("ALONG-PROBE+0", -0.060, 0.120);
  EXPECT_FALSE(near.value) << near.detail;
  EXPECT_NE(near.detail.find("- side down to"), std::string::npos) << near.detail;
  // a probe whose near edge reaches 7 mm inside the pads finds that end, and bumps
  EXPECT_TRUE(Read("ALONG-PROBE-7", -0.060, 0.120).value);
}

TEST_F(AlongProbe, ClosesTheFingersProbesBesideThePadsAndReopensThem) {
  BoxRockGatherer gatherer(&world_, tuning_, 0, 0, 0);
  Read("ALONG-PROBE+4", -0.075, 0.075, &gatherer);
  ASSERT_EQ(gatherer.separations.size(), 2u);
  EXPECT_DOUBLE_EQ(gatherer.separations[0], tuning_.closed_separation);
  EXPECT_DOUBLE_EQ(gatherer.separations[1], kOpen);  // as they were at the failure
  // the closed fingers' centre: the inner face (65 mm) + 4 mm + their half-extent
  const double centre = kOpen / 2 + 0.004 + tuning_.closed_separation / 2 + tuning_.pad_thickness;
  bool plus = false, minus = false;
  for (double y : gatherer.moves) {
    plus = plus || std::abs(y - centre) < 1e-9;
    minus = minus || std::abs(y + centre) < 1e-9;
  }
  EXPECT_TRUE(plus && minus);
}

TEST_F(AlongProbe, TouchProbeLiftsByItsParameter) {
  BoxRockGatherer gatherer(&world_, tuning_, 1, 2, 0);
  Read("TOUCH-PROBE+20", 1, 2, &gatherer);
  ASSERT_FALSE(gatherer.moves.empty());
  EXPECT_NEAR(world_.hand().frame.position[2], failure_.position[2] + 0.020, 1e-9);
}

TEST_F(AlongProbe, ANameOutsideTheFamilyIsUnknown) {
  EXPECT_EQ(Read("ALONG-PROBE+6MM", -0.075, 0.075).status, TestReading::Status::kUnknownTest);
}

}  // namespace
}  // namespace mend::core
