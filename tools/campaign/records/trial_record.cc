#include "tools/campaign/records/trial_record.h"

#include <algorithm>

#include "core/operative/completion.h"
#include "tools/campaign/trial/true_causes.h"

namespace mend::campaign {
namespace {

using nlohmann::json;

// The trigger of a failure: the completion message, or how it was detected and what.
std::string Trigger(const core::NodeFailure& failure) {
  if (failure.source == core::FailureSource::kCompletionMessage) {
    return std::string(core::CompletionName(failure.completion));
  }
  return std::string(core::FailureSourceName(failure.source)) + " " + failure.what;
}

json ExplanationJson(const recovery::Explanation& explanation) {
  json chain = json::array();
  for (const recovery::ChainLink& link : explanation.chain) {
    chain.push_back({{"type", link.type}, {"reason", link.reason}, {"action", link.action}});
  }
  const recovery::ChainLink& leaf = explanation.chain.back();
  return {{"kind", CauseKey(explanation)},
          {"type", leaf.type},
          {"reason", leaf.reason},
          {"action", leaf.action},
          {"chain", chain}};
}

json FailureJson(const WorldSample& sample, const PolicyRun& run, size_t index) {
  const recovery::RecoveryEpisode& episode = run.episodes[index];
  json failure;
  failure["node"] = episode.failed_node;
  failure["label"] = episode.failed_label;
  failure["action"] = episode.failed_action;
  const core::TraceNode* node = run.result.trace.Find(episode.failed_node);
  failure["trigger"] = node && node->failure ? Trigger(*node->failure) : episode.failure;
  const std::vector<std::string> causes = TrueCauses(sample, run, index);
  failure["true_causes"] = causes;
  if (episode.chosen && !episode.chosen->chain.empty()) {
    failure["explanation"] = ExplanationJson(*episode.chosen);
    const std::string key = CauseKey(*episode.chosen);
    failure["diagnosis_correct"] = std::find(causes.begin(), causes.end(), key) != causes.end();
  } else {
    failure["explanation"] = nullptr;
    failure["diagnosis_correct"] = nullptr;
  }
  failure["decision"] = std::string(recovery::DecisionName(episode.decision));
  failure["identified_outcome"] = nullptr;
  if (episode.outcome && !episode.outcome->identified.empty()) {
    failure["identified_outcome"] = episode.outcome->identified;
  }
  failure["true_outcome"] = nullptr;
  if (const sim::TrueOutcome* truth =
          sim::FindTrueOutcome(run.true_outcomes, episode.failed_node)) {
    failure["true_outcome"] = truth->label.outcome;
  }
  return failure;
}

int InformationActions(const PolicyRun& run) {
  int count = 0;
  for (const recovery::RecoveryEpisode& episode : run.episodes) {
    if (!episode.outcome) continue;
    for (const recovery::OutcomeTestRun& test : episode.outcome->tests_run) {
      if (test.kind != recovery::OutcomeTest::Kind::kFeedback) ++count;
    }
  }
  return count;
}

// The record's first keys; its world lists the injections `applied` (those whose MOVETO ran).
json Head(const WorldSample& sample, const std::string& policy,
          const std::vector<sim::FiredInjection>& applied) {
  json record;
  record["trial"] = sample.trial;
  record["seed"] = sample.seed;
  record["policy"] = policy;
  record["world"] = WorldToJson(sample, &applied);
  return record;
}

}  // namespace

void VisionCounter::OnEvent(const core::TraceEvent& event) {
  if (event.kind == core::EventKind::kPrimitiveSent && event.text.rfind("(EYE ", 0) == 0) {
    ++calls_;
  }
}

json TrialRecord(const WorldSample& sample, const PolicyRun& run, int vision_calls) {
  json record = Head(sample, run.policy, run.result.fired_injections);
  const bool believed = run.result.run.status == core::RunStatus::kAchieved;
  const bool success = run.result.score.scored && run.result.score.success;
  record["status"] = run.result.fault.empty() ? std::string(recovery::TrialStatusName(run.status))
                     : run.result.stopped     ? std::string("timeout")
                                              : std::string("sim_error");
  record["success"] = success;
  record["believed_success"] = believed;
  record["false_success"] = believed && !success;
  record["actions"] = run.result.run.nodes_executed;
  record["info_actions"] = InformationActions(run);
  record["vision_calls"] = vision_calls;
  record["sim_time_s"] = run.result.simulated_seconds;
  json failures = json::array();
  for (size_t i = 0; i < run.episodes.size(); ++i) failures.push_back(FailureJson(sample, run, i));
  record["failures"] = failures;
  record["verdict"] = run.result.score.verdict;
  if (!run.result.fault.empty()) {
    record["error"] = run.result.fault;
  } else if (run.status == recovery::TrialStatus::kPolicyError ||
             run.status == recovery::TrialStatus::kPolicyTimeout) {
    record["error"] = run.episodes.back().why;  // the policy's fault, as its episode says
  }
  return record;
}

json ErrorRecord(const WorldSample& sample, const std::string& policy, const std::string& what,
                 const std::string& status) {
  json record = Head(sample, policy, {});  // nothing ran: nothing was applied
  record["status"] = status;
  record["success"] = false;
  record["believed_success"] = false;
  record["false_success"] = false;
  record["actions"] = 0;
  record["info_actions"] = 0;
  record["vision_calls"] = 0;
  record["sim_time_s"] = 0.0;
  record["failures"] = json::array();
  record["verdict"] = "";
  record["error"] = what;
  return record;
}

}  // namespace mend::campaign
