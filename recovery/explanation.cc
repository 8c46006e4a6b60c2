#include "recovery/explanation.h"

#include <algorithm>

namespace mend::recovery {
namespace {

ChainLink LinkOf(const FailureTree& tree, int failure) {
  const FailureNode& node = tree.failures[failure];
  const ActionNode& action = tree.actions[node.action];
  return ChainLink{std::string(FailureTypeName(node.type)), node.reason, action.call_text,
                   action.trace_node, failure};
}

void Walk(const FailureTree& tree, int action, std::vector<ChainLink>* chain,
          std::vector<Explanation>* out) {
  for (int failure : tree.ReasonsOf(action)) {
    if (tree.failures[failure].pruned) continue;
    chain->push_back(LinkOf(tree, failure));
    if (const std::optional<int> earlier = tree.LinkedAction(failure)) {
      Walk(tree, *earlier, chain, out);
    } else {
      out->push_back(Explanation{*chain, tree.failures[(*chain)[1].failure_node].severity});
    }
    chain->pop_back();
  }
}

// The severities below the root, for breaking ties.
std::vector<int> Severities(const FailureTree& tree, const Explanation& explanation) {
  std::vector<int> severities;
  for (std::size_t i = 1; i < explanation.chain.size(); ++i) {
    severities.push_back(tree.failures[explanation.chain[i].failure_node].severity);
  }
  return severities;
}

}  // namespace

std::vector<Explanation> Explanations(const FailureTree& tree) {
  std::vector<Explanation> explanations;
  if (tree.failures.empty() || tree.actions.empty()) return explanations;
  std::vector<ChainLink> chain = {LinkOf(tree, 0)};
  Walk(tree, tree.root().action, &chain, &explanations);
  return explanations;
}

ExplanationChoice ChooseExplanation(const FailureTree& tree) {
  std::vector<Explanation> explanations = Explanations(tree);
  ExplanationChoice choice;
  if (explanations.empty()) return choice;
  std::size_t best = 0;
  for (std::size_t i = 1; i < explanations.size(); ++i) {
    if (Severities(tree, explanations[i]) > Severities(tree, explanations[best])) best = i;
  }
  choice.chosen = explanations[best];
  explanations.erase(explanations.begin() + static_cast<std::ptrdiff_t>(best));
  choice.alternatives = std::move(explanations);
  return choice;
}

std::string ToString(const Explanation& explanation) {
  std::string text;
  for (const ChainLink& link : explanation.chain) {
    text += (text.empty() ? "" : " <- ") + link.type + " " + link.reason + " of " + link.action;
  }
  return text;
}

}  // namespace mend::recovery
