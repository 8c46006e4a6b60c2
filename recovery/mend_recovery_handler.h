// Policy `mend` (thesis 5.5, Fig 3.2: the thesis's integration): failure reason analysis
// first; DECIDER sends SIMPLE reasons (SERVO-ERROR) straight to the PLAN-PATCHER and COMPLEX
// ones (location errors) to multiple outcome analysis when the failed action has an outcome
// model for that reason. An anomaly aborts recovery planning (5.2.5); when MOA cannot tell
// the remaining outcomes apart, the PLAN-PATCHER's patch for the explanation is used.
#ifndef MEND_RECOVERY_MEND_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_MEND_RECOVERY_HANDLER_H_

#include <optional>

#include "recovery/bayes_outcome_analysis.h"
#include "recovery/fra_recovery_handler.h"
#include "recovery/outcome_model.h"

namespace mend::recovery {

class MendRecoveryHandler : public BudgetedRecoveryHandler {
 public:
  // With `bayes`: policy mend-bayes, the probabilistic MOA after FRA and DECIDER.
  explicit MendRecoveryHandler(const OutcomeModels& models, FraOptions options = {},
                               std::optional<BayesOptions> bayes = std::nullopt)
      : BudgetedRecoveryHandler(options.max_patches), models_(models), bayes_(std::move(bayes)) {}

  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

 private:
  const OutcomeModels& models_;
  std::optional<BayesOptions> bayes_;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_MEND_RECOVERY_HANDLER_H_
