// A multiple outcome model (thesis chapter 5, design.md section 4): what the outcomes of an
// action can be, the tests that tell them apart (feedback tests and information-gathering
// actions, each with its row of the test matrix), the order in which information is acquired,
// and the recovery for each outcome. Data, loaded from core/knowledge/outcomes/*.kb.
#ifndef MEND_RECOVERY_OUTCOME_MODEL_H_
#define MEND_RECOVERY_OUTCOME_MODEL_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"
#include "core/kb/knowledge_base.h"
#include "recovery/test_matrix.h"

namespace mend::recovery {

// The step argument naming the hand frame at the failure (registered in the world model by MOA).
inline constexpr std::string_view kFailureHand = "FAILURE-HAND";

// The cost Matrix() gives a feedback test: free to read, but TestMatrix costs are positive.
inline constexpr double kFeedbackMatrixCost = 0.001;

// How often a test read true in one outcome, in the failures a model was learned from
// (`mend learn`): `true_count` of `count`.
struct ReadingCount {
  int true_count = 0;
  int count = 0;
};

// A row of the test matrix: a test and what it must be in each outcome.
struct OutcomeTest {
  enum class Kind {
    kFeedback,  // reads the feedback already there (Fig 5.4/5.5): free
    kAcquire,   // an information-gathering action run in state ACQUIRE (Fig 5.6): has a cost
  };
  std::string name;  // e.g. "HAND-ON-OBJECT", "TOUCH-TEST"
  Kind kind = Kind::kFeedback;
  double cost = 0;  // kAcquire: relative cost (seconds of robot time, roughly); 0 for feedback
  std::vector<int> entries;  // one per outcome of the model: 1, -1 or 0
  // The READINGS clause (a learned model): one count per outcome; empty when not given.
  std::vector<ReadingCount> readings;
  core::SourceLocation where;
};

// When an information-gathering action is worth running (5.2.3): while any of `if_any`
// remains among the candidates. Rules are tried in file order; the first that applies and
// whose test separates two remaining candidates is run.
struct AcquireRule {
  std::string test;
  std::vector<std::string> if_any;
  core::SourceLocation where;
};

// The recovery for an outcome (Fig 5.7): steps spliced after the failed node. Step arguments
// are the model's parameters or the keyword FAILURE-HAND (the hand frame at the failure,
// registered in the world model by MOA). No steps (NULL-PLAN): nothing more, go on.
// HUMAN-AID (ours, issue 21): a state the model names but MEND cannot recover from, an anomaly
// it knows (e.g. the thesis's Fig 5.8, "the object is too large and hence not graspable"):
// recovery planning ends and asks a person.
struct OutcomeRecovery {
  std::string outcome;
  std::vector<core::Step> steps;
  bool human_aid = false;  // HUMAN-AID: no steps, ask a person
  core::SourceLocation where;
};

// The recovery's steps (and HUMAN-AID) as text: two outcomes share a recovery when their keys
// are equal. "" for NULL-PLAN.
std::string RecoveryKey(const OutcomeRecovery& recovery);

// The keyword of a recovery that asks for human aid.
inline constexpr std::string_view kHumanAidRecovery = "HUMAN-AID";

struct OutcomeModel {
  std::string name;                   // e.g. "MHTG-OUTCOMES"
  std::string action;                 // the action it models, e.g. "MOVE-HAND-TO-GRASP"
  std::vector<std::string> params;    // the action's parameters as named in the file, e.g. "rock"
  core::SourceLocation action_where;  // where the ACTION clause names `action`
  // The FRA reasons (kb reason names, e.g. "SLIDE-OUT", "LOCATION") this model is for; empty:
  // any failure of `action`.
  std::vector<std::string> applies_to;
  std::vector<core::SourceLocation> applies_to_where;  // where each of applies_to is written
  std::vector<std::string> outcomes;
  std::vector<OutcomeTest> tests;  // feedback tests first is usual, but any order is kept
  std::vector<AcquireRule> rules;
  std::vector<OutcomeRecovery> recoveries;  // one per outcome
  // The FREQUENCIES clause (a learned model): how many of the failures it was learned from
  // each outcome was, one per outcome; empty when not given.
  std::vector<int> frequencies;
  // The ANOMALY-THRESHOLD clause (a learned model): the natural log of the readings'
  // likelihood under the catalogued outcomes below which the probabilistic MOA calls the state
  // an anomaly (recovery/bayes_outcome_analysis.h).
  std::optional<double> anomaly_threshold;
  // The ANOMALY-THRESHOLDS clause (a learned model), one per outcome: the natural log of the
  // readings' likelihood given that outcome below which the readings are unlike it; the state
  // is an anomaly when they are unlike every outcome. nullopt (NONE in the file): too few
  // training failures of that outcome to calibrate one, so no state is unlike it. Empty when
  // not given; a model has this clause or ANOMALY-THRESHOLD, not both.
  std::vector<std::optional<double>> anomaly_thresholds;
  core::SourceLocation where;  // of the model's name

  // Index of `outcome` / `test`, or -1.
  int OutcomeIndex(std::string_view outcome) const;
  int TestIndex(std::string_view test) const;
  // The recovery of `outcome`, or null.
  const OutcomeRecovery* RecoveryOf(std::string_view outcome) const;
  // The whole matrix, for `mend tests-min`: every test in file order, uniform priors (1 each)
  // and has_costs set, an ACQUIRE test costing its cost and a FEEDBACK test
  // kFeedbackMatrixCost (TestMatrix costs must be positive).
  TestMatrix Matrix() const;
};

// Every outcome model MEND knows.
struct OutcomeModels {
  std::vector<OutcomeModel> models;

  // The model for a failure of `action` whose chosen reason is `reason`: the first whose
  // applies_to names the reason, else the first with an empty applies_to. With `reason` empty
  // (no failure reason analysis: policy moa), the first model of `action`. Null when none.
  const OutcomeModel* Find(std::string_view action, std::string_view reason = {}) const;
  const OutcomeModel* FindByName(std::string_view name) const;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_OUTCOME_MODEL_H_
