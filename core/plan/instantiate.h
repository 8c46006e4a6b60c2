// Plan instantiation (thesis 2.6): bind a plan's parameters to constants, PICKUP(ROCK1), and
// expand the plans it calls into the sequence of action calls the execution trace is built of.
#ifndef MEND_CORE_PLAN_INSTANTIATE_H_
#define MEND_CORE_PLAN_INSTANTIATE_H_

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/kb/knowledge_base.h"
#include "core/plan/plan.h"

namespace mend::core {

// One action applied to constants, as it will be executed.
struct ActionCall {
  std::string action;
  std::vector<std::string> args;
  std::string origin;  // the chain of plans it came from, e.g. "COLLECT/PICKUP"

  friend bool operator==(const ActionCall& a, const ActionCall& b) {
    return a.action == b.action && a.args == b.args;
  }
};

// "GRASP(ROCK1)".
std::string ToString(const ActionCall& call);

// Instantiates `name` (a plan, or a single action) with `args`, which must be upper-case
// constants, one per parameter. Reports an unknown name (with a suggestion), unbound
// parameters (too few arguments), extra arguments and non-constant arguments, located at the
// plan's definition (or `request` for an unknown name).
Parsed<std::vector<ActionCall>> InstantiatePlan(
    const PlanLibrary& plans, const KnowledgeBase& kb, const std::string& name,
    const std::vector<std::string>& args, const SourceLocation& request = {"<request>", 0, 0});

// Instantiates a step written with parameters of an enclosing context, e.g. TO-CORRECT's
// MHTG-REC-PLAN1(rock) with rock -> ROCK1, into action calls.
Parsed<std::vector<ActionCall>> InstantiateStep(const PlanLibrary& plans, const KnowledgeBase& kb,
                                                const Step& step, const Bindings& bindings);

}  // namespace mend::core

#endif  // MEND_CORE_PLAN_INSTANTIATE_H_
