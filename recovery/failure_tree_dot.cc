#include "recovery/failure_tree_dot.h"

#include <set>

namespace mend::recovery {
namespace {

// A DOT string literal's contents: quotes and backslashes escaped.
std::string Escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string FailureName(const FailureNode& node) {
  return node.type == FailureType::kGoal ? "G" : "F" + std::to_string(node.id);
}

}  // namespace

std::string FailureTreeToDot(const FailureTree& tree, const Explanation* chosen) {
  std::set<int> bold_failures;
  std::set<int> bold_actions;
  if (chosen != nullptr) {
    for (const ChainLink& link : chosen->chain) {
      bold_failures.insert(link.failure_node);
      if (link.failure_node >= 0 && link.failure_node < static_cast<int>(tree.failures.size())) {
        bold_actions.insert(tree.failures[link.failure_node].action);
      }
    }
  }
  std::string dot = "digraph failure_tree {\n  node [fontname=\"Helvetica\"];\n";
  for (const FailureNode& node : tree.failures) {
    std::string style = bold_failures.count(node.id) ? ", penwidth=2" : "";
    if (node.pruned) style += ", style=dashed, color=gray50, fontcolor=gray50";
    dot += "  f" + std::to_string(node.id) + " [shape=ellipse, label=\"" + FailureName(node) +
           "\\n" + std::string(FailureTypeName(node.type)) + "\\n" + Escaped(node.reason) + "\"" +
           style + "];\n";
  }
  for (const ActionNode& node : tree.actions) {
    const std::string style = bold_actions.count(node.id) ? ", penwidth=2" : "";
    dot += "  a" + std::to_string(node.id) + " [shape=box, label=\"" + Escaped(node.label) + "\\n" +
           Escaped(node.call_text) + "\"" + style + "];\n";
  }
  for (const TreeLink& link : tree.links) {
    const std::string failure = "f" + std::to_string(link.failure);
    const std::string action = "a" + std::to_string(link.action);
    const bool prff = link.kind == LinkKind::kPrff;
    dot += "  " + (prff ? action : failure) + " -> " + (prff ? failure : action) + " [label=\"" +
           std::string(LinkKindName(link.kind)) + "\"];\n";
  }
  return dot + "}\n";
}

}  // namespace mend::recovery
