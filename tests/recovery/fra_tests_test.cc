// Tests for core/actions/fra_tests.cc and the FRA-ROUTINEs of core/actions/*.cc that use it.
#include "core/actions/fra_tests.h"

#include <gtest/gtest.h>

#include "tests/recovery/recovery_test_support.h"

namespace mend::core {
namespace {

using recovery::test::MoveReply;

// "possible: A, B | unlikely: C" with instantiated reasons.
std::string Verdict(const FraResult& result) {
  auto list = [](const std::vector<FailureReasonRef>& refs) {
    std::string text;
    for (const FailureReasonRef& ref : refs)
      text += (text.empty() ? "" : ", ") + ToString(ref.what);
    return text;
  };
  return "possible: " + list(result.possible) + " | unlikely: " + list(result.unlikely);
}

struct FraCase {
  ActionLibrary actions = ActionLibrary::Jpl();
  WorldModel world = recovery::test::WorldWithRock("ROCK1", {0.5, 0, 0.02});
  std::vector<PrimitiveReply> replies;
  NodeFailure failure{FailureSource::kCompletionMessage, Completion::kSaturation, "SATURATION", ""};

  FraResult Run(const std::string& action, const std::vector<std::string>& args) {
    const ActionCall call{action, args, ""};
    const FraResult result =
        actions.Find(action)->Fra(AnalysisInput{call, failure, replies, world});
    EXPECT_TRUE(result.implemented) << action;
    return result;
  }
  FraResult Mhtg(const Vec3& planned, const Vec3& hand, Completion completion) {
    failure.completion = completion;
    replies = {MoveReply(planned, hand, completion)};
    return Run("MOVE-HAND-TO-GRASP", {"ROCK1"});
  }
};

// The grasp frame of ROCK1 at (0.5, 0, 0.02) resting on the ground.
constexpr Vec3 kGraspFrame{0.5, 0, 0.02};

TEST(MoveHandToGraspFraTest, ToleranceWithoutSaturationIsServoError) {  // 4.6.1
  FraCase c;
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0.015, 0.02}, Completion::kToleranceExceeded)),
            "possible: SERVO-ERROR | unlikely: LOCATION(ROCK1), GRASPABLE(ROCK1)");
}

TEST(MoveHandToGraspFraTest, SaturationFarFromTheDestinationIsCollision) {
  FraCase c;
  // 71 mm above the grasp frame: just beyond near_destination_tolerance (70 mm)
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0, 0.091}, Completion::kSaturation)),
            "possible: COLLISION | unlikely: ");
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0, 0.089}, Completion::kSaturation)),
            "possible: LOCATION(ROCK1) | unlikely: GRASPABLE(ROCK1)");
}

TEST(MoveHandToGraspFraTest, SaturationNearWithPesvIsServoErrorWithoutIsLocation) {  // 4.6.2
  FraCase c;
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0.0105, 0.06}, Completion::kSaturation)),
            "possible: SERVO-ERROR | unlikely: ");
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, -0.0105, 0.06}, Completion::kSaturation)),
            "possible: SERVO-ERROR | unlikely: ");
  // across the sliding vector the error is no PESV
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.52, 0.0095, 0.06}, Completion::kSaturation)),
            "possible: LOCATION(ROCK1) | unlikely: GRASPABLE(ROCK1)");
}

TEST(MoveHandToGraspFraTest, ARockAsWideAsTheHandMayBeNotGraspable) {
  FraCase c;
  LocateResult wide;
  wide.location = {0.5, 0, 0.02};
  wide.width = 0.075;  // within graspable_margin (10 mm) of the 80 mm open hand
  wide.height = 0.04;
  c.world.RecordLocation("ROCK1", wide, "LOCATE");
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0, 0.06}, Completion::kSaturation)),
            "possible: LOCATION(ROCK1), GRASPABLE(ROCK1) | unlikely: ");
}

TEST(MoveHandToGraspFraTest, SaturationIsReadFromTheActuatorListToo) {
  PrimitiveReply reply = MoveReply(kGraspFrame, {0.5, 0, 0.06}, Completion::kToleranceExceeded);
  EXPECT_FALSE(Saturated(reply));
  reply.arm.saturated = {"elbow"};
  EXPECT_TRUE(Saturated(reply));
}

TEST(TransportFraTest, TouchStillOnAndTheHandUnmovedLeaveOnlyMovable) {  // 4.6.5
  FraCase c;
  c.world.SetGraspHeight(0.02);
  c.replies = {MoveReply({0.45, -0.15, 0.17}, {0.45, -0.15, 0.025}, Completion::kSaturation, 5)};
  const FraResult result = c.Run("TRANSPORT", {"ROCK2", "STATION1"});
  EXPECT_EQ(Verdict(result), "possible: MOVABLE(ROCK2) | unlikely: ");
  EXPECT_EQ(result.rationale, "SATURATION; touch sensors active; the hand has not moved");
}

TEST(TransportFraTest, NoTouchAndAMovedHandLeaveEverythingButTheStation) {
  FraCase c;
  c.world.SetGraspHeight(0.02);
  c.replies = {MoveReply({0.45, -0.15, 0.17}, {0.45, -0.15, 0.12}, Completion::kSaturation)};
  EXPECT_EQ(Verdict(c.Run("TRANSPORT", {"ROCK2", "STATION1"})),
            "possible: PROPPED(ROCK2), IN-HAND(ROCK2), SERVO-ERROR, COLLISION, MOVABLE(ROCK2) | "
            "unlikely: ");
  // saturating on the third primitive, the lowering onto the station, which was moved to
  c.replies = {MoveReply({0.45, -0.15, 0.17}, {0.45, -0.15, 0.17}, Completion::kCompleted, 5),
               MoveReply({0.3, 0.3, 0.17}, {0.3, 0.3, 0.17}, Completion::kCompleted, 5),
               MoveReply({0.3, 0.3, 0.09}, {0.3, 0.3, 0.12}, Completion::kSaturation, 5)};
  EXPECT_EQ(Verdict(c.Run("TRANSPORT", {"ROCK2", "STATION1"})),
            "possible: SERVO-ERROR, COLLISION, NOT-AT(?r, STATION1) | unlikely: ");
}

TEST(GraspFraTest, FingersClosedOnNothingLeaveSlideOutAndWithinGrasp) {  // 4.6.4
  FraCase c;
  c.failure = {FailureSource::kPostcondition, Completion::kCompleted, "IN-HAND(ROCK1)", ""};
  EXPECT_EQ(Verdict(c.Run("GRASP", {"ROCK1"})),
            "possible: SLIDE-OUT, WITHIN-GRASP(ROCK1) | unlikely: ");
}

TEST(LiftFraTest, AnImmovableRockSaturatesWithTheTouchOnAndTheHandUnmoved) {
  FraCase c;
  c.world.SetGraspHeight(0.02);
  c.replies = {MoveReply({0.5, 0, 0.17}, {0.5, 0, 0.02}, Completion::kSaturation, 5)};
  EXPECT_EQ(Verdict(c.Run("LIFT", {"ROCK1"})), "possible: MOVABLE(ROCK1) | unlikely: ");
  c.replies = {MoveReply({0.5, 0, 0.17}, {0.5, 0, 0.1}, Completion::kSaturation, 5)};
  EXPECT_EQ(Verdict(c.Run("LIFT", {"ROCK1"})), "possible: COLLISION | unlikely: ");
}

TEST(MotionFraTest, PlainMovesSplitServoErrorAndCollisionOnSaturation) {
  FraCase c;
  c.world.AddFrame(FrameDescriptor{"VIA", {}});
  c.replies = {MoveReply({0.4, 0, 0.2}, {0.4, 0.02, 0.2}, Completion::kToleranceExceeded)};
  EXPECT_EQ(Verdict(c.Run("MOVE-HAND-TO", {"VIA"})), "possible: SERVO-ERROR | unlikely: ");
  EXPECT_EQ(Verdict(c.Run("APPROACH", {"ROCK1"})),
            "possible: SERVO-ERROR | unlikely: LOCATION(ROCK1)");
  c.replies = {MoveReply({0.4, 0, 0.2}, {0.4, 0, 0.3}, Completion::kSaturation)};
  EXPECT_EQ(Verdict(c.Run("MOVE-OBJECT-TO", {"ROCK1", "VIA"})),
            "possible: COLLISION, IN-HAND(ROCK1) | unlikely: ");
}

TEST(SensingFraTest, NotFoundIsNoInaccuracyButNearTheHandItQuestionsTheApproach) {
  FraCase c;
  c.failure = {FailureSource::kCompletionMessage, Completion::kNotFound, "NOT-FOUND", ""};
  c.replies.clear();
  EXPECT_EQ(Verdict(c.Run("LOCATE", {"ROCK1"})), "possible:  | unlikely: ");
  EXPECT_EQ(Verdict(c.Run("LOCATE-RELATIVE-TO-HAND", {"ROCK1"})),
            "possible: HAND-AT-APPROACH-POINT(ROCK1), LOCATION(ROCK1) | unlikely: ");
}

TEST(FraTest, EveryActionHasAnFraRoutine) {
  FraCase c;
  c.world.AddFrame(FrameDescriptor{"VIA", {}});
  c.replies = {MoveReply({0.4, 0, 0.2}, {0.4, 0.02, 0.2}, Completion::kToleranceExceeded)};
  for (const std::string& name : c.actions.Names()) {
    const std::vector<std::string> args(c.actions.Find(name)->param_kinds().size(), "ROCK1");
    const ActionCall call{name, args, ""};
    EXPECT_TRUE(
        c.actions.Find(name)->Fra(AnalysisInput{call, c.failure, c.replies, c.world}).implemented)
        << name;
  }
}

}  // namespace
}  // namespace mend::core
