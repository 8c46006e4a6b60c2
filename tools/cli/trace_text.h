// The final execution trace as text: one line per node, as `mend run` prints it.
#ifndef MEND_TOOLS_CLI_TRACE_TEXT_H_
#define MEND_TOOLS_CLI_TRACE_TEXT_H_

#include <string>

#include "core/trace/execution_trace.h"

namespace mend::tools {

// e.g. "NODE-C  MOVE-HAND-TO-GRASP(ROCK1)  PLAN  COMPLETED  unverified: WITHIN-GRASP(ROCK1)".
std::string FormatTrace(const core::ExecutionTrace& trace);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_TRACE_TEXT_H_
