// The probabilistic multiple outcome analysis (issue 21, policies moa-bayes and mend-bayes),
// beside the thesis's elimination (recovery/multiple_outcome_analysis.h), on the same model and
// the same tests. It weighs readings instead of eliminating on one: every feedback test is read
// (they are free); then, while no recovery class (the outcomes that share a recovery) has
// posterior `level`, the information-gathering action with the largest expected information
// about the recovery class per unit of cost is run (recovery/outcome_belief.h); then an
// ACQUIRE-WHEN test that tells apart outcomes sharing the likeliest recovery, which the
// recovery may need (PISV-BUMP-TEST finds the object's side and place, 5.2.3). At the end, an
// anomaly when the readings are unlike every catalogued outcome: their log-likelihood given
// each outcome below its ANOMALY-THRESHOLDS entry (calibrated per outcome by `mend learn`), or
// (an older model) their log-likelihood under all of them below its one ANOMALY-THRESHOLD;
// ambiguous, as in the thesis's MOA, when a test
// gave no reading and no recovery reached `level`, or the recovery's measurement gave none;
// else the most probable outcome of the likeliest recovery is identified and its recovery
// given, its posterior in `why` (below `level` when no test was left).
#ifndef MEND_RECOVERY_BAYES_OUTCOME_ANALYSIS_H_
#define MEND_RECOVERY_BAYES_OUTCOME_ANALYSIS_H_

#include <string>
#include <vector>

#include "recovery/multiple_outcome_analysis.h"
#include "recovery/outcome_belief.h"
#include "recovery/outcome_model.h"

namespace mend::recovery {

struct BayesOptions {
  // stop acquiring when the best recovery class's posterior reaches this
  double level = 0.95;
  // a test whose expected information (nats) is below this is not worth running
  double min_gain = 1e-6;
  BeliefOptions belief;
};

OutcomeAnalysis AnalyseOutcomesBayes(const OutcomeModel& model, OutcomeTestReader& reader,
                                     const std::vector<std::string>& args,
                                     const std::string& failure_frame,
                                     const BayesOptions& options = {});

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_BAYES_OUTCOME_ANALYSIS_H_
