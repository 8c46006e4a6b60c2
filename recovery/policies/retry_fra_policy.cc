// Policy `retry-fra`: the fallback a behaviour tree writes first (Fallback: Retry, Diagnose).
// On a failure, repeat the failed action once per trial when the repeat can run; when it has
// been repeated already, or cannot run, fall back to failure reason analysis and PLAN-PATCHER
// (policy fra). One budget of patches covers both. This file is the whole policy: the
// registry below puts it in --help, "did you mean", the config check and campaigns.
#include <set>
#include <string>

#include "recovery/policy.h"
#include "recovery/retry_recovery_handler.h"

namespace mend::recovery {
namespace {

class RetryFraRecoveryHandler : public BudgetedRecoveryHandler {
 public:
  explicit RetryFraRecoveryHandler(FraOptions options)
      : BudgetedRecoveryHandler(options.max_patches) {}

  core::RecoveryDecision Recover(core::RecoveryContext& context) override {
    RecoveryEpisode episode = StartEpisode(context);
    const core::TraceNode* node = context.trace.Find(context.failed_node);
    if (node != nullptr && !retried_.contains(episode.failed_action) &&
        !WhyRepeatCannotRun(context)) {
      PatchPlan patch;
      patch.ok = true;
      patch.steps = {core::Step{node->call.action, node->call.args, {}}};
      patch.actions = {episode.failed_action};
      episode.why = "repeat " + episode.failed_action + " once before analysing its failure";
      const std::string action = episode.failed_action;
      core::RecoveryDecision decision =
          budget().Decide(context, patch, "RETRY-FRA: ", std::move(episode));
      if (decision.kind == core::RecoveryDecision::Kind::kPatch) retried_.insert(action);
      return decision;
    }
    const PatchPlan patch = AnalyseFailureReasons(context, &episode);
    const std::string explanation =
        episode.chosen ? "explanation " + ToString(*episode.chosen) + ". " : "";
    return budget().Decide(context, patch, "RETRY-FRA: " + explanation, std::move(episode));
  }

  void Reset() override {
    BudgetedRecoveryHandler::Reset();
    retried_.clear();
  }

 private:
  std::set<std::string> retried_;  // the call texts repeated this trial
};

}  // namespace
}  // namespace mend::recovery

MEND_REGISTER_POLICY(kRetryFraRegistered,
                     {"retry-fra",
                      "repeat the failed action once, then failure reason analysis (a behaviour "
                      "tree's fallback)",
                      100, false, [](const mend::recovery::PolicyOptions& options) {
                        return std::make_unique<mend::recovery::RetryFraRecoveryHandler>(
                            options.fra);
                      }})
