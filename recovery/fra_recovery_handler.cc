#include "recovery/fra_recovery_handler.h"

#include "recovery/failure_tree_builder.h"
#include "recovery/plan_patcher.h"

namespace mend::recovery {
namespace {

// Why nothing explains the failure: the reasons the history pruned, or the FRA's verdict.
std::string Unexplained(const FailureTree& tree) {
  std::string why;
  for (int reason : tree.ReasonsOf(0)) {
    const FailureNode& node = tree.failures[reason];
    if (!node.pruned) continue;
    why += (why.empty() ? "" : "; ") + std::string(FailureTypeName(node.type)) + " " + node.reason +
           " " + node.pruned_why;
  }
  if (why.empty()) why = "every possible reason was eliminated (" + tree.fra_rationale + ")";
  return "no explanation: " + why;
}

std::string Joined(const std::vector<std::string>& actions) {
  std::string text;
  for (const std::string& action : actions) text += (text.empty() ? "" : "; ") + action;
  return text;
}

}  // namespace

core::RecoveryDecision FraRecoveryHandler::Recover(core::RecoveryContext& context) {
  RecoveryEpisode episode = StartEpisode(context);
  episode.tree = BuildFailureTree(AnalysisInputOf(context));
  ExplanationChoice choice = ChooseExplanation(episode.tree);
  episode.chosen = std::move(choice.chosen);
  episode.alternatives = std::move(choice.alternatives);
  PatchPlan patch;
  if (!episode.chosen) {
    episode.why = Unexplained(episode.tree);
  } else {
    patch = PatchFor(episode.tree, *episode.chosen, context.knowledge);
    episode.why = patch.why;
  }
  const std::string explanation =
      episode.chosen ? "explanation " + ToString(*episode.chosen) + ". " : "";
  if (!patch.ok) {
    episode.decision = RecoveryEpisode::Decision::kHumanAid;
    Record(episode);
    return core::RecoveryDecision::Abort(
        core::AbortReport(context, "FRA: " + explanation + episode.why + ": human aid requested."));
  }
  if (patches_ >= options_.max_patches) {
    episode.decision = RecoveryEpisode::Decision::kBudgetExhausted;
    episode.why = "recovery budget exhausted: " + std::to_string(options_.max_patches) +
                  " patch(es) already made this trial; would patch " + Joined(patch.actions);
    Record(episode);
    return core::RecoveryDecision::Abort(
        core::AbortReport(context, "FRA: " + explanation + episode.why + "."));
  }
  ++patches_;
  episode.decision = RecoveryEpisode::Decision::kPatched;
  episode.patch = patch.actions;
  Record(episode);
  return core::RecoveryDecision::Patch(patch.steps,
                                       "FRA: " + explanation + "Patch: " + Joined(patch.actions));
}

}  // namespace mend::recovery
