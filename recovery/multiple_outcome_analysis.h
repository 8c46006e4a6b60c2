// Multiple outcome analysis (thesis chapter 5, Fig 5.1): what state is the world in after the
// failure? Sequential elimination over the feedback tests of an outcome model (Fig 5.5); then,
// while more than one outcome remains, information-gathering actions chosen by the model's
// ordering rules (5.2.3); then the recovery of the outcome identified (Fig 5.7). An empty
// candidate set is an anomaly (5.2.5); the record of which test eliminated what is kept.
#ifndef MEND_RECOVERY_MULTIPLE_OUTCOME_ANALYSIS_H_
#define MEND_RECOVERY_MULTIPLE_OUTCOME_ANALYSIS_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/actions/action_routines.h"
#include "recovery/outcome_model.h"

namespace mend::recovery {

// Reads one test of the model: the failed action's MOA-ROUTINE behind it.
class OutcomeTestReader {
 public:
  virtual ~OutcomeTestReader() = default;
  // A feedback test: reads what is there.
  virtual core::TestReading Feedback(std::string_view test) = 0;
  // An information-gathering action: runs it (the executive's ACQUIRE state).
  virtual core::TestReading Acquire(std::string_view test) = 0;
};

// One test as run, and what its answer eliminated.
struct OutcomeTestRun {
  std::string test;
  OutcomeTest::Kind kind = OutcomeTest::Kind::kFeedback;
  core::TestReading reading;
  std::vector<std::string> eliminated;  // outcomes this answer removed
  std::vector<std::string> remaining;   // the candidates after it
  // the probabilistic MOA: the posterior over the model's outcomes after it (else empty)
  std::vector<double> posterior;
};

struct OutcomeAnalysis {
  enum class Result {
    kIdentified,  // one outcome remains (or several no test separates, with one recovery)
    kAmbiguous,   // several remain with different recoveries, and no test can separate them
    kAnomaly,     // every outcome was eliminated: abort recovery planning (5.2.5)
  };
  std::string model;
  Result result = Result::kAmbiguous;
  std::vector<OutcomeTestRun> tests_run;  // in order
  std::vector<std::string> remaining;     // the candidates at the end
  std::string identified;                 // kIdentified: the outcome ("A|B" when several)
  std::vector<core::Step> recovery;       // kIdentified: its steps, arguments bound
  bool human_aid = false;                 // kIdentified: its recovery is HUMAN-AID
  std::string why;                        // one sentence for reports
  // The probabilistic MOA (recovery/bayes_outcome_analysis.h): the posterior at the end, one
  // per outcome of the model, and the natural log of the readings' likelihood; else empty.
  std::vector<double> posterior;
  std::optional<double> log_likelihood;
  std::vector<double> outcome_log_likelihoods;  // log P(readings | o), one per outcome
};

// "identified", "ambiguous", "anomaly".
std::string_view OutcomeResultName(OutcomeAnalysis::Result result);

// The recoveries' steps of `outcome` with the parameters bound to `args` and FAILURE-HAND to
// `failure_frame`; empty when it has none.
std::vector<core::Step> BoundRecovery(const OutcomeModel& model, std::string_view outcome,
                                      const std::vector<std::string>& args,
                                      const std::string& failure_frame);

// Whether the recovery of `outcome` is HUMAN-AID.
bool RecoveryAsksForAid(const OutcomeModel& model, std::string_view outcome);

// Runs the analysis of `model` with `reader`. The recovery's parameters are bound to `args`
// (the failed call's arguments) and FAILURE-HAND to `failure_frame` (a frame name).
OutcomeAnalysis AnalyseOutcomes(const OutcomeModel& model, OutcomeTestReader& reader,
                                const std::vector<std::string>& args,
                                const std::string& failure_frame);

// "HAND-ON-OBJECT true (eliminated PALM-TOUCH IN-GRASP OUTSIDE-GRASP); LEFT-BUMP-TEST ...";
// after the probabilistic MOA's readings, the most likely outcome: "(IN-GRASP 0.93)".
std::string DescribeTests(const OutcomeAnalysis& analysis);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_MULTIPLE_OUTCOME_ANALYSIS_H_
