// The execution trace (thesis 3.5): the plan in execution as a string of nodes with a
// NEXT-TO-BE-EXECUTED pointer; precondition steps are inserted before a node, recovery nodes
// spliced in after a failed one (Fig 3.7 -> 3.8), and execution continues after them.
#ifndef MEND_CORE_TRACE_EXECUTION_TRACE_H_
#define MEND_CORE_TRACE_EXECUTION_TRACE_H_

#include <optional>
#include <string>
#include <vector>

#include "core/kb/knowledge_base.h"
#include "core/plan/instantiate.h"
#include "core/trace/trace_node.h"

namespace mend::core {

class ExecutionTrace {
 public:
  // PLAN-INITIATOR: a new trace of `calls` for the plan `plan_text` (e.g. "PICKUP(ROCK1)"),
  // NEXT-TO-BE-EXECUTED at the first node.
  void Build(std::string plan_text, const std::vector<ActionCall>& calls);

  const std::string& plan() const { return plan_; }

  // The nodes in execution order.
  const std::vector<TraceNode>& nodes() const { return nodes_; }

  // The node with `id`, or null.
  const TraceNode* Find(int id) const;
  TraceNode* Find(int id);

  // NEXT-TO-BE-EXECUTED: the id of the node to run next, or nothing at the end of the plan.
  std::optional<int> next() const { return next_; }

  // Moves NEXT-TO-BE-EXECUTED to the node after `id`.
  void AdvancePast(int id);

  // Inserts `calls` just before node `id` (to achieve its preconditions first); NEXT moves to
  // the first of them. Returns the new ids.
  std::vector<int> InsertBefore(int id, const std::vector<ActionCall>& calls, NodeOrigin origin,
                                const std::string& note);

  // Splices `calls` in just after node `id` (recovery, Fig 3.8); NEXT moves to the first of
  // them, so execution continues with the node after `id` once they are done.
  std::vector<int> SpliceAfter(int id, const std::vector<ActionCall>& calls, NodeOrigin origin,
                               const std::string& note);

  // Adds (UNVERIFIED node condition) once.
  void MarkUnverified(int id, const UnverifiedMark& mark);

  // Records the failure on its node and marks it FAILED.
  void RecordFailure(int id, const NodeFailure& failure);

  //--------------------------------------------------------------------------------------------
  // Queries for failure reason analysis (thesis 4.4 step 5)

  // The latest COMPLETED node before `before` whose action FINDS or PROVIDES `information`
  // (e.g. LOCATION(ROCK1)), instantiated with that node's arguments.
  std::optional<int> FindInformationSource(int before, const Proposition& information,
                                           const KnowledgeBase& kb) const;

  // The latest executed (COMPLETED or FAILED) node before `before` whose action has
  // `condition` as a RESULT: the node that was meant to achieve that precondition.
  std::optional<int> FindAchiever(int before, const Proposition& condition,
                                  const KnowledgeBase& kb) const;

  // True when node `id` has (UNVERIFIED id condition).
  bool IsUnverified(int id, const Proposition& condition) const;

 private:
  std::size_t PositionOf(int id) const;
  std::vector<int> InsertAt(std::size_t position, const std::vector<ActionCall>& calls,
                            NodeOrigin origin, int origin_node, const std::string& note);
  template <typename Select>
  std::optional<int> FindBefore(int before, Select select) const;

  std::string plan_;
  std::vector<TraceNode> nodes_;
  std::optional<int> next_;
  int created_ = 0;
};

// "NODE-A" for 0, ... "NODE-Z", "NODE-AA", ...
std::string NodeLabel(int index);

}  // namespace mend::core

#endif  // MEND_CORE_TRACE_EXECUTION_TRACE_H_
