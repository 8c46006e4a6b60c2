#include "recovery/retry_recovery_handler.h"

namespace mend::recovery {
namespace {

constexpr char kPrefix[] = "RETRY: ";

}  // namespace

std::vector<core::Step> PreconditionAchievers(const core::KnowledgeBase& kb,
                                              const core::ActionCall& call,
                                              const std::string& what) {
  const core::ActionModel* model = kb.FindAction(call.action);
  if (model == nullptr) return {};
  const core::Bindings bindings = model->Bind(call.args);
  for (const core::FailureReason& reason : model->failure_reasons) {
    const core::Proposition condition = core::Substitute(reason.what, bindings);
    if (reason.kind != core::FailureKind::kPrecondition || core::ToString(condition) != what) {
      continue;
    }
    return core::FindAchievingSteps(kb, core::Condition{reason.kind, condition});
  }
  return {};
}

std::optional<std::string> WhyRepeatCannotRun(const core::RecoveryContext& context) {
  const core::NodeFailure& failure = context.failure;
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  switch (failure.source) {
    case core::FailureSource::kConstraint:
      return "constraint " + failure.what + " is false: INITIATE would refuse the action again";
    case core::FailureSource::kParameter:
      return "bad parameter " + failure.what + ": INITIATE would refuse the action again";
    case core::FailureSource::kInterpretation:
      return "INTERPRET cannot turn the action into primitives (" + failure.what + ")";
    case core::FailureSource::kPrecondition:
      if (node != nullptr &&
          !PreconditionAchievers(context.knowledge.kb, node->call, failure.what).empty()) {
        return std::nullopt;
      }
      return "precondition " + failure.what + " is false and no action achieves it";
    case core::FailureSource::kCompletionMessage:
    case core::FailureSource::kPostcondition:
      return std::nullopt;
  }
  return std::nullopt;
}

int RetryRecoveryHandler::RetriesOf(const std::string& action) const {
  const auto it = retries_.find(action);
  return it == retries_.end() ? 0 : it->second;
}

core::RecoveryDecision RetryRecoveryHandler::Recover(core::RecoveryContext& context) {
  RecoveryEpisode episode = StartEpisode(context);
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  PatchPlan patch;
  if (node == nullptr) {
    episode.why = "no failed node to repeat";
    return budget().Decide(context, patch, kPrefix, std::move(episode));
  }
  if (const std::optional<std::string> why = WhyRepeatCannotRun(context)) {
    episode.why = "cannot repeat " + episode.failed_action + ": " + *why;
    return budget().Decide(context, patch, kPrefix, std::move(episode));
  }
  const int done = RetriesOf(episode.failed_action);
  if (done >= retry_limit_) {
    episode.decision = RecoveryEpisode::Decision::kBudgetExhausted;
    episode.why = "retry limit reached: " + episode.failed_action + " already repeated " +
                  std::to_string(done) + " time(s) (limit " + std::to_string(retry_limit_) + ")";
    const std::string report = core::AbortReport(context, kPrefix + episode.why + ".");
    Record(std::move(episode));
    return core::RecoveryDecision::Abort(report);
  }
  patch.ok = true;
  patch.steps = {core::Step{node->call.action, node->call.args, {}}};
  patch.actions = {episode.failed_action};
  episode.why = "repeat " + episode.failed_action + " from the current state (retry " +
                std::to_string(done + 1) + " of " + std::to_string(retry_limit_) + ")";
  core::RecoveryDecision decision = budget().Decide(context, patch, kPrefix, std::move(episode));
  if (decision.kind == core::RecoveryDecision::Kind::kPatch) ++retries_[patch.actions.front()];
  return decision;
}

}  // namespace mend::recovery
