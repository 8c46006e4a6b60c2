// Building a failure tree (thesis 4.4, the seven steps): the failed action's possible reasons
// from its model (1), minus the preconditions and constraints the trace shows verified (2),
// pruned by the manifestation with the action's FRA-ROUTINE (3), as failure nodes (4);
// precondition nodes traced to the action meant to achieve them, information nodes to the
// action that FINDS or PROVIDES the information (5); the same for those actions, whose
// reasons are the ones that could have gone untriggered (PTRIG NTRIG, 4.5) (6); finally the
// explanations the history makes impossible are pruned (7, Fig 4.2).
#ifndef MEND_RECOVERY_FAILURE_TREE_BUILDER_H_
#define MEND_RECOVERY_FAILURE_TREE_BUILDER_H_

#include <vector>

#include "core/actions/action_library.h"
#include "core/actions/primitive.h"
#include "core/exec/recovery_handler.h"
#include "core/kb/knowledge_base.h"
#include "core/trace/execution_trace.h"
#include "core/world/world_model.h"
#include "recovery/failure_tree.h"

namespace mend::recovery {

// What failure reason analysis reads: knowledge, the trace with the failure recorded on its
// node, the failed node's feedback and the world model (belief only).
struct FailureAnalysisInput {
  const core::KnowledgeBase& kb;
  const core::ActionLibrary& actions;
  const core::ExecutionTrace& trace;
  int failed_node;
  const core::NodeFailure& failure;
  const std::vector<core::PrimitiveReply>& replies;
  const core::WorldModel& world;
  // Step 3, pruning by the manifestation with the FRA-ROUTINE. Off: every reason the trace
  // leaves unverified is kept (the experiment layer's upper-bound policy, told the true cause,
  // chooses among them; MEND's policies never turn it off).
  bool prune_by_manifestation = true;
};

// The analysis input of a recovery context.
FailureAnalysisInput AnalysisInputOf(const core::RecoveryContext& context);

// Builds and prunes the failure tree of `input.failed_node` (steps 1-7 of 4.4). Throws
// std::invalid_argument when the failed node is not in the trace.
FailureTree BuildFailureTree(const FailureAnalysisInput& input);

// The reason of `call`'s action model of `kind` whose instantiation for `call` is `what`, or
// null.
const core::FailureReason* FindModelReason(const core::KnowledgeBase& kb,
                                           const core::ActionCall& call, core::FailureKind kind,
                                           const core::Proposition& what);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_FAILURE_TREE_BUILDER_H_
