// The probabilistic MOA's anomaly thresholds, calibrated on training failures (issue 21,
// section 2): split conformal, one threshold per outcome (Mondrian, class-conditional). Each
// catalogued training failure is replayed through the probabilistic MOA
// (recovery/bayes_outcome_analysis.h) on the readings discovery recorded in its failure state,
// and scored by the log-likelihood of the readings it takes given its own (true) outcome. An
// outcome's threshold is the k-th lowest score of its n training failures,
// k = floor(rate * (n + 1)); the MOA calls a state an anomaly when its readings score below the
// threshold of every outcome. Then a new failure of any one outcome drawn like its training
// failures is called anomalous with probability at most k / (n + 1) <= rate: a false-anomaly
// rate that holds outcome by outcome, not only on average (one threshold on the likelihood
// under all outcomes, the first version, put 15 of seed 23's 34 DOUBLE-TOUCHes below it once a
// probe bought for them lowered their likelihood).
#ifndef MEND_TOOLS_CAMPAIGN_LEARNING_ANOMALY_CALIBRATION_H_
#define MEND_TOOLS_CAMPAIGN_LEARNING_ANOMALY_CALIBRATION_H_

#include <optional>
#include <string>
#include <vector>

#include "recovery/bayes_outcome_analysis.h"
#include "recovery/outcome_model.h"
#include "tools/campaign/discovery/outcome_discovery_handler.h"

namespace mend::campaign {

// The false-anomaly rate the thresholds are calibrated to.
inline constexpr double kFalseAnomalyRate = 0.05;

// The probabilistic MOA of `model` replayed on one failure's recorded readings (`tests`, as
// discovery read them; a test not among them, or not read, gives no reading).
recovery::OutcomeAnalysis ReplayBayes(const recovery::OutcomeModel& model,
                                      const std::vector<TestValue>& tests,
                                      const recovery::BayesOptions& options = {});

// A catalogued training failure: its outcome (the model's index) and its readings.
struct CalibrationFailure {
  int outcome = 0;
  std::vector<TestValue> tests;
};

// One outcome's threshold.
struct OutcomeCalibration {
  std::string outcome;
  int failures = 0;  // n: its training failures scored
  int rank = 0;      // k; 0 when n is too small for the rate (no threshold)
  std::optional<double> threshold;
  int below = 0;  // its training failures whose score is below the threshold
};

struct AnomalyCalibration {
  double rate = kFalseAnomalyRate;
  std::vector<OutcomeCalibration> outcomes;  // the model's order
  // the training failures called anomalous: below the thresholds of every outcome
  int failures = 0, anomalous = 0;
};

// The thresholds for `model` (its ANOMALY-THRESHOLD(S) ignored) from catalogued `failures`.
AnomalyCalibration CalibrateAnomalyThresholds(const recovery::OutcomeModel& model,
                                              const std::vector<CalibrationFailure>& failures,
                                              double rate = kFalseAnomalyRate,
                                              const recovery::BayesOptions& options = {});

// The thresholds in the model's ANOMALY-THRESHOLDS form (nullopt: NONE).
std::vector<std::optional<double>> Thresholds(const AnomalyCalibration& calibration);

// Comment lines for the model file: how the thresholds were found.
std::vector<std::string> CalibrationNotes(const AnomalyCalibration& calibration);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_LEARNING_ANOMALY_CALIBRATION_H_
