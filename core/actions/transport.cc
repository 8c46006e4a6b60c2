// TRANSPORT(object, station) (thesis 3.4.1 1d): carry the grasped object to the station until
// it gently bumps onto it.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

// TRANSPORT's third primitive lowers the rock onto the station (see Interpret).
constexpr std::size_t kLoweringPrimitive = 3;

class Transport : public ActionRoutines {
 public:
  explicit Transport(const ActionTuning& tuning)
      : ActionRoutines("TRANSPORT", {ParamKind::kObject, ParamKind::kStation}, tuning) {}

  // MaxMoves: up to the carry height, over the place, down onto it.
  int MaxMoves() const override { return 3; }

  // INTERPRET: lift, carry over the station, lower to the placing frame computed from
  // GRASP-HEIGHT, so the object's bottom ends just above the station top.
  Interpretation Interpret(const ActionCall& call, const WorldModel& world) const override {
    const ObjectDescriptor* object = world.FindObject(Arg(call, 0));
    const StationDescriptor* station = world.FindStation(Arg(call, 1));
    if (object == nullptr || station == nullptr) return {{}, "unknown object or station"};
    const HandFrame& hand = world.hand().frame;
    const HandFrame place = PlaceFrame(*station, world.hand(), *object, tuning());
    const double carry =
        std::max(hand.position[2], place.position[2]) + tuning().transport_clearance;
    return {{Primitive::MoveTo(AtHeight(hand, carry)), Primitive::MoveTo(AtHeight(place, carry)),
             Primitive::MoveTo(place)},
            std::nullopt};
  }

  // FINISH-UP: the object still felt, and the placement within STATION-TOLERANCE-LIMIT.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    const std::string& object = Arg(call, 0);
    const StationDescriptor& station = *world->FindStation(Arg(call, 1));
    if (!TouchActive(world->hand(), tuning())) {
      return FinishUpResult::Failed("IN-HAND(" + object + ")", "no touch after the transport");
    }
    const Vec3 error = world->hand().frame.position - station.location;
    const double horizontal = std::hypot(error[0], error[1]);
    if (horizontal > station.tolerance_limit) {
      char detail[128];
      std::snprintf(detail, sizeof detail,
                    "placement off by %.1f mm, STATION-TOLERANCE-LIMIT %.1f mm", horizontal * 1e3,
                    station.tolerance_limit * 1e3);
      return FinishUpResult::Failed("IN-CONTACT(" + object + ", " + station.name + ")", detail);
    }
    world->Object(object).known_movable = true;
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE (4.6.5): on SATURATION, touch sensors still active rule out PROPPED (and a
  // lost IN-HAND); a hand that has not moved rules out SERVO-ERROR and COLLISION, and a hand
  // that moved still holding the rock rules out MOVABLE; saturating on the final lowering
  // leaves an occupied station (NOT-AT) possible. TOLERANCE-EXCEEDED or a placement off the
  // station is SERVO-ERROR; a rock no longer felt after the move was PROPPED or not IN-HAND.
  // NOT-REACHABLE (the arm did not move) is no servo error: nothing of the model explains it.
  FraResult Fra(const AnalysisInput& input) const override {
    const std::string& rock = Arg(input.call, 0);
    const FailureReasonRef servo = Reason(FailureKind::kOperational, "SERVO-ERROR");
    const FailureReasonRef collision = Reason(FailureKind::kOperational, "COLLISION");
    const FailureReasonRef propped = Reason(FailureKind::kOperational, "PROPPED", {rock});
    const FailureReasonRef movable = Reason(FailureKind::kConstraint, "MOVABLE", {rock});
    const FailureReasonRef in_hand = Reason(FailureKind::kPrecondition, "IN-HAND", {rock});
    const FailureReasonRef not_at =
        Reason(FailureKind::kPrecondition, "NOT-AT", {"?r", Arg(input.call, 1)});
    if (input.failure.source == FailureSource::kPostcondition) {
      if (input.failure.what.rfind("IN-HAND", 0) == 0) {
        return FraVerdict({propped, in_hand}, {}, "no touch after the transport");
      }
      return FraVerdict({servo}, {}, "placement outside STATION-TOLERANCE-LIMIT");
    }
    const PrimitiveReply* reply = FailedReply(input);
    if (reply != nullptr && reply->completion == Completion::kNotReachable) {
      return FraVerdict({}, {}, "NOT-REACHABLE: the frame over the station is out of reach");
    }
    if (reply == nullptr || !Saturated(*reply)) {
      return FraVerdict({servo}, {}, "TOLERANCE-EXCEEDED without SATURATION: SERVO-ERROR");
    }
    const HeldMotion held = ReadHeldMotion(*reply, input, tuning());
    std::vector<FailureReasonRef> possible;
    if (!held.touch) possible.insert(possible.end(), {propped, in_hand});
    if (held.moved) possible.insert(possible.end(), {servo, collision});
    if (!held.moved || !held.touch) possible.push_back(movable);
    if (input.replies.size() == kLoweringPrimitive) possible.push_back(not_at);
    return FraVerdict(possible, {}, held.Describe());
  }

 protected:
  // INITIATE: the object is in the hand, the station unoccupied; MOVABLE is verified only by
  // having carried the object before.
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    const std::string& name = condition.what.name;
    if (name == "IN-HAND") return JudgeInHand(world, Arg(call, 0), tuning());
    if (name == "NOT-AT") return JudgeStationFree(world, Arg(call, 1));
    if (name == "MOVABLE") return JudgeMovable(world, Arg(call, 0));
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeTransport(const ActionTuning& tuning) {
  return std::make_unique<Transport>(tuning);
}

}  // namespace mend::core
