#include "recovery/mend_recovery_handler.h"

#include "recovery/decider.h"
#include "recovery/moa_recovery_handler.h"

namespace mend::recovery {

core::RecoveryDecision MendRecoveryHandler::Recover(core::RecoveryContext& context) {
  RecoveryEpisode episode = StartEpisode(context);
  const PatchPlan fra_patch = AnalyseFailureReasons(context, &episode);
  if (!episode.chosen) return budget().Decide(context, fra_patch, "FRA: ", std::move(episode));
  const std::string explanation = "FRA: explanation " + ToString(*episode.chosen) + ". ";
  const core::DeciderClass decider = ClassOf(episode.tree, *episode.chosen, context.knowledge.kb);
  episode.decider = std::string(core::DeciderClassName(decider));
  const std::string decided = explanation + "DECIDER: " + episode.decider + ". ";
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  const OutcomeModel* model =
      node == nullptr || decider == core::DeciderClass::kSimple
          ? nullptr
          : models_.Find(node->call.action, FailedActionReason(episode.tree, *episode.chosen));
  if (model == nullptr) {
    if (decider == core::DeciderClass::kComplex) {
      episode.why += (episode.why.empty() ? "" : "; ") + std::string("no outcome model for ") +
                     (node ? node->call.action : std::string("the action"));
    }
    return budget().Decide(context, fra_patch, decided, std::move(episode));
  }
  episode.outcome = RunOutcomeAnalysis(*model, context, {}, bayes_);
  const std::string summary = decided + MoaSummary(*episode.outcome);
  switch (episode.outcome->result) {
    case OutcomeAnalysis::Result::kIdentified: {
      const PatchPlan patch = OutcomePatch(*episode.outcome, context.knowledge);
      episode.why = patch.why;
      return budget().Decide(context, patch, summary, std::move(episode));
    }
    case OutcomeAnalysis::Result::kAnomaly:
      episode.why = "MOA: " + episode.outcome->why + ": recovery planning aborted";
      return budget().Decide(context, PatchPlan{}, summary, std::move(episode));
    case OutcomeAnalysis::Result::kAmbiguous:
      break;
  }
  episode.why =
      "MOA: " + episode.outcome->why + "; the PLAN-PATCHER's patch instead (" + fra_patch.why + ")";
  return budget().Decide(context, fra_patch, summary, std::move(episode));
}

}  // namespace mend::recovery
