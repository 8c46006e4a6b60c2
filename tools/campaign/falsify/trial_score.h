// The falsifier's score of a trial: a number in [-1, 1] whose sign says whether the task really
// succeeded (> 0) or failed (< 0), and which falls as the trial goes worse, so that a search can
// follow it toward failure before it finds one.
//
//   success:  0.5 (1 - recoveries / (budget + 1)) + 0.5 margin          in (0, 1]
//   failure: -0.5 max(distance, 0.01) - 0.5 [human aid]                  in [-1, 0)
//   no score (a simulation fault, a trial that threw, a plan without a goal): -1
//
// recoveries: the failures the policy patched (each spends one of the trial's budget); margin
// (PICKUP): the rock's rise above the lifted height, (rise - 0.05) / (0.15 - 0.05) clamped to
// [0, 1], which falls as a rock slips in the hand; (COLLECT) 1 - offset / tolerance from the
// station's centre. distance (PICKUP): 0.5 (1 - rise / 0.05), clamped, + 0.5 when the rock is not
// between both fingers; (COLLECT) 0.5 (offset - tolerance) / 0.1 m, clamped, + 0.5 when it is not
// resting on the station released. Human aid counts against a failure: a policy that gave up
// did worse than one that spent its budget trying. Every number is ground truth's
// (sim/truth/task_score.h), scoring only.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_TRIAL_SCORE_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_TRIAL_SCORE_H_

#include <nlohmann/json.hpp>
#include <string>

#include "core/kb/knowledge_base.h"
#include "sim/truth/task_score.h"

namespace mend::campaign {

struct TrialScore {
  double score = -1;
  bool failure = true;      // score < 0
  bool constraint = false;  // the first failure's true causes include a constraint (a person's)
  // A failure the search looks for: every failure with include_constraints, else those whose
  // first failure is not a constraint's.
  bool counterexample = true;
  // What the search drives down: the score, or 1 (as a clean success) for an excluded failure.
  double objective = -1;
};

// The height (m) a PICKUP lifts the rock to (LIFT raises the hand 15 cm): a margin of 1.
inline constexpr double kReferenceRise = 0.15;

// Scores `record` (records/trial_record.h) with the truth of its end (`truth`; null when the
// trial threw) for a trial with recovery budget `budget`. A true cause REASON@ACTION is a
// constraint when `kb`'s model of ACTION has a CONSTRAINT about REASON.
TrialScore ScoreTrial(const nlohmann::json& record, const sim::TaskScore* truth, int budget,
                      const core::KnowledgeBase& kb, bool include_constraints);

// Whether "REASON@ACTION" is a constraint cause of `kb`.
bool IsConstraintCause(const std::string& cause, const core::KnowledgeBase& kb);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_TRIAL_SCORE_H_
