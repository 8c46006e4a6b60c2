// A node of the execution trace (thesis 3.5, Fig 3.7): one action with its parameters, what was
// left unverified before it ran, and how it failed, if it did.
#ifndef MEND_CORE_TRACE_TRACE_NODE_H_
#define MEND_CORE_TRACE_TRACE_NODE_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/kb/knowledge_base.h"
#include "core/kb/proposition.h"
#include "core/operative/completion.h"
#include "core/plan/instantiate.h"

namespace mend::core {

enum class NodeStatus { kPending, kExecuting, kCompleted, kFailed };

// Why a node is in the trace: the plan, achieving a false precondition of a later node, or
// recovery from a failed earlier node (Fig 3.8).
enum class NodeOrigin { kPlan, kPrecondition, kRecovery };

// How a failure was detected (Fig 3.4): by the primitive (a completion message), by
// ACTION-COMPLETOR (a postcondition), or before execution by ACTION-INITIATOR.
enum class FailureSource {
  kCompletionMessage,  // an operative module answered with something other than COMPLETED
  kPostcondition,      // FINISH-UP found the intended result missing
  kPrecondition,       // a precondition is false and could not be achieved
  kConstraint,         // a constraint is false: MEND cannot make it true
  kParameter,          // a parameter of the wrong type (e.g. no such station)
  kInterpretation,     // INTERPRET could not turn the action into primitives
};

// "PENDING", "EXECUTING", "COMPLETED", "FAILED".
std::string_view NodeStatusName(NodeStatus status);
// "PLAN", "PRECONDITION", "RECOVERY".
std::string_view NodeOriginName(NodeOrigin origin);
// "COMPLETION-MESSAGE", "POSTCONDITION", "PRECONDITION", "CONSTRAINT", "PARAMETER",
// "INTERPRETATION".
std::string_view FailureSourceName(FailureSource source);

// (UNVERIFIED NODE-C WITHIN-GRASP (ROCK1)): a precondition or constraint not fully verified.
struct UnverifiedMark {
  FailureKind kind = FailureKind::kPrecondition;
  Proposition condition;
};

struct NodeFailure {
  FailureSource source = FailureSource::kCompletionMessage;
  Completion completion = Completion::kCompleted;  // for kCompletionMessage
  std::string what;    // the condition, e.g. "IN-HAND(ROCK1)", or the completion name
  std::string detail;  // free text for the report
};

// "SATURATION from the ARM: ..." / "postcondition IN-HAND(ROCK1) failed: ...".
std::string ToString(const NodeFailure& failure);

struct TraceNode {
  int id = 0;
  std::string label;  // NODE-A, NODE-B, ... in order of creation (Fig 3.7)
  ActionCall call;
  NodeOrigin origin = NodeOrigin::kPlan;
  int origin_node = -1;  // the node it was inserted for (kPrecondition, kRecovery)
  std::string note;      // why it was inserted, e.g. "to achieve OPEN-HAND"
  NodeStatus status = NodeStatus::kPending;
  std::vector<UnverifiedMark> unverified;
  std::optional<NodeFailure> failure;
  std::vector<std::string> messages;        // primitives sent and completion messages received
  std::vector<Proposition> achieved_first;  // preconditions a node was inserted for (no loops)
};

}  // namespace mend::core

#endif  // MEND_CORE_TRACE_TRACE_NODE_H_
