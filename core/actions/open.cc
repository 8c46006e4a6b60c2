// OPEN (Appendix 1): SEPARATE the fingers to their maximum.
#include "core/actions/belief_checks.h"
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class Open : public ActionRoutines {
 public:
  explicit Open(const ActionTuning& tuning) : ActionRoutines("OPEN", {}, tuning) {}

  Interpretation Interpret(const ActionCall& /*call*/, const WorldModel& world) const override {
    return {{Primitive::Separate(world.hand().max_separation)}, std::nullopt};
  }

  // FINISH-UP: OPEN-HAND verified by the separation; whatever the hand held or touched is
  // let go where it is (ON-GROUND, at the hand's position).
  FinishUpResult FinishUp(const ActionCall& /*call*/,
                          const std::vector<PrimitiveReply>& /*replies*/,
                          WorldModel* world) const override {
    const Judgement open = JudgeOpenHand(*world, tuning());
    if (open.verdict != Verdict::kTrue) return FinishUpResult::Failed("OPEN-HAND", open.why);
    ReleaseHeldObject(world);
    return FinishUpResult::Ok();
  }

  // FRA-ROUTINE: OPEN's model has no failure reasons.
  FraResult Fra(const AnalysisInput& input) const override {
    return FraVerdict({}, {}, "the fingers did not open (" + input.failure.what + ")");
  }

 private:
  static void ReleaseHeldObject(WorldModel* world) {
    const std::string object = world->hand().grasp_object();
    if (object.empty()) return;
    const Vec3 at = world->ObjectLocation(object);
    world->SetAbstractLocation(object, AbstractLocation::OnGround());
    world->Object(object).location = at;
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeOpen(const ActionTuning& tuning) {
  return std::make_unique<Open>(tuning);
}

}  // namespace mend::core
