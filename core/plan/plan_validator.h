// Checks plans against the knowledge base: every step names an action or a plan, with the
// right number of arguments, and no plan calls itself.
#ifndef MEND_CORE_PLAN_PLAN_VALIDATOR_H_
#define MEND_CORE_PLAN_PLAN_VALIDATOR_H_

#include <vector>

#include "core/diagnostic.h"
#include "core/kb/knowledge_base.h"
#include "core/plan/plan.h"

namespace mend::core {

// How deep plans may call plans (as instantiation expands them).
inline constexpr int kMaxPlanCallDepth = 32;

// Diagnostics for `step` of a plan or of the knowledge base: an action or plan that is not
// defined (with a near-miss suggestion among both), or a wrong number of arguments.
std::vector<Diagnostic> CheckStepReference(const Step& step, const KnowledgeBase& kb,
                                           const PlanLibrary& plans);

// Every diagnostic of `plans` against `kb`: undefined steps, arity, plans named like actions,
// recursion (a plan that calls itself, directly or through others) and calls nested more than
// kMaxPlanCallDepth deep. At most kMaxErrorsPerFile errors; sorted by location.
std::vector<Diagnostic> ValidatePlans(const PlanLibrary& plans, const KnowledgeBase& kb);

}  // namespace mend::core

#endif  // MEND_CORE_PLAN_PLAN_VALIDATOR_H_
