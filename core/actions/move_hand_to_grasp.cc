// MOVE-HAND-TO-GRASP(object) (thesis 3.4.1 1a): position the hand so the fingers surround the
// object; a specialisation of MOVETO whose purpose is known, so failures can be explained.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"
#include "core/actions/jpl_actions.h"
#include "core/actions/outcome_tests.h"

namespace mend::core {
namespace {

class MoveHandToGrasp : public ActionRoutines {
 public:
  explicit MoveHandToGrasp(const ActionTuning& tuning)
      : ActionRoutines("MOVE-HAND-TO-GRASP", {ParamKind::kObject}, tuning) {}

  // MaxMoves: to the approach point above the object (left out when the hand is there), then down
  // to the grasp frame.
  int MaxMoves() const override { return 2; }

  // INTERPRET: the grasp frame from the object descriptor (position at the object, height
  // clipped above the support level; approach straight down; sliding along the grasp
  // direction the EYE suggested). Unless the hand is already there, it goes first to the
  // approach point above the object, a via frame (3.3.4) so it descends onto the object
  // rather than sweeping into it.
  Interpretation Interpret(const ActionCall& call, const WorldModel& world) const override {
    const ObjectDescriptor* object = world.FindObject(Arg(call, 0));
    if (object == nullptr || !object->located) return {{}, "no LOCATION of " + Arg(call, 0)};
    Interpretation result;
    const HandFrame via = AboveFrame(*object, tuning());
    if (Norm(world.hand().frame.position - via.position) > tuning().at_point_tolerance) {
      result.primitives.push_back(Primitive::MoveTo(via));
    }
    result.primitives.push_back(Primitive::MoveTo(GraspFrame(*object, tuning())));
    return result;
  }

  // FINISH-UP: the fingers must surround the object without touching it; a touch means the
  // hand came down on it (the outcomes of Fig 5.2).
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    if (TouchActive(world->hand(), tuning())) {
      return FinishUpResult::Failed("WITHIN-GRASP(" + Arg(call, 0) + ")",
                                    "a touch sensor is activated after the move");
    }
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE (Fig 4.4, 4.6.1, 4.6.2): SATURATION? no: SERVO-ERROR (LOCATION and
  // NOT-GRASPABLE unlikely); yes: NEAR-DESTINATION (the fingertips near the object as believed,
  // and the fingers not tilted from the grasp frame)? no: COLLISION; yes: PESV (position along the
  // sliding vector, and orientation)? yes: SERVO-ERROR; no: LOCATION, and NOT-GRASPABLE unless the
  // EYE saw the rock clearly narrower than the open hand. A touch after the move (FINISH-UP) means
  // the fingers came down off-centre: SERVO-ERROR with PESV, else LOCATION. NOT-REACHABLE: the
  // grasp frame is out of the arm's reach, which nothing of the model explains (no servo error: the
  // arm did not move).
  FraResult Fra(const AnalysisInput& input) const override {
    const std::string& rock = Arg(input.call, 0);
    const FailureReasonRef servo = Reason(FailureKind::kOperational, "SERVO-ERROR");
    const FailureReasonRef collision = Reason(FailureKind::kOperational, "COLLISION");
    const FailureReasonRef location = Reason(FailureKind::kInformation, "LOCATION", {rock});
    const FailureReasonRef graspable = Reason(FailureKind::kConstraint, "GRASPABLE", {rock});
    const PrimitiveReply* reply = FailedReply(input);
    const ObjectDescriptor* object = input.world.FindObject(rock);
    if (reply == nullptr || object == nullptr) return FraVerdict({}, {}, "no move was made");
    const bool pesv = Pesv(reply->arm, tuning());
    const std::string error = DescribePesv(reply->arm);
    if (input.failure.source == FailureSource::kPostcondition) {
      if (pesv) return FraVerdict({servo}, {location}, "touch after the move; " + error + ": PESV");
      return FraVerdict({location}, {servo}, "touch after the move; " + error + ": no PESV");
    }
    if (reply->completion == Completion::kNotReachable) {
      return FraVerdict({}, {}, "NOT-REACHABLE: the grasp frame is out of reach");
    }
    if (!Saturated(*reply)) {
      return FraVerdict({servo}, {location, graspable},
                        "TOLERANCE-EXCEEDED without SATURATION: SERVO-ERROR");
    }
    const HandFrame destination = GraspFrame(*object, tuning());
    const std::string distance =
        "fingertips " +
        Millimetres(DistanceFromObject(Fingertips(reply->arm.hand, tuning()), *object)) + " from " +
        rock + " as believed, fingers tilted " +
        Radians(ApproachTilt(destination, reply->arm.hand));
    if (!NearDestination(reply->arm, destination, *object, tuning())) {
      return FraVerdict({collision}, {}, "SATURATION, not NEAR-DESTINATION (" + distance + ")");
    }
    if (pesv) {
      return FraVerdict({servo}, {}, "SATURATION, NEAR-DESTINATION, PESV (" + error + ")");
    }
    const std::string why =
        "SATURATION, NEAR-DESTINATION (" + distance + "), no PESV (" + error + ")";
    if (object->width < input.world.hand().max_separation - tuning().graspable_margin) {
      return FraVerdict({location}, {graspable},
                        why + "; estimated width " + Millimetres(object->width) + " fits the hand");
    }
    return FraVerdict({location, graspable}, {}, why);
  }

  // MOA-ROUTINE (5.2.2, 5.2.3): the tests of model MHTG-OUTCOMES.
  TestReading ReadFeedbackTest(std::string_view test, const MoaInput& input,
                               const WorldModel& world) const override {
    return ReadHandToGraspFeedback(test, input, world, tuning());
  }
  TestReading RunInformationTest(std::string_view test, const MoaInput& input,
                                 InformationGatherer& gatherer, WorldModel* world) const override {
    return RunHandToGraspInformationTest(test, input, gatherer, world, tuning());
  }

 protected:
  // INITIATE (3.4.1 1a): "check that the hand is empty, that the fingers are open, and that
  // the object is graspable"; and that its LOCATION is known.
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    const std::string& name = condition.what.name;
    if (name == "EMPTY-HAND") return JudgeEmptyHand(world, tuning());
    if (name == "OPEN-HAND") return JudgeOpenHand(world, tuning());
    if (name == "GRASPABLE") return JudgeGraspable(world, Arg(call, 0));
    if (name == "LOCATION") return JudgeLocationKnown(world, Arg(call, 0));
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeMoveHandToGrasp(const ActionTuning& tuning) {
  return std::make_unique<MoveHandToGrasp>(tuning);
}

}  // namespace mend::core
