#include "tools/campaign/records/trace_json.h"

#include <string>

namespace mend::campaign {
namespace {

using nlohmann::json;

json NodeToJson(const core::TraceNode& node) {
  json unverified = json::array();
  for (const core::UnverifiedMark& mark : node.unverified) {
    unverified.push_back({{"kind", std::string(core::FailureKindName(mark.kind))},
                          {"condition", core::ToString(mark.condition)}});
  }
  json failure = nullptr;
  if (node.failure) {
    failure = {{"source", std::string(core::FailureSourceName(node.failure->source))},
               {"completion", std::string(core::CompletionName(node.failure->completion))},
               {"what", node.failure->what},
               {"detail", node.failure->detail}};
  }
  return {{"id", node.id},
          {"label", node.label},
          {"action", node.call.action},
          {"args", node.call.args},
          {"plan_path", node.call.origin},
          {"origin", std::string(core::NodeOriginName(node.origin))},
          {"origin_node", node.origin_node >= 0 ? json(node.origin_node) : json(nullptr)},
          {"note", node.note},
          {"status", std::string(core::NodeStatusName(node.status))},
          {"unverified", unverified},
          {"failure", failure},
          {"messages", node.messages}};
}

}  // namespace

json TraceToJson(const core::ExecutionTrace& trace) {
  json nodes = json::array();
  for (const core::TraceNode& node : trace.nodes()) nodes.push_back(NodeToJson(node));
  return {{"plan", trace.plan()},
          {"next", trace.next() ? json(*trace.next()) : json(nullptr)},
          {"nodes", nodes}};
}

json TrialToJson(const sim::TrialConfig& config, const sim::TrialResult& result) {
  const sim::TaskScore& score = result.score;
  return {
      {"scene", config.scene},
      {"plan", config.plan},
      {"args", config.args},
      {"seed", config.seed},
      {"status", std::string(core::RunStatusName(result.run.status))},
      {"report", result.run.report},
      {"failed_node", result.run.failed_node ? json(*result.run.failed_node) : json(nullptr)},
      {"nodes_executed", result.run.nodes_executed},
      {"primitives_sent", result.run.primitives_sent},
      {"simulated_seconds", result.simulated_seconds},
      {"simulation_fault", result.fault},
      {"trace", TraceToJson(result.trace)},
      {"ground_truth",
       {{"note", "simulator truth, for scoring only: MEND never saw it"},
        {"scored", score.scored},
        {"success", score.success},
        {"goal", score.goal},
        {"verdict", score.verdict},
        {"object_position", score.object_position}}},
  };
}

}  // namespace mend::campaign
