#include "tools/campaign/learning/anomaly_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mend::campaign {
namespace {

// Answers each test with what discovery read in the failure state.
class RecordedTestReader : public recovery::OutcomeTestReader {
 public:
  explicit RecordedTestReader(const std::vector<TestValue>& tests) : tests_(tests) {}
  core::TestReading Feedback(std::string_view test) override { return Find(test); }
  core::TestReading Acquire(std::string_view test) override { return Find(test); }

 private:
  core::TestReading Find(std::string_view test) const {
    for (const TestValue& value : tests_) {
      if (value.test != test) continue;
      if (value.read()) return core::TestReading::Read(value.value, value.detail);
      return core::TestReading::NoReading(value.status + ": " + value.detail);
    }
    return core::TestReading::NoReading("not recorded");
  }
  const std::vector<TestValue>& tests_;
};

std::string Number(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// 1st, 2nd, 3rd, 4th, 11th, 12th, 13th, 21st, ...
std::string Ordinal(int n) {
  const int tens = n % 100, units = n % 10;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th"
                       : units == 1               ? "st"
                       : units == 2               ? "nd"
                       : units == 3               ? "rd"
                                                  : "th";
  return std::to_string(n) + suffix;
}

}  // namespace

recovery::OutcomeAnalysis ReplayBayes(const recovery::OutcomeModel& model,
                                      const std::vector<TestValue>& tests,
                                      const recovery::BayesOptions& options) {
  RecordedTestReader reader(tests);
  return recovery::AnalyseOutcomesBayes(model, reader, {}, "FAILURE-HAND", options);
}

AnomalyCalibration CalibrateAnomalyThreshold(const recovery::OutcomeModel& model,
                                             const std::vector<std::vector<TestValue>>& failures,
                                             double rate, const recovery::BayesOptions& options) {
  recovery::OutcomeModel unthresholded = model;
  unthresholded.anomaly_threshold.reset();
  std::vector<double> scores;
  for (const std::vector<TestValue>& tests : failures) {
    scores.push_back(ReplayBayes(unthresholded, tests, options).log_likelihood.value_or(0));
  }
  std::sort(scores.begin(), scores.end());
  AnomalyCalibration calibration;
  calibration.rate = rate;
  calibration.failures = static_cast<int>(scores.size());
  calibration.rank = static_cast<int>(std::floor(rate * (calibration.failures + 1)));
  if (calibration.rank < 1) return calibration;
  calibration.threshold = scores[calibration.rank - 1];
  calibration.below = static_cast<int>(
      std::lower_bound(scores.begin(), scores.end(), *calibration.threshold) - scores.begin());
  return calibration;
}

std::vector<std::string> CalibrationNotes(const AnomalyCalibration& c) {
  if (!c.threshold) {
    return {"No ANOMALY-THRESHOLD: " + std::to_string(c.failures) +
            " catalogued training failures are too few for a false-anomaly rate of " +
            Number("%.2f", c.rate) + "."};
  }
  return {"The probabilistic MOA's anomaly threshold (split conformal, false-anomaly rate " +
              Number("%.2f", c.rate) + "): the",
          Ordinal(c.rank) + " lowest log-likelihood of its readings over the " +
              std::to_string(c.failures) + " catalogued training failures; " +
              std::to_string(c.below) + " of them (" +
              Number("%.1f", 100.0 * c.below / c.failures) + "%) fall below it."};
}

}  // namespace mend::campaign
