#include "recovery/decider.h"

#include "recovery/failure_tree_builder.h"

namespace mend::recovery {
namespace {

// The failure node of the failed action's reason (chain[1]), or null.
const FailureNode* FailedActionNode(const FailureTree& tree, const Explanation& explanation) {
  if (explanation.chain.size() < 2) return nullptr;
  const int id = explanation.chain[1].failure_node;
  if (id < 0 || id >= static_cast<int>(tree.failures.size())) return nullptr;
  return &tree.failures[id];
}

}  // namespace

core::DeciderClass ClassOf(const FailureTree& tree, const Explanation& explanation,
                           const core::KnowledgeBase& kb) {
  const FailureNode* node = FailedActionNode(tree, explanation);
  if (node == nullptr || node->action < 0 ||
      node->action >= static_cast<int>(tree.actions.size())) {
    return core::DeciderClass::kComplex;
  }
  const core::FailureReason* reason =
      FindModelReason(kb, tree.actions[node->action].call, node->kind, node->what);
  return reason == nullptr ? core::DeciderClass::kComplex : reason->decider;
}

std::string FailedActionReason(const FailureTree& tree, const Explanation& explanation) {
  const FailureNode* node = FailedActionNode(tree, explanation);
  return node == nullptr ? "" : node->what.name;
}

}  // namespace mend::recovery
