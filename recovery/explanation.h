// Explanations (thesis 4.4): the chains of reasons from the root of a failure tree to one of
// its leaves, e.g. G - MOVE-HAND-TO-GRASP - F3 - LOCATE - F7 (Fig 4.10). When several
// survive, the SEVERITY codes choose one (4.6.4); the others are kept as alternatives.
#ifndef MEND_RECOVERY_EXPLANATION_H_
#define MEND_RECOVERY_EXPLANATION_H_

#include <optional>
#include <string>
#include <vector>

#include "recovery/failure_tree.h"

namespace mend::recovery {

// One failure node of a chain, with the action it is a reason of.
struct ChainLink {
  std::string type;       // FailureTypeName: "goal", "information", ...
  std::string reason;     // "LOCATION(ROCK1)"
  std::string action;     // "MOVE-HAND-TO-GRASP(ROCK1)"
  int trace_node = -1;    // that action's execution-trace node
  int failure_node = -1;  // the failure node's id in its tree
};

struct Explanation {
  std::vector<ChainLink> chain;  // root (the goal failure) first, leaf last
  int severity = 0;              // SEVERITY of the failed action's reason, chain[1]
};

// Every root-to-leaf chain of the tree through nodes not pruned, in the tree's order.
std::vector<Explanation> Explanations(const FailureTree& tree);

// The explanation the PLAN-PATCHER uses and the other surviving ones.
struct ExplanationChoice {
  std::optional<Explanation> chosen;  // none when nothing explains the failure
  std::vector<Explanation> alternatives;
};

// Chooses by severity (4.6.4): the highest severity of the failed action's reason wins; ties go
// to the higher severities further down the chain, then to the first in tree order.
ExplanationChoice ChooseExplanation(const FailureTree& tree);

// "goal IN-HAND(ROCK1) of GRASP(ROCK1) <- precondition WITHIN-GRASP(ROCK1) of GRASP(ROCK1) <-
// ...": each link as "type reason of action", root first.
std::string ToString(const Explanation& explanation);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_EXPLANATION_H_
