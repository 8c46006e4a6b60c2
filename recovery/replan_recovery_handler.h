// Policy `replan`: the approach the thesis argues against (1.3, after SHAKEY's PLANEX and its
// triangle tables, Fikes 71). On a failure, discard every belief the failed action used (its
// preconditions and needed information), LOCATE its object again, and re-enter the plan at the
// latest step, at or before the failed one, whose kernel holds in the believed world: the patch
// is LOCATE followed by the plan's steps from there through the failed step, and the rest of the
// plan runs after it as before. No failure reason analysis: it cannot tell that a servo error
// needs only a new move, nor that LOCATE itself is what went wrong.
#ifndef MEND_RECOVERY_REPLAN_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_REPLAN_RECOVERY_HANDLER_H_

#include <optional>
#include <string>
#include <vector>

#include "recovery/fra_recovery_handler.h"

namespace mend::recovery {

//----------------------------------------------------------------------------------------------
// The triangle table of the plan executed so far

// A step of the original plan a replan may re-enter at.
struct PlanStep {
  int node = -1;  // its node in the trace (the PLAN node; the failed node when it has none)
  core::ActionCall call;
};

// The original plan through the failed step of `trace`: the PLAN nodes before node
// `failed_node`, up to the PLAN node of the same action when the failed node is a recovery or
// precondition node that repeats one (else the failed node itself ends the list).
std::vector<PlanStep> PlanThroughFailure(const core::ExecutionTrace& trace, int failed_node);

// The beliefs the failed `call` used: its PRECONDITION and NEEDED conditions, instantiated.
std::vector<core::Proposition> BeliefsUsedBy(const core::KnowledgeBase& kb,
                                             const core::ActionCall& call);

// Why the kernel of `segment` does not hold in `world`, or nothing when it does. The kernel is
// every PRECONDITION, CONSTRAINT and NEEDED condition of a step of `segment` not supplied
// before it (by `supplied` or by a RESULT, FINDS or PROVIDES of an earlier step of the
// segment); a condition holds when its action's INITIATE does not judge it FALSE, and a
// `discarded` one only when INITIATE verifies it TRUE from feedback.
std::optional<std::string> KernelViolation(const core::Knowledge& knowledge,
                                           const core::ActionLibrary& actions,
                                           const std::vector<core::ActionCall>& segment,
                                           std::vector<core::Proposition> supplied,
                                           const std::vector<core::Proposition>& discarded,
                                           const core::WorldModel& world);

//----------------------------------------------------------------------------------------------
// The policy

// What replanning decided about one failure, before the budget has its say.
struct Replanning {
  std::vector<core::Proposition> discarded;  // the failed action's beliefs, now unverified
  std::vector<std::string> relocated;        // the objects whose LOCATION is found again
  std::vector<core::ActionCall> locate;      // the sensing steps that find it
  std::optional<PlanStep> reentry;           // the plan step re-entered at; none: human aid
  PatchPlan patch;                           // locate, then the plan from reentry; or why not
};

// Replans the failure of `context`: the objects the failed action is about (the plan's when it
// names none) are to be located again, so the re-entry step is chosen in a belief that has
// forgotten their LOCATION and the failed action's beliefs.
Replanning Replan(const core::RecoveryContext& context);

// Forgets in `world` the LOCATION of each object `replanning` locates again: until its LOCATE
// has run, nothing may rest on it.
void ForgetRelocated(const Replanning& replanning, core::WorldModel* world);

class ReplanRecoveryHandler : public BudgetedRecoveryHandler {
 public:
  explicit ReplanRecoveryHandler(FraOptions options = {})
      : BudgetedRecoveryHandler(options.max_patches) {}

  // Replans and, within the budget, splices in the patch (forgetting the LOCATION it finds
  // again); records an episode without explanation.
  core::RecoveryDecision Recover(core::RecoveryContext& context) override;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_REPLAN_RECOVERY_HANDLER_H_
