#include "core/exec/trace_event.h"

namespace mend::core {

std::string_view EventKindName(EventKind kind) {
  switch (kind) {
    case EventKind::kTransition:
      return "TRANSITION";
    case EventKind::kPrimitiveSent:
      return "SENT";
    case EventKind::kCompletionReceived:
      return "RECEIVED";
    case EventKind::kConditionChecked:
      return "CHECK";
    case EventKind::kUnverified:
      return "UNVERIFIED";
    case EventKind::kNodesInserted:
      return "INSERTED";
    case EventKind::kWorldUpdated:
      return "WORLD";
    case EventKind::kFailure:
      return "FAILURE";
    case EventKind::kPlanFinished:
      return "FINISHED";
  }
  return "TRANSITION";
}

}  // namespace mend::core
