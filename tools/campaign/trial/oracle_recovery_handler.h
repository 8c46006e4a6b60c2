// Policy `oracle`: an upper bound for scoring, not a robot's policy. MEND's recoveries (the
// PLAN-PATCHER's patch for an explanation, DECIDER, an outcome's recovery) given the truth of
// each failure instead of FRA's and MOA's answers: the explanation whose leaf is a true cause
// (tools/campaign/trial/true_causes.h), and the outcome the labeller saw
// (sim/truth/outcome_labeller.h) answering the information-gathering tests, which still run
// for what they measure (a bump test finds the rock's side). A true outcome the model lacks
// (uncatalogued) cannot be told in its terms: MOA then answers from its own tests, as under
// `mend`; where no explanation has a true cause, FRA's choice stands. `oracle` minus `mend`,
// paired, is what a perfect diagnosis would add; what `oracle` still fails is the limit of the
// recovery plans and of the thesis's rules. It lives in the experiment layer, reads ground truth,
// and is never reachable from recovery/ or through the external-policy protocol.
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_ORACLE_RECOVERY_HANDLER_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_ORACLE_RECOVERY_HANDLER_H_

#include <functional>
#include <string>
#include <vector>

#include "recovery/fra_recovery_handler.h"
#include "recovery/outcome_model.h"

namespace mend::campaign {

// The truth of one failure, as the oracle is told it.
struct OracleTruth {
  std::vector<std::string> causes;  // "REASON@ACTION", e.g. "INACCURACY@LOCATE"
  std::string outcome;              // the labeller's outcome, e.g. "LEFT-TOUCH"; "" if none
};

// Asked at each failure, before the oracle decides.
using OracleTruthSource = std::function<OracleTruth(const core::RecoveryContext&)>;

class OracleRecoveryHandler : public recovery::BudgetedRecoveryHandler {
 public:
  // `models` may be null (no outcome models: no outcome recoveries).
  OracleRecoveryHandler(const recovery::OutcomeModels* models, recovery::FraOptions options,
                        OracleTruthSource truth)
      : BudgetedRecoveryHandler(options.max_patches), models_(models), truth_(std::move(truth)) {}

  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

 private:
  const recovery::OutcomeModels* models_;
  OracleTruthSource truth_;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_ORACLE_RECOVERY_HANDLER_H_
