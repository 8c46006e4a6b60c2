// Policy `moa` (thesis chapter 5 alone): on a failure of an action with an outcome model, find
// out what state the world is in (recovery/multiple_outcome_analysis.h) and splice in that
// outcome's recovery; no failure reason analysis. Failures of actions without a model, an
// anomaly (every outcome eliminated) and an ambiguity abort, asking for human aid.
#ifndef MEND_RECOVERY_MOA_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_MOA_RECOVERY_HANDLER_H_

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "recovery/bayes_outcome_analysis.h"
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
// With `bayes`, the probabilistic analysis (recovery/bayes_outcome_analysis.h) instead of the
// thesis's elimination; each of its information-gathering actions then starts with the hand
// back where the failure left it, as in the readings its likelihoods were learned from.
using ReadingFilter = std::function<core::TestReading(std::string_view test, core::TestReading)>;
OutcomeAnalysis RunOutcomeAnalysis(const OutcomeModel& model, core::RecoveryContext& context,
                                   const ReadingFilter& filter = {},
                                   const std::optional<BayesOptions>& bayes = std::nullopt);

// The patch for an identified outcome: its steps, and the actions they expand to.
PatchPlan OutcomePatch(const OutcomeAnalysis& analysis, const core::Knowledge& knowledge);

// "MOA (MHTG-OUTCOMES): HAND-ON-OBJECT true (eliminated ...); ...; outcome LEFT-TOUCH
// identified. " — the start of a decision's explanation.
std::string MoaSummary(const OutcomeAnalysis& analysis);

class MoaRecoveryHandler : public BudgetedRecoveryHandler {
 public:
  // With `bayes`: policy moa-bayes, the probabilistic analysis.
  explicit MoaRecoveryHandler(const OutcomeModels& models, FraOptions options = {},
                              std::optional<BayesOptions> bayes = std::nullopt)
      : BudgetedRecoveryHandler(options.max_patches), models_(models), bayes_(std::move(bayes)) {}

  core::RecoveryDecision Recover(core::RecoveryContext& context) override;

 private:
  const OutcomeModels& models_;
  std::optional<BayesOptions> bayes_;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_MOA_RECOVERY_HANDLER_H_
