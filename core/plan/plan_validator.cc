#include "core/plan/plan_validator.h"

#include <algorithm>
#include <set>
#include <tuple>

#include "core/suggest.h"

namespace mend::core {
namespace {

std::string Arity(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " argument" : " arguments");
}

std::string ParamList(const std::vector<std::string>& params) {
  std::string text = "(";
  for (std::size_t i = 0; i < params.size(); ++i) text += (i ? ", " : "") + params[i];
  return text + ")";
}

// Depth-first search for a call cycle through `plan`; fills `path` with the cycle when found.
bool FindCycle(const PlanLibrary& plans, const PlanDefinition& plan, std::vector<std::string>* path,
               std::set<std::string>* done) {
  if (std::find(path->begin(), path->end(), plan.name) != path->end()) {
    path->push_back(plan.name);
    return true;
  }
  if (done->count(plan.name) != 0) return false;
  path->push_back(plan.name);
  for (const Step& step : plan.steps) {
    const PlanDefinition* callee = plans.Find(step.name);
    if (callee != nullptr && FindCycle(plans, *callee, path, done)) return true;
  }
  path->pop_back();
  done->insert(plan.name);
  return false;
}

}  // namespace

std::vector<Diagnostic> CheckStepReference(const Step& step, const KnowledgeBase& kb,
                                           const PlanLibrary& plans) {
  std::vector<Diagnostic> diagnostics;
  const std::vector<std::string>* params = nullptr;
  std::string kind;
  if (const ActionModel* action = kb.FindAction(step.name)) {
    params = &action->params;
    kind = "action";
  } else if (const PlanDefinition* plan = plans.Find(step.name)) {
    params = &plan->params;
    kind = "plan";
  }
  if (params == nullptr) {
    std::vector<std::string> names = kb.ActionNames();
    for (const std::string& name : plans.Names()) names.push_back(name);
    diagnostics.push_back(MakeError(
        step.location,
        "'" + step.name + "' is neither an action nor a plan" + DidYouMean(step.name, names)));
  } else if (params->size() != step.args.size()) {
    diagnostics.push_back(MakeError(
        step.location, kind + " " + step.name + " takes " + Arity(params->size()) + " " +
                           ParamList(*params) + ", got " + std::to_string(step.args.size())));
  }
  return diagnostics;
}

std::vector<Diagnostic> ValidatePlans(const PlanLibrary& plans, const KnowledgeBase& kb) {
  std::vector<Diagnostic> diagnostics;
  std::set<std::string> done;
  for (const std::string& name : plans.Names()) {
    const PlanDefinition& plan = *plans.Find(name);
    if (const ActionModel* action = kb.FindAction(name)) {
      diagnostics.push_back(MakeError(
          plan.location, "plan '" + name + "' has the name of an action defined at " +
                             action->location.file + ":" + std::to_string(action->location.line)));
    }
    for (const Step& step : plan.steps) {
      for (Diagnostic& d : CheckStepReference(step, kb, plans)) diagnostics.push_back(std::move(d));
    }
    std::vector<std::string> path;
    if (done.count(name) == 0 && FindCycle(plans, plan, &path, &done)) {
      std::string cycle;
      for (const std::string& p : path) cycle += (cycle.empty() ? "" : " -> ") + p;
      const PlanDefinition& first = *plans.Find(path.back());
      diagnostics.push_back(
          MakeError(first.location, "plan '" + first.name + "' calls itself: " + cycle));
    }
  }
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return std::tie(a.location.file, a.location.line, a.location.column) <
                            std::tie(b.location.file, b.location.line, b.location.column);
                   });
  return diagnostics;
}

}  // namespace mend::core
