// PLAN-PATCHER (thesis 4.5, 4.6): the recovery steps for an explanation. An operational error
// is corrected by its TO-CORRECT steps; a precondition error by UNDO-STEPS, re-achieving the
// precondition, REDO-STEPS; an information error by UNDO-STEPS, getting the information again,
// REDO-STEPS. Re-achieving and getting again follow the chain down to the earlier action and
// its own correction (LOCATE's INACCURACY -> LOC-ACC, 4.6.2); an initial error is re-achieved
// by the action that achieves or finds the condition. A constraint error cannot be corrected.
#ifndef MEND_RECOVERY_PLAN_PATCHER_H_
#define MEND_RECOVERY_PLAN_PATCHER_H_

#include <string>
#include <vector>

#include "core/kb/knowledge_base.h"
#include "core/knowledge_loader.h"
#include "recovery/explanation.h"
#include "recovery/failure_tree.h"

namespace mend::recovery {

struct PatchPlan {
  bool ok = false;                   // false: no recovery; ask for human aid
  std::vector<core::Step> steps;     // actions or plans with constant arguments, in order
  std::vector<std::string> actions;  // the steps expanded to actions: "APPROACH(ROCK1)", ...
  std::string why;                   // how the patch was composed, or why there is none
};

// The patch for `explanation` of `tree`, from the failure reason model in `knowledge`.
PatchPlan PatchFor(const FailureTree& tree, const Explanation& explanation,
                   const core::Knowledge& knowledge);

// Expands `plan->steps` into `plan->actions` (plans instantiated down to their actions), for
// PLAN-PATCHER's and multiple outcome analysis's patches alike. False, with `plan->why` saying
// which step cannot be run and why, when a step does not instantiate.
bool ExpandSteps(const core::Knowledge& knowledge, PatchPlan* plan);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_PLAN_PATCHER_H_
