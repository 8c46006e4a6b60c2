#include "tools/recovery_json.h"

#include <string>

namespace mend::tools {

using nlohmann::json;

json ExplanationToJson(const recovery::Explanation& explanation) {
  json chain = json::array();
  for (const recovery::ChainLink& link : explanation.chain) {
    chain.push_back({{"type", link.type}, {"reason", link.reason}, {"action", link.action}});
  }
  return chain;
}

json FailureTreeToJson(const recovery::FailureTree& tree) {
  json failures = json::array(), actions = json::array(), links = json::array(),
       eliminated = json::array();
  for (const recovery::FailureNode& node : tree.failures) {
    failures.push_back({{"id", node.id},
                        {"type", std::string(recovery::FailureTypeName(node.type))},
                        {"reason", node.reason},
                        {"action", node.action},
                        {"severity", node.severity},
                        {"pruned", node.pruned},
                        {"pruned_why", node.pruned_why}});
  }
  for (const recovery::ActionNode& node : tree.actions) {
    actions.push_back({{"id", node.id},
                       {"trace_node", node.trace_node},
                       {"label", node.label},
                       {"call", node.call_text}});
  }
  for (const recovery::TreeLink& link : tree.links) {
    links.push_back({{"kind", std::string(recovery::LinkKindName(link.kind))},
                     {"failure", link.failure},
                     {"action", link.action}});
  }
  for (const recovery::Elimination& gone : tree.eliminated) {
    eliminated.push_back({{"action", gone.action},
                          {"type", std::string(recovery::FailureTypeName(gone.type))},
                          {"reason", gone.reason},
                          {"why", gone.why}});
  }
  return {{"failures", failures},
          {"actions", actions},
          {"links", links},
          {"eliminated", eliminated},
          {"fra_rationale", tree.fra_rationale}};
}

json EpisodeToJson(const recovery::RecoveryEpisode& episode) {
  json alternatives = json::array();
  for (const recovery::Explanation& other : episode.alternatives) {
    alternatives.push_back(ExplanationToJson(other));
  }
  return {{"failed_node", episode.failed_node},
          {"failed_label", episode.failed_label},
          {"failed_action", episode.failed_action},
          {"failure", episode.failure},
          {"decision", std::string(recovery::DecisionName(episode.decision))},
          {"why", episode.why},
          {"explanation", episode.chosen ? ExplanationToJson(*episode.chosen) : json(nullptr)},
          {"alternatives", alternatives},
          {"patch", episode.patch},
          {"tree", FailureTreeToJson(episode.tree)}};
}

void AddRecoverySummary(const std::vector<recovery::RecoveryEpisode>& episodes, json* record) {
  json all = json::array(), patch = json::array();
  for (const recovery::RecoveryEpisode& episode : episodes) {
    all.push_back(EpisodeToJson(episode));
    for (const std::string& step : episode.patch) patch.push_back(step);
  }
  (*record)["episodes"] = all;
  (*record)["patch"] = patch;
  if (episodes.empty()) {
    (*record)["explanation"] = nullptr;
    (*record)["alternatives"] = json::array();
    (*record)["tree"] = nullptr;
    return;
  }
  const json& last = all.back();
  (*record)["explanation"] = last["explanation"];
  (*record)["alternatives"] = last["alternatives"];
  (*record)["tree"] = last["tree"];
}

}  // namespace mend::tools
