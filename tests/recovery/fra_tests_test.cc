// Tests for core/actions/fra_tests.cc and the FRA-ROUTINEs of core/actions/*.cc that use it.
#include "core/actions/fra_tests.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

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

TEST(MoveHandToGraspFraTest, SaturationFarFromTheObjectIsCollision) {
  FraCase c;
  // the fingertips (25 mm below the hand) 41 mm above the rock's believed top (40 mm): just
  // beyond near_destination_tolerance (40 mm); then 39 mm above it
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0, 0.106}, Completion::kSaturation)),
            "possible: COLLISION | unlikely: ");
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0, 0.104}, Completion::kSaturation)),
            "possible: LOCATION(ROCK1) | unlikely: GRASPABLE(ROCK1)");
  // beside the rock: 41 mm beyond its 20 mm half-width, at its height
  EXPECT_EQ(Verdict(c.Mhtg(kGraspFrame, {0.5, 0.061, 0.05}, Completion::kSaturation)),
            "possible: COLLISION | unlikely: ");
}

// Thesis 4.6.2: "FRA-ROUTINE eliminates this by verifying that the hand is near the object to
// be grasped". A hand resting on a 10 cm rock is 75 mm above its grasp frame (the rock's
// centre), which a fixed distance from that frame called COLLISION.
TEST(MoveHandToGraspFraTest, AHandRestingOnATallRockIsNearIt) {
  FraCase c;
  c.world = recovery::test::WorldWithRock("ROCK1", {0.5, 0, 0.05});
  LocateResult tall;
  tall.location = {0.5, 0, 0.05};
  tall.width = 0.04;
  tall.height = 0.10;
  tall.support_level = 0;
  c.world.RecordLocation("ROCK1", tall, "LOCATE");
  const FraResult result = c.Mhtg({0.5, 0, 0.05}, {0.5, 0, 0.125}, Completion::kSaturation);
  EXPECT_EQ(Verdict(result), "possible: LOCATION(ROCK1) | unlikely: GRASPABLE(ROCK1)");
  EXPECT_THAT(result.rationale, ::testing::HasSubstr("fingertips 0.0 mm from ROCK1 as believed"));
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

// `frame` turned by `angle` about its approach vector (a roll of the hand).
HandFrame Rolled(HandFrame frame, double angle) {
  const Vec3 n = Cross(frame.approach, frame.sliding);
  frame.sliding = std::cos(angle) * frame.sliding + std::sin(angle) * n;
  return frame;
}

// `frame` tilted by `angle` about its sliding vector (the fingers pointing off the approach).
HandFrame Tilted(HandFrame frame, double angle) {
  const Vec3 n = Cross(frame.approach, frame.sliding);
  frame.approach = std::cos(angle) * frame.approach + std::sin(angle) * n;
  return frame;
}

TEST(FrameAngleTest, MeasuresRollTiltAndTheirSum) {
  const HandFrame planned{kGraspFrame, {0, 0, -1}, {0, 1, 0}};
  EXPECT_NEAR(FrameAngle(planned, planned), 0.0, 1e-7);
  EXPECT_NEAR(FrameAngle(planned, Rolled(planned, 0.3)), 0.3, 1e-9);
  EXPECT_NEAR(FrameAngle(planned, Rolled(planned, -1.5708)), 1.5708, 1e-9);
  EXPECT_NEAR(FrameAngle(planned, Rolled(planned, M_PI)), M_PI, 1e-6);
  EXPECT_NEAR(FrameAngle(planned, Tilted(planned, 0.2)), 0.2, 1e-9);
  // a roll keeps the fingers pointing where they should; a tilt does not
  EXPECT_NEAR(ApproachTilt(planned, Rolled(planned, 1.5708)), 0.0, 1e-7);
  EXPECT_NEAR(ApproachTilt(planned, Tilted(planned, 0.2)), 0.2, 1e-9);
}

TEST(MoveHandToGraspFraTest, AHandTurnedFromItsPlannedFrameIsPesvNotALocationError) {  // 4.6.2
  FraCase c;
  // both fingers bumped onto the rock's top with the hand a quarter turn off: no position error
  // along the sliding vector, but the orientation part of PESV sees the turn
  c.failure.completion = Completion::kSaturation;
  PrimitiveReply reply = MoveReply(kGraspFrame, {0.5, 0, 0.06}, Completion::kSaturation);
  reply.arm.hand = Rolled(reply.arm.hand, 1.5708);
  c.replies = {reply};
  const FraResult quarter = c.Run("MOVE-HAND-TO-GRASP", {"ROCK1"});
  EXPECT_EQ(Verdict(quarter), "possible: SERVO-ERROR | unlikely: ");
  EXPECT_EQ(quarter.rationale,
            "SATURATION, NEAR-DESTINATION, PESV (position error along the sliding vector 0.0 mm, "
            "orientation error 1.571 rad)");
  // a few degrees: beyond pesv_orientation_tolerance (0.1 rad) a servo error; within it, as
  // much as a bump tilts the hand, not
  reply.arm.hand =
      Rolled(MoveReply(kGraspFrame, {0.5, 0, 0.06}, Completion::kSaturation).arm.hand, 0.12);
  c.replies = {reply};
  EXPECT_EQ(Verdict(c.Run("MOVE-HAND-TO-GRASP", {"ROCK1"})), "possible: SERVO-ERROR | unlikely: ");
  reply.arm.hand =
      Tilted(MoveReply(kGraspFrame, {0.5, 0, 0.06}, Completion::kSaturation).arm.hand, -0.05);
  c.replies = {reply};
  EXPECT_EQ(Verdict(c.Run("MOVE-HAND-TO-GRASP", {"ROCK1"})),
            "possible: LOCATION(ROCK1) | unlikely: GRASPABLE(ROCK1)");
}

TEST(MoveHandToGraspFraTest, PesvOrientationHasItsOwnTolerance) {
  PrimitiveReply reply = MoveReply(kGraspFrame, {0.5, 0.005, 0.06}, Completion::kSaturation);
  reply.arm.hand = Rolled(reply.arm.hand, 0.15);
  ActionTuning tuning;
  EXPECT_NEAR(OrientationError(reply.arm), 0.15, 1e-9);
  EXPECT_TRUE(Pesv(reply.arm, tuning));
  tuning.pesv_orientation_tolerance = 0.2;
  EXPECT_FALSE(Pesv(reply.arm, tuning));  // the 5 mm along the sliding vector is within 10 mm
  tuning.pesv_tolerance = 0.004;
  EXPECT_TRUE(Pesv(reply.arm, tuning));  // and the position part still counts
}

TEST(MoveHandToGraspFraTest, FingersKnockedAskewAreNotNearTheDestination) {
  FraCase c;
  c.failure.completion = Completion::kSaturation;
  PrimitiveReply reply = MoveReply(kGraspFrame, {0.5, 0, 0.06}, Completion::kSaturation);
  reply.arm.hand = Tilted(reply.arm.hand, 0.4);  // beyond near_destination_tilt_tolerance
  c.replies = {reply};
  const FraResult askew = c.Run("MOVE-HAND-TO-GRASP", {"ROCK1"});
  EXPECT_EQ(Verdict(askew), "possible: COLLISION | unlikely: ");
  EXPECT_EQ(askew.rationale,
            "SATURATION, not NEAR-DESTINATION (fingertips 0.0 mm from ROCK1 as believed, fingers "
            "tilted 0.400 rad)");
  reply.arm.hand = Tilted(MoveReply(kGraspFrame, {0.5, 0, 0.06}, Completion::kSaturation).arm.hand,
                          0.3);  // near, but turned: PESV
  c.replies = {reply};
  EXPECT_EQ(Verdict(c.Run("MOVE-HAND-TO-GRASP", {"ROCK1"})), "possible: SERVO-ERROR | unlikely: ");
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
  // ROCK2 is not in the world model: nothing to slip along, the bare 1 cm
  EXPECT_EQ(result.rationale,
            "SATURATION; touch sensors active; the hand has not moved (5.0 mm <= 10.0 mm the grip "
            "can slip)");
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

// A rock too heavy to lift lets the hand rise while the pads slide up its sides: the hand has
// not carried it until the fingertips (25 mm below the grasp centre, at 2 cm) pass its believed
// top (4 cm): 45 mm. Rises of 3-42 mm were measured in physics (core/actions/fra_tests.h).
TEST(LiftFraTest, AHandRisingNoFartherThanThePadsCanSlipHasNotMoved) {
  struct Case {
    double end_height;
    const char* verdict;
    const char* rationale;
  };
  const Case cases[] = {
      {0.05, "possible: MOVABLE(ROCK1) | unlikely: ",
       "SATURATION; touch sensors active; the hand has not moved (30.0 mm <= 45.0 mm the grip can "
       "slip)"},
      {0.066, "possible: COLLISION | unlikely: ",
       "SATURATION; touch sensors active; the hand moved (46.0 mm > 45.0 mm the grip can slip)"}};
  FraCase c;
  c.world.SetGraspHeight(0.02);
  for (const Case& test : cases) {
    c.replies = {MoveReply({0.5, 0, 0.17}, {0.5, 0, test.end_height}, Completion::kSaturation, 5)};
    const FraResult result = c.Run("LIFT", {"ROCK1"});
    EXPECT_EQ(Verdict(result), test.verdict) << test.end_height;
    EXPECT_EQ(result.rationale, test.rationale) << test.end_height;
  }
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

// The FRA verdict of `action` on a MOVETO that answered NOT-REACHABLE.
std::string NotReachable(const std::string& action, const std::vector<std::string>& args) {
  FraCase c;
  c.world.AddFrame(FrameDescriptor{"FAILURE-HAND-3", {}});
  c.failure = {FailureSource::kCompletionMessage, Completion::kNotReachable, "NOT-REACHABLE", ""};
  c.replies = {MoveReply({0.5, 0, 0.2}, {0.5, 0.1, 0.2}, Completion::kNotReachable)};
  return Verdict(c.Run(action, args));
}

TEST(RecoveryMovesFraTest, NotReachableIsNoServoErrorAndNamesTheReachableAlternative) {
  // the search point out of reach: the object is not where the search assumed (re-approach)
  EXPECT_EQ(NotReachable("SEARCH-LEFT", {"ROCK1", "FAILURE-HAND-3"}),
            "possible: LOCATION(ROCK1) | unlikely: ");
  EXPECT_EQ(NotReachable("SEARCH-RIGHT", {"ROCK1", "FAILURE-HAND-3"}),
            "possible: LOCATION(ROCK1) | unlikely: ");
  // the quarter turn out of reach: ROLL-LIMIT (corrected by the other turn); the other turn
  // out of reach too: nothing of the model explains it
  EXPECT_EQ(NotReachable("MOVE-HAND-TO-GRASP-PERPENDICULAR", {"ROCK1", "FAILURE-HAND-3"}),
            "possible: ROLL-LIMIT | unlikely: ");
  EXPECT_EQ(NotReachable("MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR", {"ROCK1", "FAILURE-HAND-3"}),
            "possible:  | unlikely: ");
  // the other motions, as MOVE-HAND-TO-GRASP: nothing of the model
  EXPECT_EQ(NotReachable("MOVE-HAND-TO-GRASP", {"ROCK1"}), "possible:  | unlikely: ");
  EXPECT_EQ(NotReachable("TRANSPORT", {"ROCK1", "STATION1"}), "possible:  | unlikely: ");
  EXPECT_EQ(NotReachable("MOVE-HAND-TO", {"FAILURE-HAND-3"}), "possible:  | unlikely: ");
  EXPECT_EQ(NotReachable("APPROACH", {"ROCK1"}), "possible:  | unlikely: ");
  EXPECT_EQ(NotReachable("LIFT", {"ROCK1"}), "possible:  | unlikely: ");
}

TEST(RecoveryMovesFraTest, ToleranceExceededAloneIsStillAServoError) {
  FraCase c;
  c.world.AddFrame(FrameDescriptor{"FAILURE-HAND-3", {}});
  c.failure = {FailureSource::kCompletionMessage, Completion::kToleranceExceeded,
               "TOLERANCE-EXCEEDED", ""};
  c.replies = {MoveReply({0.5, 0, 0.2}, {0.5, 0.02, 0.2}, Completion::kToleranceExceeded)};
  for (const char* action : {"SEARCH-LEFT", "SEARCH-RIGHT", "MOVE-HAND-TO-GRASP-PERPENDICULAR",
                             "MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR"}) {
    EXPECT_EQ(Verdict(c.Run(action, {"ROCK1", "FAILURE-HAND-3"})),
              "possible: SERVO-ERROR | unlikely: LOCATION(ROCK1)")
        << action;
  }
}

TEST(FraTest, NoFraRoutineCallsNotReachableAServoError) {
  const ActionLibrary actions = ActionLibrary::Jpl();
  for (const std::string& name : actions.Names()) {
    std::vector<std::string> args;
    for (ParamKind kind : actions.Find(name)->param_kinds()) {
      args.push_back(kind == ParamKind::kObject    ? "ROCK1"
                     : kind == ParamKind::kStation ? "STATION1"
                                                   : "FAILURE-HAND-3");
    }
    EXPECT_THAT(NotReachable(name, args), ::testing::Not(::testing::HasSubstr("SERVO-ERROR")))
        << name;
  }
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
