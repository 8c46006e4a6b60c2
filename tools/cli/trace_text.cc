#include "tools/cli/trace_text.h"

#include <cstdio>

namespace mend::tools {

std::string FormatTrace(const core::ExecutionTrace& trace) {
  std::string text = "execution trace of " + trace.plan() + ":\n";
  const std::string* previous_note = nullptr;
  for (const core::TraceNode& node : trace.nodes()) {
    std::string call = node.call.action;
    if (!node.call.args.empty()) {
      call += "(";
      for (size_t i = 0; i < node.call.args.size(); ++i)
        call += (i ? ", " : "") + node.call.args[i];
      call += ")";
    }
    char line[256];
    std::snprintf(line, sizeof line, "  %-7s %-34s %-12s %-9s", node.label.c_str(), call.c_str(),
                  std::string(core::NodeOriginName(node.origin)).c_str(),
                  std::string(core::NodeStatusName(node.status)).c_str());
    text += line;
    // a patch's nodes share one note: print it once, at the first of them
    if (!node.note.empty() && (previous_note == nullptr || *previous_note != node.note)) {
      text += "  (" + node.note + ")";
    }
    previous_note = &node.note;
    if (!node.unverified.empty()) {
      text += "  unverified:";
      for (const core::UnverifiedMark& mark : node.unverified) {
        text += " " + core::ToString(mark.condition);
      }
    }
    if (node.failure) text += "\n          failure: " + core::ToString(*node.failure);
    text += "\n";
  }
  return text;
}

}  // namespace mend::tools
