#include "core/plan/instantiate.h"

#include "core/kb/symbol.h"
#include "core/suggest.h"

namespace mend::core {
namespace {

// Plans call plans; a validated library has no cycles, but a bound keeps an unvalidated one
// from recursing forever.
constexpr int kMaxDepth = 32;

bool Expand(const PlanLibrary& plans, const KnowledgeBase& kb, const std::string& name,
            const std::vector<std::string>& args, const std::string& origin, int depth,
            std::vector<ActionCall>* out, std::vector<Diagnostic>* diagnostics,
            const SourceLocation& at) {
  if (kb.FindAction(name) != nullptr) {
    out->push_back(ActionCall{name, args, origin});
    return true;
  }
  const PlanDefinition* plan = plans.Find(name);
  if (plan == nullptr) {
    std::vector<std::string> names = plans.Names();
    for (const std::string& action : kb.ActionNames()) names.push_back(action);
    diagnostics->push_back(
        MakeError(at, "unknown plan or action '" + name + "'" + DidYouMean(name, names)));
    return false;
  }
  if (depth > kMaxDepth) {
    diagnostics->push_back(MakeError(plan->location, "plan '" + name + "' nests too deeply"));
    return false;
  }
  Bindings bindings;
  for (std::size_t i = 0; i < plan->params.size() && i < args.size(); ++i) {
    bindings[plan->params[i]] = args[i];
  }
  const std::string here = origin.empty() ? name : origin + "/" + name;
  bool ok = true;
  for (const Step& step : plan->steps) {
    std::vector<std::string> bound;
    for (const std::string& arg : step.args) {
      const auto it = bindings.find(arg);
      bound.push_back(it == bindings.end() ? arg : it->second);
    }
    ok =
        Expand(plans, kb, step.name, bound, here, depth + 1, out, diagnostics, step.location) && ok;
  }
  return ok;
}

// Checks the arguments of a top-level request against the formal parameters.
void CheckArguments(const std::string& name, const std::vector<std::string>& params,
                    const std::vector<std::string>& args, const SourceLocation& at,
                    std::vector<Diagnostic>* diagnostics) {
  for (std::size_t i = args.size(); i < params.size(); ++i) {
    diagnostics->push_back(MakeError(at, name + " expects " + std::to_string(params.size()) +
                                             " argument(s): parameter '" + params[i] +
                                             "' is unbound"));
  }
  for (std::size_t i = params.size(); i < args.size(); ++i) {
    diagnostics->push_back(MakeError(at, name + " expects " + std::to_string(params.size()) +
                                             " argument(s): extra argument '" + args[i] + "'"));
  }
  for (const std::string& arg : args) {
    if (ClassifySymbol(arg) != SymbolKind::kName) {
      diagnostics->push_back(MakeError(at, "argument '" + arg + "' of " + name +
                                               " must be an upper-case constant such as ROCK1"));
    }
  }
}

}  // namespace

std::string ToString(const ActionCall& call) {
  return CallText(call.action, call.args);
}

Parsed<std::vector<ActionCall>> InstantiatePlan(const PlanLibrary& plans, const KnowledgeBase& kb,
                                                const std::string& name,
                                                const std::vector<std::string>& args,
                                                const SourceLocation& request) {
  Parsed<std::vector<ActionCall>> parsed;
  const std::vector<std::string>* params = nullptr;
  SourceLocation at = request;
  if (const ActionModel* action = kb.FindAction(name)) {
    params = &action->params;
    at = action->location;
  } else if (const PlanDefinition* plan = plans.Find(name)) {
    params = &plan->params;
    at = plan->location;
  }
  if (params != nullptr) CheckArguments(name, *params, args, at, &parsed.diagnostics);
  if (!parsed.diagnostics.empty()) return parsed;
  std::vector<ActionCall> calls;
  if (Expand(plans, kb, name, args, "", 0, &calls, &parsed.diagnostics, request)) {
    parsed.value = std::move(calls);
  }
  return parsed;
}

Parsed<std::vector<ActionCall>> InstantiateStep(const PlanLibrary& plans, const KnowledgeBase& kb,
                                                const Step& step, const Bindings& bindings) {
  std::vector<std::string> args;
  for (const std::string& arg : step.args) {
    const auto it = bindings.find(arg);
    args.push_back(it == bindings.end() ? arg : it->second);
  }
  SourceLocation at = step.location;
  if (at.file.empty()) at.file = "<step>";
  return InstantiatePlan(plans, kb, step.name, args, at);
}

}  // namespace mend::core
