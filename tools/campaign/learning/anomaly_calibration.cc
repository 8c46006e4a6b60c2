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

AnomalyCalibration CalibrateAnomalyThresholds(const recovery::OutcomeModel& model,
                                              const std::vector<CalibrationFailure>& failures,
                                              double rate, const recovery::BayesOptions& options) {
  recovery::OutcomeModel unthresholded = model;
  unthresholded.anomaly_threshold.reset();
  unthresholded.anomaly_thresholds.clear();
  // each failure's readings as the MOA takes them, scored given every outcome
  std::vector<std::vector<double>> given;
  std::vector<std::vector<double>> scores(model.outcomes.size());
  for (const CalibrationFailure& failure : failures) {
    given.push_back(ReplayBayes(unthresholded, failure.tests, options).outcome_log_likelihoods);
    if (failure.outcome >= 0 && failure.outcome < static_cast<int>(scores.size()) &&
        given.back().size() == scores.size()) {
      scores[failure.outcome].push_back(given.back()[failure.outcome]);
    }
  }
  AnomalyCalibration calibration;
  calibration.rate = rate;
  for (std::size_t o = 0; o < model.outcomes.size(); ++o) {
    std::vector<double>& s = scores[o];
    std::sort(s.begin(), s.end());
    OutcomeCalibration c;
    c.outcome = model.outcomes[o];
    c.failures = static_cast<int>(s.size());
    c.rank = static_cast<int>(std::floor(rate * (c.failures + 1)));
    if (c.rank >= 1) {
      c.threshold = s[c.rank - 1];
      c.below = static_cast<int>(std::lower_bound(s.begin(), s.end(), *c.threshold) - s.begin());
    }
    calibration.outcomes.push_back(c);
  }
  // how many training failures the thresholds call anomalous: unlike every outcome
  const std::vector<std::optional<double>> thresholds = Thresholds(calibration);
  for (const std::vector<double>& g : given) {
    if (g.size() != thresholds.size()) continue;
    ++calibration.failures;
    bool unlike = !thresholds.empty();
    for (std::size_t o = 0; o < g.size() && unlike; ++o) {
      unlike = thresholds[o] && g[o] < *thresholds[o];
    }
    calibration.anomalous += unlike;
  }
  return calibration;
}

std::vector<std::optional<double>> Thresholds(const AnomalyCalibration& calibration) {
  std::vector<std::optional<double>> thresholds;
  for (const OutcomeCalibration& c : calibration.outcomes) thresholds.push_back(c.threshold);
  return thresholds;
}

std::vector<std::string> CalibrationNotes(const AnomalyCalibration& c) {
  std::vector<std::string> lines = {
      "The probabilistic MOA's anomaly thresholds (split conformal per outcome, false-anomaly",
      "rate " + Number("%.2f", c.rate) +
          "): for each outcome, the k-th lowest log-likelihood of the readings the MOA",
      "takes, given that outcome, over that outcome's n training failures, k = floor(" +
          Number("%.2f", c.rate),
      "(n + 1)); a state below every outcome's threshold is an anomaly. Per outcome:"};
  for (const OutcomeCalibration& o : c.outcomes) {
    lines.push_back("  " + o.outcome + ": " +
                    (o.threshold ? Ordinal(o.rank) + " of " + std::to_string(o.failures) + ", " +
                                       std::to_string(o.below) + " below it"
                                 : std::to_string(o.failures) + " failures, too few: NONE"));
  }
  lines.push_back("Training failures below every outcome's threshold: " +
                  std::to_string(c.anomalous) + " of " + std::to_string(c.failures) + " (" +
                  Number("%.1f", c.failures == 0 ? 0.0 : 100.0 * c.anomalous / c.failures) + "%).");
  return lines;
}

}  // namespace mend::campaign
