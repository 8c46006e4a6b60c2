// The baselines of thesis 1.3, with no failure analysis: `retry` repeats the failed action
// (recovery/retry_recovery_handler.h), `replan` discards the failed action's beliefs, locates
// again and re-enters the plan (recovery/replan_recovery_handler.h).
#include "recovery/policy.h"
#include "recovery/replan_recovery_handler.h"
#include "recovery/retry_recovery_handler.h"

namespace mend::recovery {
namespace {

std::unique_ptr<RecordingRecoveryHandler> MakeRetry(const PolicyOptions& options) {
  return std::make_unique<RetryRecoveryHandler>(options.retry_limit, options.fra);
}

std::unique_ptr<RecordingRecoveryHandler> MakeReplan(const PolicyOptions& options) {
  return std::make_unique<ReplanRecoveryHandler>(options.fra);
}

}  // namespace
}  // namespace mend::recovery

MEND_REGISTER_POLICY(kRetryRegistered,
                     {"retry", "repeat the failed action, at most retry_limit times each", 10,
                      false, mend::recovery::MakeRetry})
MEND_REGISTER_POLICY(kReplanRegistered,
                     {"replan",
                      "discard the failed action's beliefs, LOCATE again, re-enter the "
                      "plan (PLANEX)",
                      20, false, mend::recovery::MakeReplan})
