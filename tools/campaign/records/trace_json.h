// The execution trace and a trial's result as JSON, for `mend run --json`.
#ifndef MEND_TOOLS_CAMPAIGN_RECORDS_TRACE_JSON_H_
#define MEND_TOOLS_CAMPAIGN_RECORDS_TRACE_JSON_H_

#include <nlohmann/json.hpp>

#include "core/trace/execution_trace.h"
#include "sim/episodes/trial.h"

namespace mend::campaign {

// {"plan", "next", "nodes": [{id, label, action, args, origin, ..., status, unverified,
// failure, messages}]}.
nlohmann::json TraceToJson(const core::ExecutionTrace& trace);

// The whole record of a trial: its config (seed, scene, plan), MEND's status and report, the
// final trace, and, under "ground_truth", the simulator's verdict (scoring only).
nlohmann::json TrialToJson(const sim::TrialConfig& config, const sim::TrialResult& result);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RECORDS_TRACE_JSON_H_
