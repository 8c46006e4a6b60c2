// An outcome model fitted to physics (`mend learn`, issue 21): the test matrix of a shipped
// model re-estimated from outcome discovery's readings on training seeds. For every (test,
// outcome) cell, a Jeffreys Beta posterior of the probability that the test reads true, and
// the thesis's 1 / -1 / 0 entry derived from its credible interval, not from the point
// estimate. The outcomes, tests, costs, ACQUIRE-WHEN rules and recoveries are the shipped
// model's; the counts go into the model too (READINGS, FREQUENCIES), for the probabilistic MOA.
#ifndef MEND_TOOLS_CAMPAIGN_LEARNING_OUTCOME_LEARNING_H_
#define MEND_TOOLS_CAMPAIGN_LEARNING_OUTCOME_LEARNING_H_

#include <string>
#include <vector>

#include "recovery/outcome_model.h"
#include "tools/campaign/discovery/outcome_discovery_tables.h"
#include "tools/campaign/learning/beta_posterior.h"

namespace mend::campaign {

// The entry rule. An entry of 1 (or -1) lets MOA eliminate an outcome on a single contrary
// reading (5.2.2), so it is given only when the posterior puts the test's probability of
// reading true (false) at kLearnedSure or more with kLearnedLevel credibility: the interval's
// lower bound at least kLearnedSure gives 1, its upper bound at most 1 - kLearnedSure gives -1,
// anything else 0 ("either").
inline constexpr double kLearnedLevel = 0.95;
inline constexpr double kLearnedSure = 0.9;

// The entry a cell's readings give by the rule above.
int LearnedEntry(const BetaPosterior& posterior);

// One cell of the learned matrix.
struct LearnedCell {
  BetaPosterior posterior;  // pooled over the training runs
  Interval credible;        // at kLearnedLevel
  int entry = 0;            // LearnedEntry
  int shipped = 0;          // the shipped model's entry
};

struct LearnedModel {
  // the shipped model with the learned entries, READINGS and FREQUENCIES (no threshold)
  recovery::OutcomeModel model;
  std::vector<std::vector<LearnedCell>> cells;  // [test][outcome], the model's order
  std::vector<int> outcome_counts;              // labelled failures per outcome, pooled
  int failures = 0;                             // failures of the action, uncatalogued included
};

// The shipped `model` re-estimated from discovery tables of training runs (each tabulated
// against `model`: the same tests and outcomes in the same order; throws
// std::invalid_argument otherwise), their readings pooled cell by cell.
LearnedModel LearnOutcomeModel(const recovery::OutcomeModel& model,
                               const std::vector<DiscoveryTables>& runs);

// The entries that differ from the shipped model, one line each, e.g. "LEFT-BUMP-TEST on
// LEFT-TOUCH: 1 -> 0 (31 of 37 true, 95% credible [0.696, 0.929])".
std::vector<std::string> LearnedDiff(const LearnedModel& learned);

// The learned model as an outcome-model file (recovery/outcome_model_writer.h), `header`
// lines first; above each test's row, its counts per outcome and what the shipped row was;
// `threshold_notes` above the ANOMALY-THRESHOLD, when the model has one.
std::string LearnedModelText(const LearnedModel& learned, const std::vector<std::string>& header,
                             const std::vector<std::string>& threshold_notes = {});

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_LEARNING_OUTCOME_LEARNING_H_
