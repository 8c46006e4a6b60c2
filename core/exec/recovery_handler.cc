#include "core/exec/recovery_handler.h"

#include <algorithm>
#include <limits>

namespace mend::core {
namespace {

// Binds the parameters of `model` so that `pattern` (one of its results) matches `ground`.
bool BindTo(const ActionModel& model, const Proposition& pattern, const Proposition& ground,
            std::vector<std::string>* args) {
  if (pattern.name != ground.name || pattern.args.size() != ground.args.size()) return false;
  Bindings bindings;
  for (std::size_t i = 0; i < pattern.args.size(); ++i) {
    const std::string& p = pattern.args[i];
    const std::string& g = ground.args[i];
    if (p.front() == '?' || g.front() == '?') continue;
    const bool is_param =
        std::find(model.params.begin(), model.params.end(), p) != model.params.end();
    if (!is_param && p != g) return false;
    if (is_param) {
      const auto [it, inserted] = bindings.try_emplace(p, g);
      if (!inserted && it->second != g) return false;
    }
  }
  args->clear();
  for (const std::string& param : model.params) {
    const auto it = bindings.find(param);
    if (it == bindings.end()) return false;  // e.g. LETGO's station for EMPTY-HAND
    args->push_back(it->second);
  }
  return true;
}

std::size_t Demands(const ActionModel& model) {
  return model.ReasonsOfKind(FailureKind::kPrecondition).size() +
         model.ReasonsOfKind(FailureKind::kInformation).size();
}

}  // namespace

std::vector<Step> RecoveryHandler::AchievePrecondition(const PreconditionContext& context) {
  return FindAchievingSteps(context.knowledge.kb, context.check.condition);
}

std::vector<Step> FindAchievingSteps(const KnowledgeBase& kb, const Condition& condition) {
  if (condition.kind == FailureKind::kConstraint || condition.kind == FailureKind::kOperational) {
    return {};
  }
  std::vector<Step> best;
  std::size_t best_demands = std::numeric_limits<std::size_t>::max();
  for (const std::string& name : kb.ActionNames()) {
    const ActionModel& model = *kb.FindAction(name);
    const std::vector<Proposition>& effects =
        condition.kind == FailureKind::kInformation ? model.finds : model.results;
    for (const Proposition& effect : effects) {
      std::vector<std::string> args;
      if (!BindTo(model, effect, condition.what, &args) || Demands(model) >= best_demands) continue;
      best = {Step{name, args, {}}};
      best_demands = Demands(model);
    }
  }
  return best;
}

std::string AbortReport(const RecoveryContext& context, const std::string& reason) {
  const TraceNode* node = context.trace.Find(context.failed_node);
  std::string report = "MEND: " + context.trace.plan() + " aborted";
  if (node != nullptr) {
    report += " at " + node->label + " " + ToString(node->call);
  }
  report += ": " + ToString(context.failure) + ".";
  if (node != nullptr && !node->unverified.empty()) {
    report += " Unverified before it:";
    for (std::size_t i = 0; i < node->unverified.size(); ++i) {
      report += (i ? ", " : " ") + ToString(node->unverified[i].condition);
    }
    report += ".";
  }
  return report + " " + reason;
}

RecoveryDecision AbortRecoveryHandler::Recover(RecoveryContext& context) {
  return RecoveryDecision::Abort(AbortReport(
      context, "No recovery is installed (core's default handler): human aid requested."));
}

}  // namespace mend::core
