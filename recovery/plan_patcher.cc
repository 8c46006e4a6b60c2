#include "recovery/plan_patcher.h"

#include "core/exec/recovery_handler.h"
#include "core/plan/instantiate.h"
#include "recovery/failure_tree_builder.h"

namespace mend::recovery {
namespace {

// `steps` written with the parameters of an action, applied to that action's arguments.
std::vector<core::Step> Bound(const std::vector<core::Step>& steps,
                              const core::Bindings& bindings) {
  std::vector<core::Step> bound;
  for (core::Step step : steps) {
    for (std::string& arg : step.args) {
      const auto it = bindings.find(arg);
      if (it != bindings.end()) arg = it->second;
    }
    bound.push_back(std::move(step));
  }
  return bound;
}

std::string StepsText(const std::vector<core::Step>& steps) {
  if (steps.empty()) return std::string(core::kNullPlan);
  std::string text;
  for (const core::Step& step : steps) {
    text += (text.empty() ? "" : " ") + core::CallText(step.name, step.args);
  }
  return text;
}

// Composes the steps for the chain from link `i` down (4.5's three parts for precondition and
// information errors, TO-CORRECT for operational ones).
class Patcher {
 public:
  Patcher(const FailureTree& tree, const Explanation& explanation, const core::Knowledge& knowledge)
      : tree_(tree), chain_(explanation.chain), kb_(knowledge.kb) {}

  bool Repair(std::size_t i, std::vector<core::Step>* steps) {
    const FailureNode& node = tree_.failures[chain_[i].failure_node];
    const ActionNode& action = tree_.actions[node.action];
    const std::string about = node.reason + " of " + action.call_text;
    if (node.type == FailureType::kConstraint) {
      return Fail("constraint " + about + " cannot be made true by MEND");
    }
    const core::FailureReason* reason = FindModelReason(kb_, action.call, node.kind, node.what);
    if (reason == nullptr) return Fail("no failure reason model for " + about);
    const core::Bindings bindings = kb_.FindAction(action.call.action)->Bind(action.call.args);
    if (node.type == FailureType::kOperational) {
      if (reason->to_correct.empty()) return Fail("no TO-CORRECT for operational " + about);
      Append(Bound(reason->to_correct, bindings), steps);
      notes_.push_back("operational " + about + ": TO-CORRECT " +
                       StepsText(Bound(reason->to_correct, bindings)));
      return true;
    }
    const std::vector<core::Step> undo = Bound(reason->undo_steps, bindings);
    const std::vector<core::Step> redo = Bound(reason->redo_steps, bindings);
    notes_.push_back(chain_[i].type + " " + about + ": UNDO-STEPS " + StepsText(undo) +
                     ", REDO-STEPS " + StepsText(redo));
    Append(undo, steps);
    if (i + 1 < chain_.size()) {
      if (!Repair(i + 1, steps)) return false;
    } else {
      const std::vector<core::Step> again =
          core::FindAchievingSteps(kb_, core::Condition{node.kind, node.what});
      if (again.empty()) return Fail("no action achieves or finds " + node.reason);
      notes_.push_back(chain_[i].type + " " + node.reason + " again by " + StepsText(again));
      Append(again, steps);
    }
    Append(redo, steps);
    return true;
  }

  const std::string& failure() const { return failure_; }
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  static void Append(const std::vector<core::Step>& more, std::vector<core::Step>* steps) {
    steps->insert(steps->end(), more.begin(), more.end());
  }
  bool Fail(std::string why) {
    failure_ = std::move(why);
    return false;
  }

  const FailureTree& tree_;
  const std::vector<ChainLink>& chain_;
  const core::KnowledgeBase& kb_;
  std::string failure_;
  std::vector<std::string> notes_;
};

}  // namespace

PatchPlan PatchFor(const FailureTree& tree, const Explanation& explanation,
                   const core::Knowledge& knowledge) {
  PatchPlan plan;
  if (explanation.chain.size() < 2) {
    plan.why = "the explanation names no reason";
    return plan;
  }
  Patcher patcher(tree, explanation, knowledge);
  if (!patcher.Repair(1, &plan.steps)) {
    plan.steps.clear();
    plan.why = patcher.failure();
    return plan;
  }
  if (!ExpandSteps(knowledge, &plan)) return plan;
  if (plan.actions.empty()) {
    plan.why = "the failure reason model gives no steps";
    return plan;
  }
  plan.ok = true;
  for (const std::string& note : patcher.notes()) plan.why += (plan.why.empty() ? "" : "; ") + note;
  return plan;
}

bool ExpandSteps(const core::Knowledge& knowledge, PatchPlan* plan) {
  for (const core::Step& step : plan->steps) {
    const core::Parsed<std::vector<core::ActionCall>> calls =
        core::InstantiateStep(knowledge.plans, knowledge.kb, step, {});
    if (!calls.ok()) {
      plan->why = "recovery step " + core::CallText(step.name, step.args) +
                  " cannot be run: " + calls.diagnostics.front().message;
      return false;
    }
    for (const core::ActionCall& call : *calls.value) plan->actions.push_back(core::ToString(call));
  }
  return true;
}

}  // namespace mend::recovery
