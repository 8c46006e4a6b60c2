// Policy `moa` (thesis chapter 5 alone): on a failure of an action with an outcome model, find
// out what state the world is in (recovery/multiple_outcome_analysis.h) and splice in that
// outcome's recovery; no failure reason analysis. Failures of actions without a model, an
// anomaly (every outcome eliminated) and an ambiguity abort, asking for human aid.
#ifndef MEND_RECOVERY_MOA_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_MOA_RECOVERY_HANDLER_H_

#include <functional>
#include <string>
#include <string_view>

#include "recovery/fra_recovery_handler.h"
#include "recovery/multiple_outcome_analysis.h"
#include "recovery/outcome_model.h"

namespace mend::recovery {

// Runs `model`'s analysis on the failure of `context`: registers the hand at the failure as
// frame FAILURE-HAND-<node> in the world model (the searches start there, 5.2.4) and reads
// the tests through the failed action's MOA-ROUTINE, acquiring through the executive.
// `filter`, when set, sees each test's reading (the test has run) and returns the reading the
// analysis uses: the experiment layer's upper-bound policy `oracle` answers there from ground
// truth (tools/campaign/trial/oracle_recovery_handler.h). MEND's policies never set it.
using ReadingFilter = std::function<core::TestReading(std::string_view test, core::TestReading)>;
OutcomeAnalysis RunOutcomeAnalysis(const OutcomeModel& model, core::RecoveryContext& context,
                                   const ReadingFilter& filter = {});

// The patch for an identified outcome: its steps, and the actions they expand to.
PatchPlan OutcomePatch(const OutcomeAnalysis& analysis, const core::Knowledge& knowledge);

// "MOA (MHTG-OUTCOMES): HAND-ON-OBJECT true (eliminated ...); ...; outcome LEFT-TOUCH
// identified. " — the start of a decision's explanation.
std::string MoaSummary(const OutcomeAnalysis& analysis);

class MoaRecoveryHandler : public BudgetedRecoveryHandler {
 public:
  explicit MoaRecoveryHandler(const OutcomeModels& models, FraOptions options = {})
      : BudgetedRecoveryHandler(options.max_patches), models_(models) {}

  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

 private:
  const OutcomeModels& models_;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_MOA_RECOVERY_HANDLER_H_
