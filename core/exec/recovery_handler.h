// Where the executive hands over when something goes wrong (thesis Fig 3.4): a false
// precondition goes to PLAN-PATCHER; a failure message or failed postcondition goes to
// FRA -> DECIDER -> MOA -> PLAN-PATCHER. core/ defines the interface and a default that
// achieves preconditions from the knowledge base and aborts on failures; recovery/ implements
// the thesis's analysis behind the same interface.
#ifndef MEND_CORE_EXEC_RECOVERY_HANDLER_H_
#define MEND_CORE_EXEC_RECOVERY_HANDLER_H_

#include <string>
#include <vector>

#include "core/actions/action_library.h"
#include "core/actions/action_routines.h"
#include "core/actions/primitive.h"
#include "core/kb/knowledge_base.h"
#include "core/knowledge_loader.h"
#include "core/trace/execution_trace.h"
#include "core/world/world_model.h"

namespace mend::core {

// Everything recovery may read, and the world model it may correct.
struct RecoveryContext {
  const Knowledge& knowledge;
  const ActionLibrary& actions;
  const ExecutionTrace& trace;
  int failed_node;  // its failure is recorded on it
  const NodeFailure& failure;
  const std::vector<PrimitiveReply>& replies;  // the failed node's primitives so far
  WorldModel& world;
  InformationGatherer& gatherer;
};

struct RecoveryDecision {
  enum class Kind {
    kAbort,  // give up; human aid (constraint errors, anomalies, or no recovery installed)
    kPatch,  // splice `steps` in after the failed node (Fig 3.8) and go on after them
  };
  Kind kind = Kind::kAbort;
  std::vector<Step> steps;  // actions or plans with constant arguments, e.g. MHTG-REC-PLAN1(ROCK1)
  std::string explanation;  // why: for the trace and the report

  // The two decisions, with their explanation.
  static RecoveryDecision Abort(std::string explanation) {
    return {Kind::kAbort, {}, std::move(explanation)};
  }
  static RecoveryDecision Patch(std::vector<Step> steps, std::string explanation) {
    return {Kind::kPatch, std::move(steps), std::move(explanation)};
  }
};

// A false precondition or needed information of a node about to run.
struct PreconditionContext {
  const Knowledge& knowledge;
  const ExecutionTrace& trace;
  int node;
  const ConditionCheck& check;
  const WorldModel& world;
};

class RecoveryHandler {
 public:
  virtual ~RecoveryHandler() = default;

  // PLAN-PATCHER for a false precondition: the steps to run first, or none when it cannot be
  // achieved (the executive then reports a precondition failure to Recover). The default
  // asks the knowledge base (FindAchievingSteps).
  virtual std::vector<Step> AchievePrecondition(const PreconditionContext& context);

  // A failure message or failed postcondition (or an unachievable precondition, constraint or
  // bad parameter) of `context.failed_node`: analyse and decide.
  virtual RecoveryDecision Recover(RecoveryContext& context) = 0;
};

// core's default: achieves preconditions from the knowledge base and, on any failure, aborts
// with a report of the failure, the node and its unverified marks (no recovery installed).
class AbortRecoveryHandler : public RecoveryHandler {
 public:
  RecoveryDecision Recover(RecoveryContext& context) override;
};

// The report for an abort at `context.failed_node`: the plan, the node, the failure, the
// unverified marks of the failed node and `reason`.
std::string AbortReport(const RecoveryContext& context, const std::string& reason);

// An action that achieves `condition`: one whose RESULT (precondition) or FINDS (information)
// matches it and whose parameters its arguments all bind; the one with the fewest
// preconditions and needed information wins (OPEN for OPEN-HAND, LOCATE for LOCATION(ROCK1),
// MOVE-HAND-TO-GRASP(ROCK1) for WITHIN-GRASP(ROCK1)). Empty for constraints and when none fits.
std::vector<Step> FindAchievingSteps(const KnowledgeBase& kb, const Condition& condition);

}  // namespace mend::core

#endif  // MEND_CORE_EXEC_RECOVERY_HANDLER_H_
