// Policy `retry`: the naive baseline of thesis 1.3 (Nilsson's executor: "execution time failures
// were handled by the simple means of repeating the failed action, but the system had no good
// understanding of whether this would work or not"). On a failure, repeat the failed action from
// the current state, at most `retry_limit` times per action and within the trial's recovery
// budget; no failure reason analysis, no explanation.
#ifndef MEND_RECOVERY_RETRY_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_RETRY_RECOVERY_HANDLER_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "recovery/fra_recovery_handler.h"

namespace mend::recovery {

// The steps the knowledge base finds achieve the false precondition `what` (its text) of
// `call` (core::FindAchievingSteps); empty when none does, or `what` is no precondition of it.
std::vector<core::Step> PreconditionAchievers(const core::KnowledgeBase& kb,
                                              const core::ActionCall& call,
                                              const std::string& what);

// Why repeating the failed action of `context` could run nothing, or nothing when it could: a
// false constraint, a bad parameter or an action INTERPRET cannot turn into primitives fails
// again before anything is sent, and so does a false precondition no action achieves.
std::optional<std::string> WhyRepeatCannotRun(const core::RecoveryContext& context);

class RetryRecoveryHandler : public BudgetedRecoveryHandler {
 public:
  // Retries each action at most `retry_limit` times per trial, `max_patches` patches in all.
  explicit RetryRecoveryHandler(int retry_limit, FraOptions options = {})
      : BudgetedRecoveryHandler(options.max_patches), retry_limit_(retry_limit) {}

  // The failed node's action again (a patch of that one step), or budget_exhausted when its
  // retries or the trial's budget are spent, or human aid when the repeat could run nothing.
  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

  void Reset() override {
    BudgetedRecoveryHandler::Reset();
    retries_.clear();
  }

  int retry_limit() const { return retry_limit_; }

  // Retries of `action` ("MOVE-HAND-TO-GRASP(ROCK1)") since the last Reset.
  int RetriesOf(const std::string& action) const;

 private:
  int retry_limit_;
  std::map<std::string, int> retries_;  // by the action's call text
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_RETRY_RECOVERY_HANDLER_H_
