// GRASP(object) (thesis 3.4.1 2a): close until touch and keep squeezing for a firm grip.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"
#include "core/actions/outcome_tests.h"

namespace mend::core {
namespace {

class Grasp : public ActionRoutines {
 public:
  explicit Grasp(const ActionTuning& tuning)
      : ActionRoutines("GRASP", {ParamKind::kObject}, tuning) {}

  Interpretation Interpret(const ActionCall& /*call*/, const WorldModel& /*world*/) const override {
    return {{Primitive::Grasp()}, std::nullopt};
  }

  // FINISH-UP: with a touch and the fingers stopped about as far apart as the object is
  // believed wide, the object is IN-HAND: ABSTRACT-LOCATION and GRASP-STATE together,
  // GRASP-HEIGHT from the hand; the measured finger separation is the object's width, and it
  // has now proved GRASPABLE. Fingers that close on nothing, or on much less than the object
  // (an edge or a corner of it), are a failed postcondition.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    const std::string& object = Arg(call, 0);
    const HandDescriptor& hand = world->hand();
    if (!TouchActive(hand, tuning()) || hand.finger_separation < tuning().closed_separation) {
      return FinishUpResult::Failed("IN-HAND(" + object + ")",
                                    "the fingers closed on nothing: no touch");
    }
    const ObjectDescriptor* believed = world->FindObject(object);
    if (believed != nullptr && believed->width > 0 &&
        hand.finger_separation < believed->width - tuning().in_hand_width_tolerance) {
      return FinishUpResult::Failed(
          "IN-HAND(" + object + ")",
          "the fingers closed to " + Millimetres(hand.finger_separation) + ", " +
              Millimetres(believed->width - hand.finger_separation) + " narrower than " + object +
              " is believed wide (" + Millimetres(believed->width) + ")");
    }
    world->SetAbstractLocation(object, AbstractLocation::InHand());
    world->SetGraspHeight(hand.frame.position[2]);
    world->SetGraspTouch(hand.left_touch, hand.right_touch);
    ObjectDescriptor& descriptor = world->Object(object);
    descriptor.width = hand.finger_separation;
    descriptor.known_graspable = true;
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE (4.6.4): fingers that closed on nothing, or on much less than the rock, leave
  // SLIDE-OUT and WITHIN-GRASP; a rock too large to grasp would have stopped them open, so
  // GRASPABLE is ruled out. A failure message from the fingers leaves WITHIN-GRASP and
  // GRASPABLE.
  FraResult Fra(const AnalysisInput& input) const override {
    const std::string& rock = Arg(input.call, 0);
    const FailureReasonRef slide_out = Reason(FailureKind::kOperational, "SLIDE-OUT");
    const FailureReasonRef within = Reason(FailureKind::kPrecondition, "WITHIN-GRASP", {rock});
    const FailureReasonRef graspable = Reason(FailureKind::kConstraint, "GRASPABLE", {rock});
    if (input.failure.source == FailureSource::kPostcondition) {
      const HandDescriptor& hand = input.world.hand();
      const double separation = hand.finger_separation;
      const bool on_something =
          TouchActive(hand, tuning()) && separation >= tuning().closed_separation;
      return FraVerdict({slide_out, within}, {},
                        std::string("the fingers closed on ") +
                            (on_something ? "less than the rock" : "nothing") + " (separation " +
                            Millimetres(separation) + "): nothing too wide was between them");
    }
    return FraVerdict({within, graspable}, {}, "the fingers failed: " + input.failure.what);
  }

  // MOA-ROUTINE (5.3): PISV-BUMP-TEST of model GRASP-SLIDE-OUT; no feedback test tells the
  // two sides apart.
  TestReading RunInformationTest(std::string_view test, const MoaInput& input,
                                 InformationGatherer& gatherer, WorldModel* world) const override {
    return RunGraspInformationTest(test, input, gatherer, world, tuning());
  }

 protected:
  // INITIATE (3.3, 3.4.1 2a): WITHIN-GRASP by position, true only with touch; GRASPABLE as
  // far as the width estimate tells. Both usually end UNVERIFIED (3.5's NODE-C marks).
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "WITHIN-GRASP")
      return JudgeWithinGrasp(world, Arg(call, 0), tuning());
    if (condition.what.name == "GRASPABLE") return JudgeGraspable(world, Arg(call, 0));
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeGrasp(const ActionTuning& tuning) {
  return std::make_unique<Grasp>(tuning);
}

}  // namespace mend::core
