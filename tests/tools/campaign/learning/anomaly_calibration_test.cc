// The probabilistic MOA's anomaly threshold (tools/campaign/learning/anomaly_calibration.h):
// split conformal on the log-likelihoods of catalogued training failures' readings.
#include "tools/campaign/learning/anomaly_calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "recovery/outcome_model_parser.h"

namespace mend::campaign {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

recovery::OutcomeModel Model() {
  const auto parsed = recovery::ParseOutcomeModels(
      "(OUTCOME-MODEL C\n  (ACTION MOVE-HAND-TO-GRASP (rock))\n  (OUTCOMES A B)\n"
      "  (FEEDBACK F 1 -1)\n  (READINGS F 19/20 1/20)\n  (FEEDBACK G 0 0)\n"
      "  (READINGS G 10/20 10/20)\n  (RECOVERY A NULL-PLAN)\n  (RECOVERY B SEARCH-LEFT (rock))\n"
      "  (FREQUENCIES 20 20))\n",
      "c.kb");
  EXPECT_TRUE(parsed.ok());
  return parsed.ok() ? parsed.value->models.front() : recovery::OutcomeModel{};
}

std::vector<TestValue> Readings(bool f, bool g) {
  return {{"F", false, "read", f, ""}, {"G", false, "read", g, ""}};
}

TEST(AnomalyCalibration, TheThresholdIsTheKthLowestScore) {
  // 39 failures: k = floor(0.05 * 40) = 2. Every pattern has the same likelihood here but the
  // unread one, whose G reading is missing: a higher likelihood (fewer readings)
  std::vector<std::vector<TestValue>> failures(37, Readings(true, true));
  failures.push_back({{"F", false, "read", true, ""}, {"G", false, "no-reading", false, ""}});
  failures.push_back(Readings(false, false));
  const AnomalyCalibration c = CalibrateAnomalyThreshold(Model(), failures);
  EXPECT_EQ(c.failures, 39);
  EXPECT_EQ(c.rank, 2);
  ASSERT_TRUE(c.threshold.has_value());
  const double both = std::log(0.5 * (19.5 / 21) * 0.5 + 0.5 * (1.5 / 21) * 0.5);
  EXPECT_NEAR(*c.threshold, both, 1e-12);
  EXPECT_EQ(c.below, 0);  // ties with the threshold are not below it
  EXPECT_LE(static_cast<double>(c.below) / c.failures, c.rate);
  EXPECT_THAT(CalibrationNotes(c)[1], HasSubstr("2nd lowest log-likelihood of its readings over "
                                                "the 39 catalogued training failures; 0 of them"));
}

TEST(AnomalyCalibration, ReplayingTheReadingsScoresThemAsTheMoaWould) {
  const recovery::OutcomeAnalysis analysis = ReplayBayes(Model(), Readings(false, true));
  EXPECT_EQ(analysis.identified, "B");
  ASSERT_TRUE(analysis.log_likelihood.has_value());
  const double expected = std::log(0.5 * (1.5 / 21) * 0.5 + 0.5 * (19.5 / 21) * 0.5);
  EXPECT_NEAR(*analysis.log_likelihood, expected, 1e-12);
}

TEST(AnomalyCalibration, TooFewFailuresForTheRateGiveNoThreshold) {
  const std::vector<std::vector<TestValue>> failures(18, Readings(true, false));
  const AnomalyCalibration c = CalibrateAnomalyThreshold(Model(), failures);
  EXPECT_EQ(c.rank, 0);  // floor(0.05 * 19) = 0
  EXPECT_FALSE(c.threshold.has_value());
  EXPECT_THAT(CalibrationNotes(c), ElementsAre(HasSubstr("No ANOMALY-THRESHOLD: 18 catalogued")));
}

}  // namespace
}  // namespace mend::campaign
