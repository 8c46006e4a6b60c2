#include "core/plan/plan_validator.h"

#include <algorithm>
#include <map>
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

// Finds call cycles and calls nested too deep, depth first, remembering how deep each finished
// plan's calls go; the recursion never goes deeper than kMaxPlanCallDepth.
class CallChecker {
 public:
  explicit CallChecker(const PlanLibrary& plans) : plans_(plans) {}

  // The depth of the calls of `plan` (1: it calls no plan), or -1 when they cycle or nest too
  // deep; path() then holds the chain of calls.
  int Depth(const PlanDefinition& plan) {
    if (const auto it = depth_.find(plan.name); it != depth_.end()) return it->second;
    if (std::find(path_.begin(), path_.end(), plan.name) != path_.end()) {
      path_.push_back(plan.name);
      return -1;
    }
    path_.push_back(plan.name);
    int depth = 1;
    for (const Step& step : plan.steps) {
      const PlanDefinition* callee = plans_.Find(step.name);
      if (callee == nullptr) continue;
      if (path_.size() >= static_cast<std::size_t>(kMaxPlanCallDepth)) {
        too_deep_ = true;
        path_.push_back(callee->name);
        return -1;
      }
      const int below = Depth(*callee);
      if (below < 0) return -1;
      if (path_.size() + static_cast<std::size_t>(below) > kMaxPlanCallDepth) {
        too_deep_ = true;
        path_.push_back(callee->name);
        return -1;
      }
      depth = std::max(depth, below + 1);
    }
    path_.pop_back();
    depth_[plan.name] = depth;
    return depth;
  }

  bool checked(const std::string& name) const { return depth_.count(name) != 0; }
  // The diagnostic for the chain found by the last Depth() of -1; resets the chain.
  Diagnostic Report() {
    std::string chain;
    for (const std::string& p : path_) chain += (chain.empty() ? "" : " -> ") + p;
    const PlanDefinition& first = *plans_.Find(path_.front());
    Diagnostic d =
        too_deep_
            ? MakeError(first.location, "plan calls nest more than " +
                                            std::to_string(kMaxPlanCallDepth) + " deep: " + chain)
            : MakeError(plans_.Find(path_.back())->location,
                        "plan " + QuoteInput(path_.back()) + " calls itself: " + chain);
    path_.clear();
    too_deep_ = false;
    return d;
  }

 private:
  const PlanLibrary& plans_;
  std::map<std::string, int> depth_;
  std::vector<std::string> path_;
  bool too_deep_ = false;
};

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
        QuoteInput(step.name) + " is neither an action nor a plan" + DidYouMean(step.name, names)));
  } else if (params->size() != step.args.size()) {
    diagnostics.push_back(MakeError(
        step.location, kind + " " + step.name + " takes " + Arity(params->size()) + " " +
                           ParamList(*params) + ", got " + std::to_string(step.args.size())));
  }
  return diagnostics;
}

std::vector<Diagnostic> ValidatePlans(const PlanLibrary& plans, const KnowledgeBase& kb) {
  std::vector<Diagnostic> diagnostics;
  const std::vector<std::string> names = plans.Names();
  DiagnosticSink sink(&diagnostics, names.empty() ? "" : plans.Find(names.front())->location.file);
  CallChecker calls(plans);
  for (const std::string& name : names) {
    if (sink.full()) break;
    const PlanDefinition& plan = *plans.Find(name);
    if (const ActionModel* action = kb.FindAction(name)) {
      sink.Error(plan.location,
                 "plan " + QuoteInput(name) + " has the name of an action defined at " +
                     action->location.file + ":" + std::to_string(action->location.line));
    }
    for (const Step& step : plan.steps) {
      if (sink.full()) break;
      for (Diagnostic& d : CheckStepReference(step, kb, plans)) sink.Add(std::move(d));
    }
    if (!calls.checked(name) && calls.Depth(plan) < 0) sink.Add(calls.Report());
  }
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return std::tie(a.location.file, a.location.line, a.location.column) <
                            std::tie(b.location.file, b.location.line, b.location.column);
                   });
  sink.Finish();
  return diagnostics;
}

}  // namespace mend::core
