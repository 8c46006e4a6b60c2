#include "recovery/failure_tree_builder.h"

#include <algorithm>
#include <stdexcept>

namespace mend::recovery {
namespace {

using core::FailureKind;

bool IsCondition(FailureKind kind) {
  return kind == FailureKind::kPrecondition || kind == FailureKind::kConstraint;
}

bool Lists(const std::vector<core::FailureReasonRef>& refs, FailureKind kind,
           const core::Proposition& what) {
  return std::any_of(refs.begin(), refs.end(), [&](const core::FailureReasonRef& ref) {
    return ref.kind == kind && ref.what == what;
  });
}

std::string TriggerList(const core::FailureReason& reason) {
  std::string text;
  for (const std::string& trigger : reason.triggers) text += (text.empty() ? "" : ", ") + trigger;
  return text.empty() ? "no PTRIG given" : "PTRIG " + text;
}

// The steps of 4.4 over one analysis; the tree grows as the trace is read backwards.
class Builder {
 public:
  explicit Builder(const FailureAnalysisInput& input) : in_(input) {}

  FailureTree Build() {
    const core::TraceNode* failed = in_.trace.Find(in_.failed_node);
    if (failed == nullptr) {
      throw std::invalid_argument("no trace node " + std::to_string(in_.failed_node));
    }
    tree_.AddFailure(Goal(*failed));
    const int action = AddActionNode(*failed);
    tree_.Link(LinkKind::kNab, 0, action);
    FailedActionReasons(action);
    for (int reason : tree_.ReasonsOf(action)) Viable(reason);  // step 7
    return std::move(tree_);
  }

 private:
  // The root: the intended result of the failed action (its failed postcondition if any).
  FailureNode Goal(const core::TraceNode& failed) const {
    FailureNode goal;
    goal.type = FailureType::kGoal;
    goal.action = 0;  // the failed action, added next
    goal.what = {in_.failure.what, {}};
    if (const core::ActionModel* model = in_.kb.FindAction(failed.call.action)) {
      const core::Bindings bindings = model->Bind(failed.call.args);
      std::vector<core::Proposition> intended = model->results;
      intended.insert(intended.end(), model->finds.begin(), model->finds.end());
      for (const core::Proposition& result : intended) {
        const core::Proposition what = core::Substitute(result, bindings);
        const bool named = core::ToString(what) == in_.failure.what;
        if (named || in_.failure.source != core::FailureSource::kPostcondition) {
          goal.what = what;
          break;
        }
      }
    }
    goal.reason = core::ToString(goal.what);
    return goal;
  }

  int AddActionNode(const core::TraceNode& node) {
    return tree_.AddAction(
        ActionNode{0, node.id, node.label, node.call, core::ToString(node.call)});
  }

  // Steps 1-4 at the failed action: its model, minus what the trace verified, pruned by the
  // FRA-ROUTINE. A false precondition or constraint is its own, only, reason.
  void FailedActionReasons(int action) {
    const core::ActionCall call = tree_.actions[action].call;
    const core::ActionModel* model = in_.kb.FindAction(call.action);
    if (model == nullptr) return;
    const core::Bindings bindings = model->Bind(call.args);
    const core::FailureSource source = in_.failure.source;
    if (source == core::FailureSource::kPrecondition ||
        source == core::FailureSource::kConstraint) {
      tree_.fra_rationale = "false before execution: " + core::ToString(in_.failure);
      for (const core::FailureReason& reason : model->failure_reasons) {
        const core::Proposition what = core::Substitute(reason.what, bindings);
        if (IsCondition(reason.kind) && core::ToString(what) == in_.failure.what) {
          AddReason(action, reason, what);
        }
      }
      return;
    }
    if (source != core::FailureSource::kCompletionMessage &&
        source != core::FailureSource::kPostcondition) {
      tree_.fra_rationale = "failed before execution: " + core::ToString(in_.failure);
      return;
    }
    core::FraResult fra = RunFra(call);
    if (!in_.prune_by_manifestation) fra.implemented = false;
    for (const core::FailureReason& reason : model->failure_reasons) {
      const core::Proposition what = core::Substitute(reason.what, bindings);
      if (IsCondition(reason.kind) && !in_.trace.IsUnverified(in_.failed_node, what)) {
        Eliminate(action, reason, what, "verified before " + tree_.actions[action].label + " ran");
      } else if (fra.implemented && Lists(fra.unlikely, reason.kind, what)) {
        Eliminate(action, reason, what, "unlikely: " + fra.rationale);
      } else if (fra.implemented && !Lists(fra.possible, reason.kind, what)) {
        Eliminate(action, reason, what, "ruled out by the FRA-ROUTINE: " + fra.rationale);
      } else {
        AddReason(action, reason, what);
      }
    }
  }

  core::FraResult RunFra(const core::ActionCall& call) {
    core::FraResult fra;
    if (const core::ActionRoutines* routines = in_.actions.Find(call.action)) {
      fra = routines->Fra(core::AnalysisInput{call, in_.failure, in_.replies, in_.world});
    }
    tree_.fra_rationale = fra.implemented ? fra.rationale
                                          : "FRA-ROUTINE of " + call.action +
                                                " not implemented: no pruning by manifestation";
    return fra;
  }

  // Step 6 at an earlier action: only reasons that could have gone untriggered (4.5).
  void EarlierActionReasons(int action) {
    const ActionNode& node = tree_.actions[action];
    const core::ActionModel* model = in_.kb.FindAction(node.call.action);
    if (model == nullptr) return;
    const core::Bindings bindings = model->Bind(node.call.args);
    const int trace_node = node.trace_node;
    const std::string label = node.label;
    for (const core::FailureReason& reason : model->failure_reasons) {
      const core::Proposition what = core::Substitute(reason.what, bindings);
      if (IsCondition(reason.kind) && !in_.trace.IsUnverified(trace_node, what)) {
        Eliminate(action, reason, what, "verified before " + label + " ran");
      } else if (!reason.CanGoUntriggered()) {
        Eliminate(action, reason, what,
                  "it would have triggered when " + label + " ran (" + TriggerList(reason) + ")");
      } else {
        AddReason(action, reason, what);
      }
    }
  }

  // Step 4 and 5: a failure node under `action`, traced back when it is a precondition or
  // information error; without a responsible earlier action it is an initial error (4.3).
  void AddReason(int action, const core::FailureReason& reason, const core::Proposition& what) {
    FailureNode node;
    node.type = FailureTypeOf(reason.kind);
    node.kind = reason.kind;
    node.what = what;
    node.reason = core::ToString(what);
    node.action = action;
    node.severity = reason.severity;
    const int failure = tree_.AddFailure(node);
    tree_.Link(LinkKind::kPrff, failure, action);
    if (reason.kind != FailureKind::kPrecondition && reason.kind != FailureKind::kInformation) {
      return;
    }
    const int before = tree_.actions[action].trace_node;
    const bool precondition = reason.kind == FailureKind::kPrecondition;
    const std::optional<int> source = precondition
                                          ? in_.trace.FindAchiever(before, what, in_.kb)
                                          : in_.trace.FindInformationSource(before, what, in_.kb);
    if (!source) {
      tree_.failures[failure].type =
          precondition ? FailureType::kInitialCondition : FailureType::kInitialInformation;
      return;
    }
    const int earlier = AddActionNode(*in_.trace.Find(*source));
    tree_.Link(precondition ? LinkKind::kNab : LinkKind::kIpb, failure, earlier);
    EarlierActionReasons(earlier);
  }

  void Eliminate(int action, const core::FailureReason& reason, const core::Proposition& what,
                 std::string why) {
    tree_.eliminated.push_back(
        Elimination{action, FailureTypeOf(reason.kind), core::ToString(what), std::move(why)});
  }

  // Step 7 (Fig 4.2): a precondition or information node whose earlier action has no
  // possible reason left cannot explain the failure; prunes such nodes bottom up.
  bool Viable(int failure) {
    const std::optional<int> action = tree_.LinkedAction(failure);
    if (!action) return true;
    const std::vector<int> reasons = tree_.ReasonsOf(*action);
    bool any = false;
    for (int reason : reasons) any = Viable(reason) || any;
    if (!any) {
      const ActionNode& earlier = tree_.actions[*action];
      FailureNode& node = tree_.failures[failure];
      node.pruned = true;
      node.pruned_why =
          std::string(node.kind == FailureKind::kPrecondition ? "never achieved by "
                                                              : "incorrectly provided by ") +
          earlier.label + " " + earlier.call_text +
          (reasons.empty() ? ", which has no failure that could have gone untriggered"
                           : ", none of whose failures is possible");
    }
    return any;
  }

  const FailureAnalysisInput& in_;
  FailureTree tree_;
};

}  // namespace

FailureAnalysisInput AnalysisInputOf(const core::RecoveryContext& context) {
  return FailureAnalysisInput{context.knowledge.kb, context.actions, context.trace,
                              context.failed_node,  context.failure, context.replies,
                              context.world};
}

FailureTree BuildFailureTree(const FailureAnalysisInput& input) {
  return Builder(input).Build();
}

const core::FailureReason* FindModelReason(const core::KnowledgeBase& kb,
                                           const core::ActionCall& call, core::FailureKind kind,
                                           const core::Proposition& what) {
  const core::ActionModel* model = kb.FindAction(call.action);
  if (model == nullptr) return nullptr;
  const core::Bindings bindings = model->Bind(call.args);
  for (const core::FailureReason& reason : model->failure_reasons) {
    if (reason.kind == kind && core::Substitute(reason.what, bindings) == what) return &reason;
  }
  return nullptr;
}

}  // namespace mend::recovery
