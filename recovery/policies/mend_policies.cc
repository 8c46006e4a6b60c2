// The thesis's policies: `fra` (failure reason analysis and PLAN-PATCHER, chapter 4), `moa`
// (multiple outcome analysis and the outcome's recovery, chapter 5), `mend` (FRA, DECIDER,
// MOA for COMPLEX reasons, PLAN-PATCHER: 5.5), and the last two with the probabilistic MOA
// (`moa-bayes`, `mend-bayes`: recovery/bayes_outcome_analysis.h, issue 21).
#include "recovery/mend_recovery_handler.h"
#include "recovery/moa_recovery_handler.h"
#include "recovery/policy.h"

namespace mend::recovery {
namespace {

std::unique_ptr<RecordingRecoveryHandler> MakeFra(const PolicyOptions& options) {
  return std::make_unique<FraRecoveryHandler>(options.fra);
}
std::unique_ptr<RecordingRecoveryHandler> MakeMoa(const PolicyOptions& options) {
  return std::make_unique<MoaRecoveryHandler>(options.models(), options.fra);
}
std::unique_ptr<RecordingRecoveryHandler> MakeMend(const PolicyOptions& options) {
  return std::make_unique<MendRecoveryHandler>(options.models(), options.fra);
}
std::unique_ptr<RecordingRecoveryHandler> MakeMoaBayes(const PolicyOptions& options) {
  return std::make_unique<MoaRecoveryHandler>(options.models(), options.fra, options.bayes);
}
std::unique_ptr<RecordingRecoveryHandler> MakeMendBayes(const PolicyOptions& options) {
  return std::make_unique<MendRecoveryHandler>(options.models(), options.fra, options.bayes);
}

}  // namespace
}  // namespace mend::recovery

MEND_REGISTER_POLICY(kFraRegistered, {"fra", "failure reason analysis and PLAN-PATCHER", 30, false,
                                      mend::recovery::MakeFra})
MEND_REGISTER_POLICY(kMoaRegistered, {"moa", "multiple outcome analysis and the outcome's recovery",
                                      40, true, mend::recovery::MakeMoa})
MEND_REGISTER_POLICY(kMendRegistered,
                     {"mend", "FRA, DECIDER, MOA for COMPLEX reasons, PLAN-PATCHER", 50, true,
                      mend::recovery::MakeMend})
MEND_REGISTER_POLICY(kMoaBayesRegistered, {"moa-bayes", "moa with the probabilistic MOA", 60, true,
                                           mend::recovery::MakeMoaBayes})
MEND_REGISTER_POLICY(kMendBayesRegistered, {"mend-bayes", "mend with the probabilistic MOA", 70,
                                            true, mend::recovery::MakeMendBayes})
