#include "tools/campaign/records/recovery_json.h"

#include <string>

namespace mend::campaign {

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

json OutcomeAnalysisToJson(const recovery::OutcomeAnalysis& analysis) {
  json tests = json::array();
  for (const recovery::OutcomeTestRun& run : analysis.tests_run) {
    const bool read = run.reading.status == core::TestReading::Status::kRead;
    tests.push_back(
        {{"test", run.test},
         {"kind", run.kind == recovery::OutcomeTest::Kind::kAcquire ? "acquire" : "feedback"},
         {"value", read ? json(run.reading.value) : json(nullptr)},
         {"detail", run.reading.detail},
         {"eliminated", run.eliminated},
         {"remaining", run.remaining}});
  }
  return {{"model", analysis.model},
          {"result", std::string(recovery::OutcomeResultName(analysis.result))},
          {"identified", analysis.identified.empty() ? json(nullptr) : json(analysis.identified)},
          {"remaining", analysis.remaining},
          {"tests", tests},
          {"why", analysis.why}};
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
          {"decider", episode.decider.empty() ? json(nullptr) : json(episode.decider)},
          {"outcome_analysis",
           episode.outcome ? OutcomeAnalysisToJson(*episode.outcome) : json(nullptr)},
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
    (*record)["identified_outcome"] = nullptr;
    (*record)["tests_run"] = json::array();
    (*record)["alternatives"] = json::array();
    (*record)["tree"] = nullptr;
    return;
  }
  const json& last = all.back();
  // multiple outcome analysis: the first episode that ran it (later ones follow its recovery)
  (*record)["identified_outcome"] = nullptr;
  (*record)["tests_run"] = json::array();
  for (const recovery::RecoveryEpisode& episode : episodes) {
    if (!episode.outcome || !(*record)["tests_run"].empty()) continue;
    const recovery::OutcomeAnalysis& analysis = *episode.outcome;
    (*record)["identified_outcome"] =
        analysis.identified.empty() ? json(nullptr) : json(analysis.identified);
    json names = json::array();
    for (const recovery::OutcomeTestRun& run : analysis.tests_run) names.push_back(run.test);
    (*record)["tests_run"] = names;
  }
  (*record)["explanation"] = last["explanation"];
  (*record)["alternatives"] = last["alternatives"];
  (*record)["tree"] = last["tree"];
}

}  // namespace mend::campaign
