// LOCATE(object) (thesis 3.4.2 1): the EYE finds the object; FINISH-UP creates its descriptor.
#include "core/actions/fra_tests.h"
#include "core/actions/jpl_actions.h"

namespace mend::core {
namespace {

class Locate : public ActionRoutines {
 public:
  explicit Locate(const ActionTuning& tuning)
      : ActionRoutines("LOCATE", {ParamKind::kObject}, tuning) {}

  // INTERPRET: one EYE primitive.
  Interpretation Interpret(const ActionCall& call, const WorldModel& /*world*/) const override {
    return {{Primitive::Locate(Arg(call, 0))}, std::nullopt};
  }

  // FINISH-UP: a new descriptor from what the EYE returned (a NOT-FOUND never gets here: it
  // is a failure message).
  FinishUpResult FinishUp(const ActionCall& call, const std::vector<PrimitiveReply>& replies,
                          WorldModel* world) const override {
    return RecordLocateReply(call, replies, name(), world);
  }

  // FRA-ROUTINE: NOT-FOUND is not INACCURACY (which never triggers: 4.6.2); an object out of
  // view is nothing MEND can correct.
  FraResult Fra(const AnalysisInput& input) const override {
    return FraVerdict({}, {}, "the EYE did not find " + Arg(input.call, 0));
  }
};

}  // namespace

std::unique_ptr<ActionRoutines> MakeLocate(const ActionTuning& tuning) {
  return std::make_unique<Locate>(tuning);
}

}  // namespace mend::core
