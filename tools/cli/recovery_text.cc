#include "tools/cli/recovery_text.h"

namespace mend::tools {
namespace {

std::string FailureText(const recovery::FailureNode& node) {
  return "F" + std::to_string(node.id) + " " + std::string(recovery::FailureTypeName(node.type)) +
         " " + node.reason + (node.pruned ? "  [pruned: " + node.pruned_why + "]" : "");
}

std::string ActionText(const recovery::ActionNode& node) {
  return "A" + std::to_string(node.id) + " " + node.label + " " + node.call_text;
}

std::string TreeText(const recovery::FailureTree& tree) {
  std::string text = "  failure tree:\n";
  for (const recovery::TreeLink& link : tree.links) {
    const recovery::FailureNode& failure = tree.failures[link.failure];
    const recovery::ActionNode& action = tree.actions[link.action];
    const std::string kind(recovery::LinkKindName(link.kind));
    text += link.kind == recovery::LinkKind::kPrff
                ? "    " + ActionText(action) + " --" + kind + "--> " + FailureText(failure) + "\n"
                : "    " + FailureText(failure) + " --" + kind + "--> " + ActionText(action) + "\n";
  }
  for (const recovery::Elimination& gone : tree.eliminated) {
    text += "    eliminated: " + std::string(recovery::FailureTypeName(gone.type)) + " " +
            gone.reason + " (" + gone.why + ")\n";
  }
  if (!tree.fra_rationale.empty()) text += "    FRA-ROUTINE: " + tree.fra_rationale + "\n";
  return text;
}

// Multiple outcome analysis: each test with its answer and what it eliminated, the result.
std::string OutcomeText(const recovery::OutcomeAnalysis& analysis) {
  std::string text = "  multiple outcome analysis (" + analysis.model + "):\n";
  for (const recovery::OutcomeTestRun& run : analysis.tests_run) {
    const bool read = run.reading.status == core::TestReading::Status::kRead;
    std::string eliminated;
    for (const std::string& o : run.eliminated) eliminated += " " + o;
    text +=
        "    " + std::string(run.kind == recovery::OutcomeTest::Kind::kAcquire ? "ACQUIRE " : "") +
        run.test + ": " + (read ? (run.reading.value ? "true" : "false") : "no reading") + " (" +
        run.reading.detail + ")" +
        (read ? "; eliminated" + (eliminated.empty() ? std::string(" nothing") : eliminated) : "") +
        "\n";
  }
  text += "    " + std::string(recovery::OutcomeResultName(analysis.result)) + ": " + analysis.why +
          "\n";
  return text;
}

}  // namespace

std::string FormatEpisode(const recovery::RecoveryEpisode& episode) {
  std::string text = "recovery at " + episode.failed_label + " " + episode.failed_action + ": " +
                     episode.failure + "\n";
  if (!episode.tree.failures.empty()) text += TreeText(episode.tree);
  text += "  explanation: " +
          (episode.chosen ? recovery::ToString(*episode.chosen) : std::string("none")) + "\n";
  for (const recovery::Explanation& other : episode.alternatives) {
    text += "  alternative: " + recovery::ToString(other) + "\n";
  }
  if (!episode.decider.empty()) text += "  DECIDER: " + episode.decider + "\n";
  if (episode.outcome) text += OutcomeText(*episode.outcome);
  if (!episode.patch.empty()) {
    text += "  patch:";
    for (size_t i = 0; i < episode.patch.size(); ++i) text += (i ? "; " : " ") + episode.patch[i];
    text += "\n";
  }
  text += "  decision: " + std::string(recovery::DecisionName(episode.decision)) +
          (episode.why.empty() ? "" : " (" + episode.why + ")") + "\n";
  return text;
}

}  // namespace mend::tools
