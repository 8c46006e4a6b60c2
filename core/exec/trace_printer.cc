#include "core/exec/trace_printer.h"

namespace mend::core {

std::string TracePrinter::FormatEvent(const TraceEvent& event) {
  const std::string node = event.node_label.empty() ? "" : event.node_label + " ";
  switch (event.kind) {
    case EventKind::kTransition:
      return "MEND  " + std::string(ActivityName(event.from)) + " -> " +
             std::string(ActivityName(event.to)) + (node.empty() ? "" : "  " + event.node_label) +
             (event.text.empty() ? "" : "  " + event.text);
    case EventKind::kPrimitiveSent:
      return "  --> " + event.text;
    case EventKind::kCompletionReceived:
      return "  <-- " + event.text;
    case EventKind::kConditionChecked:
      return "      " + node + "check " + event.text;
    case EventKind::kUnverified:
      return "      (UNVERIFIED " + node + event.text + ")";
    case EventKind::kNodesInserted:
      return "      " + node + "inserted " + event.text;
    case EventKind::kWorldUpdated:
      return "      world: " + event.text;
    case EventKind::kFailure:
      return "  !!  " + node + "FAILED: " + event.text;
    case EventKind::kPlanFinished:
      return "MEND  plan " + event.text;
  }
  return event.text;
}

void TracePrinter::OnEvent(const TraceEvent& event) {
  if (!transitions_ && event.kind == EventKind::kTransition) return;
  out_ << FormatEvent(event) << '\n';
}

}  // namespace mend::core
