// Events the executive emits as it runs: transitions between states and processes, messages
// to and from the operative modules, what was checked, inserted, updated and what failed.
// Observers see them without touching the executive (as BehaviorTree.CPP's observers do).
#ifndef MEND_CORE_EXEC_TRACE_EVENT_H_
#define MEND_CORE_EXEC_TRACE_EVENT_H_

#include <string>

#include "core/exec/activity.h"

namespace mend::core {

enum class EventKind {
  kTransition,          // from -> to
  kPrimitiveSent,       // MEND -> OPX: "(ARM MOVETO ...)"
  kCompletionReceived,  // OPX -> MEND: "[ARM COMPLETED] ..."
  kConditionChecked,    // a precondition, constraint or needed information judged
  kUnverified,          // (UNVERIFIED NODE-C WITHIN-GRASP (ROCK1)) added
  kNodesInserted,       // steps inserted before a node or spliced in after a failed one
  kWorldUpdated,        // the world model changed (FINISH-UP, hand feedback)
  kFailure,             // a failure recorded on its node
  kPlanFinished,        // the plan was achieved or aborted
};

struct TraceEvent {
  EventKind kind = EventKind::kTransition;
  Activity from = Activity::kIdle;  // kTransition
  Activity to = Activity::kIdle;    // kTransition; otherwise the activity it happened in
  int node = -1;                    // the trace node concerned, or -1
  std::string node_label;           // "NODE-C", or ""
  std::string text;                 // the message, condition, update, failure or status
};

class ExecutiveObserver {
 public:
  virtual ~ExecutiveObserver() = default;

  // Called synchronously for every event, in order.
  virtual void OnEvent(const TraceEvent& event) = 0;
};

}  // namespace mend::core

#endif  // MEND_CORE_EXEC_TRACE_EVENT_H_
