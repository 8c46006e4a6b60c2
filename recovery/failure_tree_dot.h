// The failure tree in Graphviz DOT, drawn as Fig 4.1: failure nodes as ellipses (circles in the
// thesis), action nodes as boxes, links labelled NAB, IPB and PRFF. Nodes the history pruned
// (Fig 4.2) are dashed and grey; the chosen explanation, when given, is drawn bold.
#ifndef MEND_RECOVERY_FAILURE_TREE_DOT_H_
#define MEND_RECOVERY_FAILURE_TREE_DOT_H_

#include <string>

#include "recovery/explanation.h"
#include "recovery/failure_tree.h"

namespace mend::recovery {

// A complete `digraph failure_tree { ... }`. Failure nodes are named f0 (the goal, "G"), f1 ...
// ("F1" ...), action nodes a0 ... (labelled with their trace label and call).
std::string FailureTreeToDot(const FailureTree& tree, const Explanation* chosen = nullptr);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_FAILURE_TREE_DOT_H_
