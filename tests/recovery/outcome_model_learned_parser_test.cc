// The clauses a learned model adds (`mend learn`, issue 21): READINGS, FREQUENCIES and
// ANOMALY-THRESHOLD, and every error in them with its line and column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "recovery/outcome_model_parser.h"
#include "tests/recovery/outcome_model_test_support.h"

namespace mend::recovery {
namespace {

using test::Edited;
using test::Messages;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

// kValid with `clause` added on a line of its own before the model's closing parenthesis.
std::string WithClause(const std::string& clause) {
  std::string text = Edited(0, "");
  text.insert(text.rfind(')'), "\n  " + clause);
  return text;
}

std::vector<std::string> Errors(const std::string& text) {
  return Messages(ParseOutcomeModels(text, "m.kb").diagnostics);
}

TEST(LearnedOutcomeModelClauses, ReadingsFrequenciesAndTheThresholdAreRead) {
  std::string text = WithClause("(READINGS T 3/10 0/12 7/7)");
  text.insert(text.rfind(')'), "\n  (FREQUENCIES 10 12 7)\n  (ANOMALY-THRESHOLD -4.5)");
  const core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(text, "m.kb");
  ASSERT_TRUE(parsed.ok()) << Messages(parsed.diagnostics).front();
  const OutcomeModel& model = parsed.value->models.front();
  const OutcomeTest& t = model.tests[model.TestIndex("T")];
  ASSERT_EQ(t.readings.size(), 3u);
  EXPECT_EQ(t.readings[0].true_count, 3);
  EXPECT_EQ(t.readings[0].count, 10);
  EXPECT_EQ(t.readings[2].true_count, 7);
  EXPECT_THAT(model.tests[model.TestIndex("F")].readings, IsEmpty());
  EXPECT_THAT(model.frequencies, ElementsAre(10, 12, 7));
  EXPECT_EQ(model.anomaly_threshold, -4.5);
}

TEST(LearnedOutcomeModelClauses, AModelWithoutThemHasNone) {
  const core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(Edited(0, ""), "m.kb");
  ASSERT_TRUE(parsed.ok());
  EXPECT_THAT(parsed.value->models.front().frequencies, IsEmpty());
  EXPECT_FALSE(parsed.value->models.front().anomaly_threshold);
}

TEST(LearnedOutcomeModelClauses, ACountIsKOfNWithKAtMostN) {
  EXPECT_THAT(Errors(WithClause("(READINGS T 3/10 13/12 7/7)")),
              ElementsAre("m.kb:10:20: error: expected a count k/n (k true readings of n, 0 <= k "
                          "<= n), found '13/12'"));
  EXPECT_THAT(Errors(WithClause("(READINGS T 3/10 0.5 7/7)")),
              ElementsAre("m.kb:10:20: error: expected a count k/n (k true readings of n, 0 <= k "
                          "<= n), found '0.5'"));
}

TEST(LearnedOutcomeModelClauses, OneCountPerOutcome) {
  EXPECT_THAT(Errors(WithClause("(READINGS T 3/10 0/12)")),
              ElementsAre("m.kb:10:4: error: expected 3 counts (one per outcome), found 2"));
  EXPECT_THAT(Errors(WithClause("(FREQUENCIES 1 2 3 4)")),
              ElementsAre("m.kb:10:22: error: expected 3 counts (one per outcome), found 4"));
}

TEST(LearnedOutcomeModelClauses, ReadingsNameATestOfTheModelOnce) {
  EXPECT_THAT(Errors(WithClause("(READINGS TT 3/10 0/12 7/7)")),
              ElementsAre("m.kb:10:13: error: 'TT' is not a test of M; did you mean 'T'?"));
  std::string twice = WithClause("(READINGS T 3/10 0/12 7/7)");
  twice.insert(twice.rfind(')'), "\n  (READINGS T 1/1 1/1 1/1)");
  EXPECT_THAT(Errors(twice), ElementsAre("m.kb:11:13: error: READINGS of T are given twice"));
}

TEST(LearnedOutcomeModelClauses, TheThresholdIsOneLogLikelihoodAtMostZero) {
  const std::string message =
      "error: ANOMALY-THRESHOLD takes one log-likelihood (a number at most 0), e.g. "
      "(ANOMALY-THRESHOLD -6.5)";
  EXPECT_THAT(Errors(WithClause("(ANOMALY-THRESHOLD 0.5)")), ElementsAre("m.kb:10:22: " + message));
  EXPECT_THAT(Errors(WithClause("(ANOMALY-THRESHOLD -1 -2)")),
              ElementsAre("m.kb:10:4: " + message));
  std::string twice = WithClause("(ANOMALY-THRESHOLD -1)");
  twice.insert(twice.rfind(')'), "\n  (ANOMALY-THRESHOLD -2)");
  EXPECT_THAT(Errors(twice), ElementsAre("m.kb:11:3: error: ANOMALY-THRESHOLD is given twice; "
                                         "first at line 10:3"));
}

TEST(LearnedOutcomeModelClauses, AnomalyThresholdsAreOnePerOutcomeOrNoneAndNotBesideTheOne) {
  const core::Parsed<OutcomeModels> parsed =
      ParseOutcomeModels(WithClause("(ANOMALY-THRESHOLDS -4.5 NONE -3)"), "m.kb");
  ASSERT_TRUE(parsed.ok()) << Messages(parsed.diagnostics).front();
  EXPECT_THAT(parsed.value->models.front().anomaly_thresholds,
              ElementsAre(std::optional<double>(-4.5), std::nullopt, std::optional<double>(-3)));
  EXPECT_THAT(Errors(WithClause("(ANOMALY-THRESHOLDS -4 NONE x)")),
              ElementsAre("m.kb:10:31: error: expected a log-likelihood (a number at most 0) or "
                          "NONE, found 'x'"));
  EXPECT_THAT(Errors(WithClause("(ANOMALY-THRESHOLDS -4 -2)")),
              ElementsAre("m.kb:10:4: error: expected 3 thresholds (one per outcome), found 2"));
  std::string both = WithClause("(ANOMALY-THRESHOLD -4)");
  both.insert(both.rfind(')'), "\n  (ANOMALY-THRESHOLDS -4 -2 -1)");
  EXPECT_THAT(Errors(both), ElementsAre("m.kb:11:4: error: give ANOMALY-THRESHOLD (one for the "
                                        "readings) or ANOMALY-THRESHOLDS (one per outcome), not "
                                        "both"));
}

}  // namespace
}  // namespace mend::recovery
