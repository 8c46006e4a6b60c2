// The execution trace and a trial's result as JSON, for `mend run --json`.
#ifndef MEND_TOOLS_TRACE_JSON_H_
#define MEND_TOOLS_TRACE_JSON_H_

#include <nlohmann/json.hpp>

#include "core/trace/execution_trace.h"
#include "sim/trial.h"

namespace mend::tools {

// {"plan", "next", "nodes": [{id, label, action, args, origin, ..., status, unverified,
// failure, messages}]}.
nlohmann::json TraceToJson(const core::ExecutionTrace& trace);

// The whole record of a trial: its config (seed, scene, plan), MEND's status and report, the
// final trace, and, under "ground_truth", the simulator's verdict (scoring only).
nlohmann::json TrialToJson(const sim::TrialConfig& config, const sim::TrialResult& result);

}  // namespace mend::tools

#endif  // MEND_TOOLS_TRACE_JSON_H_
