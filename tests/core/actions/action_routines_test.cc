// Tests for the JPL action routines: core/actions/*.cc (INITIATE, INTERPRET, FINISH-UP and the
// empty FRA/MOA slots), core/actions/belief_checks.cc and core/actions/grasp_geometry.cc.
#include "core/actions/action_routines.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/actions/action_library.h"
#include "core/actions/belief_checks.h"
#include "core/actions/grasp_geometry.h"

namespace mend::core {
namespace {

constexpr double kMax = 0.08;

class ActionRoutinesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.SetMaxSeparation(kMax);
    Hand({0.3, 0, 0.3}, kMax, 0);
    LocateResult rock;
    rock.location = {0.5, 0.0, 0.005};  // a flat rock: centre below the clip height
    rock.grasp_direction = {0, 2, 0};
    rock.width = 0.04;
    rock.height = 0.01;
    rock.support_level = 0.0;
    world_.RecordLocation("ROCK1", rock, "LOCATE");
    StationDescriptor station;
    station.name = "STATION1";
    station.location = {0.3, 0.3, 0.05};
    station.tolerance_limit = 0.03;
    world_.AddStation(station);
  }

  void Hand(Vec3 position, double separation, double touch) {
    ArmFeedback feedback;
    feedback.hand.position = position;
    feedback.finger_separation = separation;
    feedback.left_touch = feedback.right_touch = touch;
    world_.UpdateHand(feedback);
  }

  const ActionRoutines& Routines(const std::string& name) { return *library_.Find(name); }

  ActionLibrary library_ = ActionLibrary::Jpl();
  ActionTuning tuning_;
  WorldModel world_;
};

TEST_F(ActionRoutinesTest, MoveHandToGraspDerivesTheGraspFrameFromTheDescriptor) {
  const Interpretation interpretation =
      Routines("MOVE-HAND-TO-GRASP").Interpret({"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""}, world_);
  ASSERT_FALSE(interpretation.error.has_value());
  ASSERT_EQ(interpretation.primitives.size(), 2u);  // via the approach point, then the grasp
  const HandFrame& grasp = interpretation.primitives[1].frame;
  // clipped up: the fingertips 10 mm above the support level, not in the ground
  EXPECT_DOUBLE_EQ(grasp.position[0], 0.5);
  EXPECT_DOUBLE_EQ(grasp.position[1], 0.0);
  EXPECT_DOUBLE_EQ(grasp.position[2] - tuning_.fingertip_beyond_grasp, 0.01);
  EXPECT_EQ(grasp.approach, (Vec3{0, 0, -1}));
  EXPECT_EQ(grasp.sliding, (Vec3{0, 1, 0}));  // the grasp direction, normalised
  EXPECT_DOUBLE_EQ(interpretation.primitives[0].frame.position[2], 0.01 + tuning_.approach_height);
  // from the approach point, one move
  Hand(interpretation.primitives[0].frame.position, kMax, 0);
  EXPECT_EQ(Routines("MOVE-HAND-TO-GRASP")
                .Interpret({"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""}, world_)
                .primitives.size(),
            1u);
}

// APPROACH's point: above the rock by look_height, look_beyond further from the head and
// look_aside across that line toward the waist axis (so the boom does not cross the rock).
TEST_F(ActionRoutinesTest, ApproachLooksFromBeyondTheRockAndAsideTowardTheWaist) {
  ActionTuning tuning = tuning_;
  tuning.eye_position = {0.0, 0.5, 1.2};  // the head left of the rock at (0.5, 0)
  tuning.waist_position = {0.0, 0.0, 0.35};
  const ObjectDescriptor& rock = *world_.FindObject("ROCK1");
  const HandFrame look = ApproachFrame(rock, tuning);
  // away from the head: (0.5, -0.5)/|..|; aside: perpendicular, the side of the waist (x < 0.5)
  const double r = 1 / std::sqrt(2.0);
  EXPECT_NEAR(look.position[0], 0.5 + tuning.look_beyond * r - tuning.look_aside * r, 1e-12);
  EXPECT_NEAR(look.position[1], -tuning.look_beyond * r - tuning.look_aside * r, 1e-12);
  EXPECT_DOUBLE_EQ(look.position[2], 0.0 + 0.01 + tuning.look_height);  // support + height
  EXPECT_EQ(look.approach, (Vec3{0, 0, -1}));
  // with the waist on the other side, the other way across
  tuning.waist_position = {1.0, 0.0, 0.35};
  const HandFrame other = ApproachFrame(rock, tuning);
  EXPECT_NEAR(other.position[0], 0.5 + tuning.look_beyond * r + tuning.look_aside * r, 1e-12);
  EXPECT_NEAR(other.position[1], -tuning.look_beyond * r + tuning.look_aside * r, 1e-12);
}

TEST_F(ActionRoutinesTest, ThePerpendicularTwinsTurnTheHandAQuarterTurnOppositeWays) {
  // the hand at the failure: over the rock, sliding along +y
  world_.AddFrame({"FAILURE-HAND-3", HandFrame{{0.5, 0.0, 0.04}, {0, 0, -1}, {0, 1, 0}}});
  auto descent = [&](const std::string& action) {
    const Interpretation interpretation =
        Routines(action).Interpret({action, {"ROCK1", "FAILURE-HAND-3"}, ""}, world_);
    EXPECT_FALSE(interpretation.error.has_value()) << action;
    EXPECT_EQ(interpretation.primitives.size(), 3u) << action;  // up, over (turned), down
    return interpretation.primitives.empty() ? HandFrame{} : interpretation.primitives.back().frame;
  };
  const HandFrame turned = descent("MOVE-HAND-TO-GRASP-PERPENDICULAR");
  const HandFrame other = descent("MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR");
  // approach (0, 0, -1) x sliding (0, 1, 0) = (1, 0, 0); the twin the opposite: the same grasp
  // across the rock with the hand rolled a half turn
  EXPECT_NEAR(turned.sliding[0], 1.0, 1e-12);
  EXPECT_NEAR(other.sliding[0], -1.0, 1e-12);
  EXPECT_NEAR(turned.sliding[1], 0.0, 1e-12);
  EXPECT_NEAR(other.sliding[1], 0.0, 1e-12);
  EXPECT_EQ(turned.position, other.position);
  EXPECT_EQ(turned.approach, (Vec3{0, 0, -1}));
}

TEST_F(ActionRoutinesTest, OpenHandIsVerifiedByTheFingerSeparation) {
  EXPECT_EQ(JudgeOpenHand(world_, tuning_).verdict, Verdict::kTrue);
  Hand({0.3, 0, 0.3}, 0.05, 0);
  const Judgement closed = JudgeOpenHand(world_, tuning_);
  EXPECT_EQ(closed.verdict, Verdict::kFalse);
  EXPECT_EQ(closed.why, "finger separation 50.0 mm, maximum 80.0 mm");
}

TEST_F(ActionRoutinesTest, WithinGraspIsUnverifiedUnlessTheTouchSensorsConfirmIt) {
  const Judgement far = JudgeWithinGrasp(world_, "ROCK1", tuning_);
  EXPECT_EQ(far.verdict, Verdict::kFalse);
  const HandFrame grasp = GraspFrame(*world_.FindObject("ROCK1"), tuning_);
  Hand(grasp.position, kMax, 0);
  EXPECT_EQ(JudgeWithinGrasp(world_, "ROCK1", tuning_).verdict, Verdict::kUnverified);
  Hand(grasp.position, 0.04, 1.0);
  EXPECT_EQ(JudgeWithinGrasp(world_, "ROCK1", tuning_).verdict, Verdict::kTrue);
}

TEST_F(ActionRoutinesTest, GraspInitiateMarksWithinGraspAndGraspableUnverified) {
  Hand(GraspFrame(*world_.FindObject("ROCK1"), tuning_).position, kMax, 0);
  const InitiateResult initiated =
      Routines("GRASP").Initiate({"GRASP", {"ROCK1"}, ""},
                                 {{FailureKind::kPrecondition, {"WITHIN-GRASP", {"ROCK1"}}},
                                  {FailureKind::kConstraint, {"GRASPABLE", {"ROCK1"}}},
                                  {FailureKind::kPrecondition, {"UNHEARD-OF", {}}}},
                                 world_);
  ASSERT_EQ(initiated.checks.size(), 3u);
  EXPECT_EQ(initiated.checks[0].judgement.verdict, Verdict::kUnverified);
  EXPECT_EQ(initiated.checks[1].judgement.verdict, Verdict::kUnverified);
  EXPECT_EQ(initiated.checks[2].judgement.verdict, Verdict::kUnverified);
  EXPECT_EQ(initiated.checks[2].judgement.why, "no check of UNHEARD-OF is programmed for GRASP");
}

TEST_F(ActionRoutinesTest, InitiateChecksParameterTypes) {
  const InitiateResult initiated =
      Routines("LETGO").Initiate({"LETGO", {"ROCK1", "STATION7"}, ""}, {}, world_);
  EXPECT_EQ(initiated.parameter_error, "STATION7 is not a known station");
  EXPECT_EQ(Routines("GRASP").Initiate({"GRASP", {"STATION1"}, ""}, {}, world_).parameter_error,
            "STATION1 names a station or frame, not an object");
}

TEST_F(ActionRoutinesTest, GraspFinishUpSetsAbstractLocationGraspStateAndGraspHeight) {
  Hand({0.5, 0, 0.012}, 0.038, 5.0);
  ASSERT_TRUE(Routines("GRASP").FinishUp({"GRASP", {"ROCK1"}, ""}, {}, &world_).ok());
  EXPECT_EQ(world_.FindObject("ROCK1")->abstract_location(), AbstractLocation::InHand());
  EXPECT_EQ(world_.hand().grasp_state(), GraspState::kHolding);
  EXPECT_DOUBLE_EQ(world_.hand().grasp_height, 0.012);
  EXPECT_DOUBLE_EQ(world_.FindObject("ROCK1")->width, 0.038);  // measured by the fingers
  EXPECT_TRUE(world_.FindObject("ROCK1")->known_graspable);
}

TEST_F(ActionRoutinesTest, GraspWithNoTouchIsAFailedPostcondition) {
  Hand({0.5, 0, 0.012}, 0.0, 0.0);
  const FinishUpResult finished = Routines("GRASP").FinishUp({"GRASP", {"ROCK1"}, ""}, {}, &world_);
  EXPECT_EQ(finished.failed_postcondition, "IN-HAND(ROCK1)");
  EXPECT_EQ(world_.hand().grasp_state(), GraspState::kEmpty);
}

// The fingers touching but closed far narrower than the rock is believed wide hold an edge or a
// corner of it, or nothing: no IN-HAND (a 37 mm rock with the fingers 8 mm apart, 0.8 N).
TEST_F(ActionRoutinesTest, GraspClosedFarNarrowerThanTheBelievedWidthIsNotInHand) {
  LocateResult rock;
  rock.location = {0.5, 0.0, 0.02};
  rock.width = 0.037;
  rock.height = 0.04;
  world_.RecordLocation("ROCK1", rock, "LOCATE");
  Hand({0.5, 0, 0.035}, 0.008, 0.8);
  const FinishUpResult finished = Routines("GRASP").FinishUp({"GRASP", {"ROCK1"}, ""}, {}, &world_);
  EXPECT_EQ(finished.failed_postcondition, "IN-HAND(ROCK1)");
  EXPECT_EQ(finished.detail,
            "the fingers closed to 8.0 mm, 29.0 mm narrower than ROCK1 is believed wide (37.0 mm)");
  EXPECT_EQ(world_.hand().grasp_state(), GraspState::kEmpty);
  // within in_hand_width_tolerance (15 mm) of the believed width: held
  Hand({0.5, 0, 0.035}, 0.023, 0.8);
  EXPECT_TRUE(Routines("GRASP").FinishUp({"GRASP", {"ROCK1"}, ""}, {}, &world_).ok());
  EXPECT_DOUBLE_EQ(world_.FindObject("ROCK1")->width, 0.023);
}

TEST_F(ActionRoutinesTest, TransportPlacesTheObjectFromGraspHeightAndLetgoOccupiesTheStation) {
  Hand({0.5, 0, 0.012}, 0.04, 5.0);
  ASSERT_TRUE(Routines("GRASP").FinishUp({"GRASP", {"ROCK1"}, ""}, {}, &world_).ok());
  const Interpretation transport =
      Routines("TRANSPORT").Interpret({"TRANSPORT", {"ROCK1", "STATION1"}, ""}, world_);
  ASSERT_EQ(transport.primitives.size(), 3u);
  const Vec3 place = transport.primitives.back().frame.position;
  // the hand held the rock 12 mm above its bottom: 12 mm above the station top, plus clearance
  EXPECT_NEAR(place[2], 0.05 + 0.012 + tuning_.place_clearance, 1e-12);
  EXPECT_DOUBLE_EQ(place[0], 0.3);
  Hand(place + Vec3{0.04, 0, 0}, 0.04, 5.0);  // 40 mm off: beyond the 30 mm tolerance
  const FinishUpResult off =
      Routines("TRANSPORT").FinishUp({"TRANSPORT", {"ROCK1", "STATION1"}, ""}, {}, &world_);
  EXPECT_EQ(off.failed_postcondition, "IN-CONTACT(ROCK1, STATION1)");
  EXPECT_EQ(off.detail, "placement off by 40.0 mm, STATION-TOLERANCE-LIMIT 30.0 mm");
  Hand(place, kMax, 0);
  ASSERT_TRUE(Routines("LETGO").FinishUp({"LETGO", {"ROCK1", "STATION1"}, ""}, {}, &world_).ok());
  EXPECT_EQ(world_.FindStation("STATION1")->occupant(), "ROCK1");
  EXPECT_EQ(world_.FindObject("ROCK1")->located_by, "LETGO");  // PROVIDES LOCATION
  EXPECT_DOUBLE_EQ(world_.FindObject("ROCK1")->support_level, 0.05);
  EXPECT_TRUE(world_.IsConsistent());
}

TEST_F(ActionRoutinesTest, OpenReleasesWhatTheHandHeld) {
  world_.SetAbstractLocation("ROCK1", AbstractLocation::InHand());
  const Interpretation open = Routines("OPEN").Interpret({"OPEN", {}, ""}, world_);
  ASSERT_EQ(open.primitives.size(), 1u);
  EXPECT_EQ(open.primitives[0].kind, PrimitiveKind::kSeparate);
  EXPECT_DOUBLE_EQ(open.primitives[0].width, kMax);
  Hand({0.4, 0.1, 0.02}, kMax, 0);
  ASSERT_TRUE(Routines("OPEN").FinishUp({"OPEN", {}, ""}, {}, &world_).ok());
  EXPECT_EQ(world_.FindObject("ROCK1")->abstract_location(), AbstractLocation::OnGround());
  EXPECT_EQ(world_.FindObject("ROCK1")->location, (Vec3{0.4, 0.1, 0.02}));
}

TEST_F(ActionRoutinesTest, EveryActionHasAnFraRoutine) {
  const NodeFailure failure{FailureSource::kCompletionMessage, Completion::kSaturation, "", ""};
  const AnalysisInput input{{"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""}, failure, {}, world_};
  for (const std::string& name : library_.Names()) {
    EXPECT_TRUE(Routines(name).Fra(input).implemented) << name;
  }
}

TEST_F(ActionRoutinesTest, OnlyTheModelledActionsReadOutcomeTests) {
  const NodeFailure failure{FailureSource::kCompletionMessage, Completion::kSaturation, "", ""};
  const ActionCall call{"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""};
  const std::vector<PrimitiveReply> replies;
  const HandFrame hand;
  const MoaInput input{call, replies, hand, failure};
  for (const std::string& name : library_.Names()) {
    const TestReading reading = Routines(name).ReadFeedbackTest("HAND-ON-OBJECT", input, world_);
    if (name == "MOVE-HAND-TO-GRASP") {
      EXPECT_NE(reading.status, TestReading::Status::kUnknownTest);
    } else {
      EXPECT_EQ(reading.status, TestReading::Status::kUnknownTest) << name;
      EXPECT_EQ(reading.detail, "no test HAND-ON-OBJECT for this action") << name;
    }
  }
  EXPECT_EQ(Routines("MOVE-HAND-TO-GRASP").ReadFeedbackTest("NO-SUCH-TEST", input, world_).status,
            TestReading::Status::kUnknownTest);
}

TEST_F(ActionRoutinesTest, GraspableIsFalseForAnObjectWiderThanTheHandOpens) {
  world_.Object("ROCK1").width = 0.1;
  EXPECT_EQ(JudgeGraspable(world_, "ROCK1").verdict, Verdict::kFalse);
  world_.Object("ROCK1").width = 0.04;
  world_.Object("ROCK1").known_graspable = true;
  EXPECT_EQ(JudgeGraspable(world_, "ROCK1").verdict, Verdict::kTrue);
}

}  // namespace
}  // namespace mend::core
