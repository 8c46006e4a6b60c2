#include "recovery/fra_recovery_handler.h"

#include "recovery/failure_tree_builder.h"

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

PatchPlan AnalyseFailureReasons(const core::RecoveryContext& context, RecoveryEpisode* episode) {
  episode->tree = BuildFailureTree(AnalysisInputOf(context));
  ExplanationChoice choice = ChooseExplanation(episode->tree);
  episode->chosen = std::move(choice.chosen);
  episode->alternatives = std::move(choice.alternatives);
  PatchPlan patch;
  if (!episode->chosen) {
    episode->why = Unexplained(episode->tree);
  } else {
    patch = PatchFor(episode->tree, *episode->chosen, context.knowledge);
    episode->why = patch.why;
  }
  return patch;
}

core::RecoveryDecision PatchBudget::Decide(const core::RecoveryContext& context,
                                           const PatchPlan& patch, const std::string& prefix,
                                           RecoveryEpisode episode) {
  if (!patch.ok) {
    episode.decision = RecoveryEpisode::Decision::kHumanAid;
    const std::string why = episode.why;
    record_(std::move(episode));
    return core::RecoveryDecision::Abort(
        core::AbortReport(context, prefix + why + ": human aid requested."));
  }
  if (patches_ >= max_patches_) {
    episode.decision = RecoveryEpisode::Decision::kBudgetExhausted;
    episode.why = "recovery budget exhausted: " + std::to_string(max_patches_) +
                  " patch(es) already made this trial; would patch " + Joined(patch.actions);
    const std::string why = episode.why;
    record_(std::move(episode));
    return core::RecoveryDecision::Abort(core::AbortReport(context, prefix + why + "."));
  }
  ++patches_;
  episode.decision = RecoveryEpisode::Decision::kPatched;
  episode.patch = patch.actions;
  record_(std::move(episode));
  return core::RecoveryDecision::Patch(patch.steps, prefix + "Patch: " + Joined(patch.actions));
}

core::RecoveryDecision FraRecoveryHandler::Recover(core::RecoveryContext& context) {
  RecoveryEpisode episode = StartEpisode(context);
  const PatchPlan patch = AnalyseFailureReasons(context, &episode);
  const std::string explanation =
      episode.chosen ? "explanation " + ToString(*episode.chosen) + ". " : "";
  return budget().Decide(context, patch, "FRA: " + explanation, std::move(episode));
}

}  // namespace mend::recovery
