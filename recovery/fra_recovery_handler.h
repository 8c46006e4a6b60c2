// Policy `fra` (thesis chapter 4): on each failure, build the failure tree, choose an
// explanation by severity and let PLAN-PATCHER splice in its recovery steps; constraint
// errors, unexplained failures and failures without a patch abort asking for human aid. A
// recovery budget per trial (the number of patches) stops endless repair loops.
#ifndef MEND_RECOVERY_FRA_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_FRA_RECOVERY_HANDLER_H_

#include "recovery/recording_recovery_handler.h"

namespace mend::recovery {

struct FraOptions {
  // Patches allowed per trial; the failure after the last one aborts with budget_exhausted.
  int max_patches = 3;
};

class FraRecoveryHandler : public RecordingRecoveryHandler {
 public:
  explicit FraRecoveryHandler(FraOptions options = {}) : options_(options) {}

  // Failure reason analysis and PLAN-PATCHER for `context.failed_node`; records an episode.
  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

  // Starts a new trial: episodes forgotten, the budget restored.
  void Reset() override {
    RecordingRecoveryHandler::Reset();
    patches_ = 0;
  }

  // Patches made since the last Reset.
  int patches() const { return patches_; }
  const FraOptions& options() const { return options_; }

 private:
  FraOptions options_;
  int patches_ = 0;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_FRA_RECOVERY_HANDLER_H_
