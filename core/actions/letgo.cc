// LETGO(object, station) (thesis 3.4.1 2c): open the fingers to release the object at the
// station.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class Letgo : public ActionRoutines {
 public:
  explicit Letgo(const ActionTuning& tuning)
      : ActionRoutines("LETGO", {ParamKind::kObject, ParamKind::kStation}, tuning) {}

  Interpretation Interpret(const ActionCall& /*call*/, const WorldModel& world) const override {
    return {{Primitive::Separate(world.hand().max_separation)}, std::nullopt};
  }

  // FINISH-UP: the hand open and no longer touching; station OCCUPANCY and the object's
  // ABSTRACT-LOCATION AT(station) together; the LOCATION it provides: under the hand, resting
  // on the station top.
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    const std::string& object = Arg(call, 0);
    const StationDescriptor& station = *world->FindStation(Arg(call, 1));
    const Judgement open = JudgeOpenHand(*world, tuning());
    if (open.verdict != Verdict::kTrue) return FinishUpResult::Failed("OPEN-HAND", open.why);
    if (TouchActive(world->hand(), tuning())) {
      return FinishUpResult::Failed("EMPTY-HAND", "a touch sensor is still activated");
    }
    const Vec3 hand = world->hand().frame.position;
    world->SetAbstractLocation(object, AbstractLocation::At(station.name));
    ObjectDescriptor& descriptor = world->Object(object);
    descriptor.location = {hand[0], hand[1], station.location[2] + descriptor.height / 2};
    descriptor.support_level = station.location[2];
    descriptor.located = true;
    descriptor.located_by = name();
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE: fingers that do not open, or still feel something once open, are a failure of
  // the hand, which no reason of LETGO's model explains.
  FraResult Fra(const AnalysisInput& input) const override {
    return FraVerdict({}, {}, "the hand did not let go (" + input.failure.what + ")");
  }

 protected:
  // INITIATE: "verifies that there is an object in hand and that hand is at the station".
  Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                           const WorldModel& world) const override {
    if (condition.what.name == "IN-CONTACT") {
      return JudgeInContact(world, Arg(call, 0), Arg(call, 1), tuning());
    }
    if (condition.what.name == "TOUCHING-HAND")
      return JudgeTouchingHand(world, Arg(call, 0), tuning());
    return ActionRoutines::CheckCondition(condition, call, world);
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeLetgo(const ActionTuning& tuning) {
  return std::make_unique<Letgo>(tuning);
}

}  // namespace mend::core
