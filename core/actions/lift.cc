// LIFT(object): raise the held object straight up off its support. Not an action of the
// thesis: PICKUP (2.6, Fig 4.5) ends with GRASP, which leaves the rock on the ground; our
// PICKUP ends with LIFT so that a pick-up really picks the rock up. COLLECT does not use it:
// TRANSPORT lifts by itself, and 4.6.5 needs TRANSPORT to be the first motion of a held rock.
#include <algorithm>
#include <cstdio>

#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class Lift : public ActionRoutines {
 public:
  explicit Lift(const ActionTuning& tuning)
      : ActionRoutines("LIFT", {ParamKind::kObject}, tuning) {}

  // MaxMoves: straight up.
  int MaxMoves() const override { return 1; }

  // INTERPRET: one MOVETO, the hand's frame raised by the lift height.
  Interpretation Interpret(const ActionCall& /*call*/, const WorldModel& world) const override {
    const HandFrame& hand = world.hand().frame;
    return {{Primitive::MoveTo(AtHeight(hand, hand.position[2] + tuning().lift_height))},
            std::nullopt};
  }

  // FINISH-UP: the object must still be felt between the fingers once raised; an object that
  // slipped out is the failed postcondition IN-HAND. A carried object has proved MOVABLE.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    const std::string& object = Arg(call, 0);
    if (!TouchActive(world->hand(), tuning())) {
      return FinishUpResult::Failed("IN-HAND(" + object + ")",
                                    "no touch once raised: the object slipped out");
    }
    world->Object(object).known_movable = true;
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE (as TRANSPORT, 4.6.5): on SATURATION, touch still active and the hand not
  // moved leaves MOVABLE; a hand that moved, COLLISION; no touch, IN-HAND (and MOVABLE: the
  // rock stayed down). TOLERANCE-EXCEEDED is SERVO-ERROR. No touch once raised leaves what
  // GRASP's (4.6.4) leaves for fingers that closed on nothing: the grip (IN-HAND: too heavy,
  // too slippery) and WITHIN-GRASP (held off-centre, from a wrong LOCATION).
  FraResult Fra(const AnalysisInput& input) const override {
    const std::string& rock = Arg(input.call, 0);
    const FailureReasonRef movable = Reason(FailureKind::kConstraint, "MOVABLE", {rock});
    const FailureReasonRef in_hand = Reason(FailureKind::kPrecondition, "IN-HAND", {rock});
    const FailureReasonRef within = Reason(FailureKind::kPrecondition, "WITHIN-GRASP", {rock});
    if (input.failure.source == FailureSource::kPostcondition) {
      // both pads bore on the object when it was grasped: it was between them, and the grip
      // did not hold it (SLIDE-OUT); one pad hardly pressing: a grasp by an edge, off the
      // object's centre (WITHIN-GRASP)
      const HandDescriptor& hand = input.world.hand();
      const double weaker = std::min(hand.grasp_left_touch, hand.grasp_right_touch);
      char why[200];
      if (weaker >= tuning().bearing_pad_force) {
        std::snprintf(why, sizeof why,
                      "no touch once raised, from a grasp both pads bore (%.1f / %.1f N): the "
                      "object slid out of the grip",
                      hand.grasp_left_touch, hand.grasp_right_touch);
        return FraVerdict({in_hand, Reason(FailureKind::kOperational, "SLIDE-OUT")}, {}, why);
      }
      std::snprintf(why, sizeof why,
                    "no touch once raised, from a grasp one pad hardly bore (%.1f / %.1f N): "
                    "the object was held by an edge",
                    hand.grasp_left_touch, hand.grasp_right_touch);
      return FraVerdict({in_hand, within}, {}, why);
    }
    const PrimitiveReply* reply = FailedReply(input);
    if (reply == nullptr || !Saturated(*reply)) return ServoOrCollision(input);
    const HeldMotion held = ReadHeldMotion(*reply, input, tuning());
    std::vector<FailureReasonRef> possible;
    if (!held.touch) possible.push_back(in_hand);
    if (held.moved) possible.push_back(Reason(FailureKind::kOperational, "COLLISION"));
    if (!held.moved || !held.touch) possible.push_back(movable);
    return FraVerdict(possible, {}, held.Describe());
  }

 protected:
  // INITIATE: the object in the hand (touch); MOVABLE only if it has been carried before;
  // WITHIN-GRASP never (nothing senses where between the fingers the object is).
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    const std::string& name = condition.what.name;
    if (name == "IN-HAND") return JudgeInHand(world, Arg(call, 0), tuning());
    if (name == "MOVABLE") return JudgeMovable(world, Arg(call, 0));
    if (name == "WITHIN-GRASP") {
      return {Verdict::kUnverified,
              "where a held object sits between the fingers is not sensed (the touch sensors "
              "say only that it touches)"};
    }
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeLift(const ActionTuning& tuning) {
  return std::make_unique<Lift>(tuning);
}

}  // namespace mend::core
