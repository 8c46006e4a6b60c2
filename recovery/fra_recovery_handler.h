// Policy `fra` (thesis chapter 4): on each failure, build the failure tree, choose an
// explanation by severity and let PLAN-PATCHER splice in its recovery steps; constraint
// errors, unexplained failures and failures without a patch abort asking for human aid. A
// recovery budget per trial (the number of patches) stops endless repair loops.
#ifndef MEND_RECOVERY_FRA_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_FRA_RECOVERY_HANDLER_H_

#include <functional>
#include <string>

#include "recovery/plan_patcher.h"
#include "recovery/recording_recovery_handler.h"

namespace mend::recovery {

struct FraOptions {
  // Patches allowed per trial; the failure after the last one aborts with budget_exhausted.
  int max_patches = 3;
};

// Failure reason analysis of `context` into `episode`: the tree, the chosen explanation and
// the alternatives, and the PLAN-PATCHER's patch for the chosen one (episode->why says how it
// was composed or why there is none).
PatchPlan AnalyseFailureReasons(const core::RecoveryContext& context, RecoveryEpisode* episode);

// The recovery budget of a trial, and the decision that spends it: a patch within budget is
// spliced in; no patch, or none left, aborts. Every decision is recorded.
class PatchBudget {
 public:
  PatchBudget(int max_patches, std::function<void(RecoveryEpisode)> record)
      : max_patches_(max_patches), record_(std::move(record)) {}

  // Decides on `patch` for `episode` (whose why explains a missing patch); `prefix` starts the
  // explanation ("FRA: explanation ... ").
  core::RecoveryDecision Decide(const core::RecoveryContext& context, const PatchPlan& patch,
                                const std::string& prefix, RecoveryEpisode episode);

  void Reset() { patches_ = 0; }
  int patches() const { return patches_; }

 private:
  int max_patches_;
  std::function<void(RecoveryEpisode)> record_;
  int patches_ = 0;
};

// A recording handler with a recovery budget: the base of the policies that patch (fra, moa,
// mend). Reset starts a new trial: episodes forgotten, the budget restored.
class BudgetedRecoveryHandler : public RecordingRecoveryHandler {
 public:
  explicit BudgetedRecoveryHandler(int max_patches)
      : budget_(max_patches, [this](RecoveryEpisode e) { Record(std::move(e)); }) {}
  BudgetedRecoveryHandler(const BudgetedRecoveryHandler&) = delete;  // the budget records here
  BudgetedRecoveryHandler& operator=(const BudgetedRecoveryHandler&) = delete;

  void Reset() override {
    RecordingRecoveryHandler::Reset();
    budget_.Reset();
  }

  // Patches made since the last Reset.
  int patches() const { return budget_.patches(); }

 protected:
  PatchBudget& budget() { return budget_; }

 private:
  PatchBudget budget_;
};

class FraRecoveryHandler : public BudgetedRecoveryHandler {
 public:
  explicit FraRecoveryHandler(FraOptions options = {})
      : BudgetedRecoveryHandler(options.max_patches), options_(options) {}

  // Failure reason analysis and PLAN-PATCHER for `context.failed_node`; records an episode.
  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

  const FraOptions& options() const { return options_; }

 private:
  FraOptions options_;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_FRA_RECOVERY_HANDLER_H_
