// The probabilistic MOA's anomaly thresholds (tools/campaign/learning/anomaly_calibration.h):
// split conformal per outcome, on the log-likelihoods of catalogued training failures'
// readings given their own outcome; and the MOA calling an anomaly only below every outcome's.
#include "tools/campaign/learning/anomaly_calibration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "recovery/outcome_model_parser.h"
#include "recovery/outcome_model_writer.h"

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
  return {{"F", false, "read", f, "", 0}, {"G", false, "read", g, "", 0}};
}

// log P(F = f, G = g | outcome): F true with 19.5/21 given A, 1.5/21 given B; G 10.5/21
double Given(bool a, bool f) {
  const double p = a ? 19.5 / 21 : 1.5 / 21;
  return std::log((f ? p : 1 - p) * 0.5);
}

TEST(AnomalyCalibration, EachOutcomesThresholdIsTheKthLowestOfItsOwnScores) {
  // A: 39 failures, k = floor(0.05 * 40) = 2; two of them read F false, unlike A
  std::vector<CalibrationFailure> failures(37, {0, Readings(true, true)});
  failures.push_back({0, Readings(false, true)});
  failures.push_back({0, Readings(false, false)});
  // B: 18 failures, too few for the rate: no threshold
  for (int i = 0; i < 18; ++i) failures.push_back({1, Readings(false, true)});
  const AnomalyCalibration c = CalibrateAnomalyThresholds(Model(), failures);
  ASSERT_EQ(c.outcomes.size(), 2u);
  EXPECT_EQ(c.outcomes[0].failures, 39);
  EXPECT_EQ(c.outcomes[0].rank, 2);
  ASSERT_TRUE(c.outcomes[0].threshold.has_value());
  EXPECT_NEAR(*c.outcomes[0].threshold, Given(true, false), 1e-12);
  EXPECT_EQ(c.outcomes[0].below, 0);  // ties with the threshold are not below it
  EXPECT_EQ(c.outcomes[1].rank, 0);   // floor(0.05 * 19) = 0
  EXPECT_FALSE(c.outcomes[1].threshold.has_value());
  // B has no threshold, so nothing is unlike every outcome
  EXPECT_EQ(c.failures, 57);
  EXPECT_EQ(c.anomalous, 0);
  const std::vector<std::string> notes = CalibrationNotes(c);
  EXPECT_THAT(notes, ::testing::Contains(HasSubstr("A: 2nd of 39, 0 below it")));
  EXPECT_THAT(notes, ::testing::Contains(HasSubstr("B: 18 failures, too few: NONE")));
}

TEST(AnomalyCalibration, ReplayingTheReadingsScoresThemGivenEachOutcome) {
  const recovery::OutcomeAnalysis analysis = ReplayBayes(Model(), Readings(false, true));
  EXPECT_EQ(analysis.identified, "B");
  ASSERT_EQ(analysis.outcome_log_likelihoods.size(), 2u);
  EXPECT_NEAR(analysis.outcome_log_likelihoods[0], Given(true, false), 1e-12);
  EXPECT_NEAR(analysis.outcome_log_likelihoods[1], Given(false, false), 1e-12);
}

TEST(AnomalyCalibration, TheMoaCallsAnAnomalyOnlyWhenTheReadingsAreUnlikeEveryOutcome) {
  recovery::OutcomeModel model = Model();
  // F true is unlike B, F false unlike A: with both thresholds between, nothing is unlike both
  model.anomaly_thresholds = {Given(true, true) - 0.01, Given(false, false) - 0.01};
  EXPECT_EQ(ReplayBayes(model, Readings(true, true)).identified, "A");
  EXPECT_EQ(ReplayBayes(model, Readings(false, true)).identified, "B");
  // raise A's above every score and B's above F false's: F false is unlike both
  model.anomaly_thresholds = {0.0, Given(false, false) + 0.01};
  const recovery::OutcomeAnalysis anomaly = ReplayBayes(model, Readings(false, true));
  EXPECT_EQ(anomaly.result, recovery::OutcomeAnalysis::Result::kAnomaly);
  EXPECT_THAT(anomaly.why, HasSubstr("unlike every outcome"));
  // an outcome without a threshold (NONE) is never unlike the readings
  model.anomaly_thresholds = {0.0, std::nullopt};
  EXPECT_NE(ReplayBayes(model, Readings(false, true)).result,
            recovery::OutcomeAnalysis::Result::kAnomaly);
}

TEST(AnomalyCalibration, TheThresholdsAreWrittenAndReadBack) {
  recovery::OutcomeModel model = Model();
  model.anomaly_thresholds = {-4.25, std::nullopt};
  const std::string text = recovery::OutcomeModelText(model);
  EXPECT_THAT(text, HasSubstr("(ANOMALY-THRESHOLDS -4.25 NONE)"));
  const auto parsed = recovery::ParseOutcomeModels(text, "w.kb");
  ASSERT_TRUE(parsed.ok());
  EXPECT_THAT(parsed.value->models.front().anomaly_thresholds,
              ElementsAre(std::optional<double>(-4.25), std::nullopt));
}

}  // namespace
}  // namespace mend::campaign
