// The probabilistic MOA's anomaly threshold, calibrated on training failures (issue 21,
// section 2): split conformal. Each catalogued training failure is scored by the log-likelihood
// of the readings the probabilistic MOA takes (recovery/bayes_outcome_analysis.h, replayed on
// the readings discovery recorded in its failure state); the threshold is the k-th lowest score,
// k = floor(rate * (n + 1)), and a state is an anomaly when its score is below it. Then at most
// k - 1 of the n training failures are called anomalous, and a new catalogued failure drawn
// like them is with probability at most k / (n + 1) <= rate.
#ifndef MEND_TOOLS_CAMPAIGN_LEARNING_ANOMALY_CALIBRATION_H_
#define MEND_TOOLS_CAMPAIGN_LEARNING_ANOMALY_CALIBRATION_H_

#include <optional>
#include <string>
#include <vector>

#include "recovery/bayes_outcome_analysis.h"
#include "recovery/outcome_model.h"
#include "tools/campaign/discovery/outcome_discovery_handler.h"

namespace mend::campaign {

// The false-anomaly rate the threshold is calibrated to.
inline constexpr double kFalseAnomalyRate = 0.05;

// The probabilistic MOA of `model` replayed on one failure's recorded readings (`tests`, as
// discovery read them; a test not among them, or not read, gives no reading).
recovery::OutcomeAnalysis ReplayBayes(const recovery::OutcomeModel& model,
                                      const std::vector<TestValue>& tests,
                                      const recovery::BayesOptions& options = {});

struct AnomalyCalibration {
  double rate = kFalseAnomalyRate;
  int failures = 0;  // n: the catalogued training failures scored
  int rank = 0;      // k; 0 when n is too small for the rate (no threshold)
  std::optional<double> threshold;
  int below = 0;  // training failures whose score is below the threshold
};

// The threshold for `model` (its ANOMALY-THRESHOLD ignored) from `failures`, the readings of
// catalogued training failures.
AnomalyCalibration CalibrateAnomalyThreshold(const recovery::OutcomeModel& model,
                                             const std::vector<std::vector<TestValue>>& failures,
                                             double rate = kFalseAnomalyRate,
                                             const recovery::BayesOptions& options = {});

// Comment lines for the model file: how the threshold was found.
std::vector<std::string> CalibrationNotes(const AnomalyCalibration& calibration);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_LEARNING_ANOMALY_CALIBRATION_H_
