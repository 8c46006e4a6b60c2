#include "core/actions/recovery_moves.h"

#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"

namespace mend::core {

std::vector<Primitive> RaiseOverAndDescend(const WorldModel& world, const ObjectDescriptor& object,
                                           const HandFrame& target, const ActionTuning& tuning) {
  const double travel = object.support_level + object.height + tuning.approach_height;
  HandFrame up = world.hand().frame;
  up.position[2] = std::max(up.position[2], travel);
  HandFrame over = target;
  over.position[2] = travel;
  HandFrame down = target;
  ObjectDescriptor there = object;
  there.location[0] = target.position[0];
  there.location[1] = target.position[1];
  down.position[2] = GraspFrame(there, tuning).position[2];
  return {Primitive::MoveTo(up), Primitive::MoveTo(over), Primitive::MoveTo(down)};
}

Interpretation MoveFromFailureFrame(const ActionCall& call, const WorldModel& world,
                                    const ActionTuning& tuning,
                                    const std::function<HandFrame(const HandFrame&)>& target) {
  const ObjectDescriptor* object = world.FindObject(Arg(call, 0));
  const FrameDescriptor* failure = world.FindFrame(Arg(call, 1));
  if (object == nullptr || !object->located) return {{}, "no LOCATION of " + Arg(call, 0)};
  if (failure == nullptr) return {{}, "no frame " + Arg(call, 1)};
  return {RaiseOverAndDescend(world, *object, target(failure->frame), tuning), std::nullopt};
}

FinishUpResult SettleAroundObject(const ActionCall& call,
                                  const std::vector<PrimitiveReply>& /*replies*/,
                                  const std::string& by, const ActionTuning& tuning,
                                  WorldModel* world) {
  const std::string& name = Arg(call, 0);
  if (TouchActive(world->hand(), tuning)) {
    return FinishUpResult::Failed("WITHIN-GRASP(" + name + ")",
                                  "a touch sensor is activated after the move");
  }
  ObjectDescriptor& object = world->Object(name);
  object.location[0] = world->hand().frame.position[0];
  object.location[1] = world->hand().frame.position[1];
  object.located_by = by;
  return FinishUpResult::Ok();
}

FraResult SearchFra(const AnalysisInput& input, std::vector<FailureReasonRef> unreachable,
                    const std::string& unreachable_why) {
  const FailureReasonRef servo = Reason(FailureKind::kOperational, "SERVO-ERROR");
  const FailureReasonRef location =
      Reason(FailureKind::kInformation, "LOCATION", {Arg(input.call, 0)});
  if (input.failure.source == FailureSource::kPostcondition) {
    return FraVerdict({location}, {servo}, "a touch after the move: the object is not there");
  }
  const PrimitiveReply* reply = FailedReply(input);
  if (reply == nullptr) return FraVerdict({}, {}, "no move was made");
  if (reply->completion == Completion::kNotReachable) {
    return FraVerdict(std::move(unreachable), {}, "NOT-REACHABLE: " + unreachable_why);
  }
  if (!Saturated(*reply)) {
    return FraVerdict({servo}, {location}, "TOLERANCE-EXCEEDED without SATURATION: SERVO-ERROR");
  }
  return FraVerdict({location}, {servo}, "SATURATION: the hand met the object on the way");
}

}  // namespace mend::core
