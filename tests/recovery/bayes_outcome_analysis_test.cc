// The probabilistic MOA (issue 21) on a small learned model answered from a script: the
// posterior from READINGS and FREQUENCIES, which test it buys next (information per unit of
// cost), when it stops, the recovery class it picks, and the anomaly below ANOMALY-THRESHOLD.
#include "recovery/bayes_outcome_analysis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "recovery/outcome_model_parser.h"
#include "tests/recovery/outcome_model_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A and the other two have different recoveries; B and C share NULL-PLAN. CHEAP and DEAR
// both tell B from C, DEAR better and at ten times the cost.
std::string ModelText(const std::string& threshold) {
  return "(OUTCOME-MODEL T\n"
         "  (ACTION MOVE-HAND-TO-GRASP (rock))\n"
         "  (OUTCOMES A B C)\n"
         "  (FEEDBACK F 1 -1 -1)\n"
         "  (READINGS F 90/100 5/100 10/100)\n"
         "  (ACQUIRE CHEAP 1 0 1 -1)\n"
         "  (READINGS CHEAP 50/100 95/100 5/100)\n"
         "  (ACQUIRE DEAR 10 0 1 -1)\n"
         "  (READINGS DEAR 50/100 99/100 1/100)\n"
         "  (RECOVERY A SEARCH-LEFT (rock))\n"
         "  (RECOVERY B NULL-PLAN)\n"
         "  (RECOVERY C NULL-PLAN)\n"
         "  (FREQUENCIES 20 40 40)\n  " +
         threshold + ")\n";
}

OutcomeModel Model(const std::string& threshold = "") {
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(ModelText(threshold), "t.kb");
  EXPECT_TRUE(parsed.ok());
  return parsed.ok() ? parsed.value->models.front() : OutcomeModel{};
}

class ScriptedReader : public OutcomeTestReader {
 public:
  explicit ScriptedReader(std::map<std::string, bool> answers) : answers_(std::move(answers)) {}
  core::TestReading Feedback(std::string_view test) override { return Answer(test); }
  core::TestReading Acquire(std::string_view test) override { return Answer(test); }
  std::vector<std::string> asked;

 private:
  core::TestReading Answer(std::string_view test) {
    asked.emplace_back(test);
    const auto it = answers_.find(std::string(test));
    if (it == answers_.end()) return core::TestReading::NoReading("scripted: no reading");
    return core::TestReading::Read(it->second, "scripted");
  }
  std::map<std::string, bool> answers_;
};

// (k + 1/2) / (n + 1) for n = 100
double P(int k) {
  return (k + 0.5) / 101.0;
}

TEST(OutcomeBelief, ThePosteriorIsThePriorTimesTheJeffreysMeansNormalised) {
  const OutcomeModel model = Model();
  OutcomeBelief belief(model);
  belief.Observe(0, true);  // F true
  const double a = 20.5 * P(90), b = 40.5 * P(5), c = 40.5 * P(10);
  const std::vector<double> posterior = belief.Posterior();
  ASSERT_EQ(posterior.size(), 3u);
  EXPECT_NEAR(posterior[0], a / (a + b + c), 1e-12);
  EXPECT_NEAR(posterior[1], b / (a + b + c), 1e-12);
  EXPECT_NEAR(belief.LogLikelihood(), std::log((a + b + c) / 101.5), 1e-12);
  // B and C share a recovery: two classes
  EXPECT_THAT(RecoveryClasses(model), ElementsAre(0, 1, 1));
  EXPECT_NEAR(belief.ClassPosterior()[1], (b + c) / (a + b + c), 1e-12);
}

TEST(OutcomeBelief, WithoutReadingsTheEntriesGiveTheLikelihoodsAndThePriorIsUniform) {
  OutcomeModel model = Model();
  for (OutcomeTest& test : model.tests) test.readings.clear();
  model.frequencies.clear();
  const auto likelihoods = TrueLikelihoods(model, {.entry_error = 0.05});
  EXPECT_THAT(likelihoods[0], ElementsAre(0.95, 0.05, 0.05));  // F: 1 -1 -1
  EXPECT_THAT(likelihoods[1], ElementsAre(0.5, 0.95, 0.05));   // CHEAP: 0 1 -1
  EXPECT_THAT(OutcomePrior(model), ElementsAre(1.0 / 3, 1.0 / 3, 1.0 / 3));
}

TEST(OutcomeBelief, ATestThatCannotChangeTheRecoveryClassGivesNoInformation) {
  OutcomeModel model = Model();
  OutcomeBelief belief(model);
  belief.Observe(0, false);
  EXPECT_GT(belief.ExpectedGain(1), 0);
  // the same likelihood in every outcome: nothing to learn
  model.tests[1].readings = {{50, 100}, {50, 100}, {50, 100}};
  OutcomeBelief flat(model);
  EXPECT_NEAR(flat.ExpectedGain(1), 0, 1e-12);
}

TEST(BayesOutcomeAnalysis, StopsAfterTheFreeTestsWhenOneRecoveryIsLikelyEnough) {
  // F false: B or C (NULL-PLAN either way) at 0.97, above the level 0.95; B the more probable
  ScriptedReader reader({{"F", false}, {"CHEAP", true}, {"DEAR", true}});
  const OutcomeAnalysis analysis = AnalyseOutcomesBayes(Model(), reader, {"ROCK1"}, "FH");
  EXPECT_THAT(reader.asked, ElementsAre("F"));
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kIdentified);
  EXPECT_EQ(analysis.identified, "B");
  EXPECT_TRUE(analysis.recovery.empty());
  EXPECT_THAT(analysis.why, HasSubstr("posterior 0.499 (its recovery's 0.972)"));
}

TEST(BayesOutcomeAnalysis, BuysTheMostInformationPerUnitOfCostFirstAndTheRestOnlyIfNeeded) {
  // F true: A at 0.74. CHEAP (cost 1) before DEAR (cost 10); after CHEAP true A is 0.80, so
  // DEAR is bought too; then A at 0.947 with no test left: A, the most probable
  ScriptedReader reader({{"F", true}, {"CHEAP", true}, {"DEAR", false}});
  const OutcomeAnalysis analysis =
      AnalyseOutcomesBayes(Model("(ANOMALY-THRESHOLD -3.5)"), reader, {"ROCK1"}, "FH");
  EXPECT_THAT(reader.asked, ElementsAre("F", "CHEAP", "DEAR"));
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kIdentified);
  EXPECT_EQ(analysis.identified, "A");
  ASSERT_EQ(analysis.recovery.size(), 1u);
  EXPECT_EQ(analysis.recovery[0].name, "SEARCH-LEFT");
  EXPECT_THAT(analysis.recovery[0].args, ElementsAre("ROCK1"));
  EXPECT_THAT(analysis.why, HasSubstr("the most probable when no test was left"));
  EXPECT_NEAR(*analysis.log_likelihood, -3.0413, 1e-3);
  // each reading's posterior is kept: after F, A at 0.741
  ASSERT_EQ(analysis.tests_run.size(), 3u);
  EXPECT_NEAR(analysis.tests_run[0].posterior[0], 0.741, 1e-3);
  EXPECT_THAT(DescribeTests(analysis), HasSubstr("F true (A 0.74); CHEAP true (A 0.80)"));
}

TEST(BayesOutcomeAnalysis, ReadingsUnlikelyUnderEveryOutcomeAreAnAnomaly) {
  // the same readings, log-likelihood -3.04: below a threshold of -3
  ScriptedReader reader({{"F", true}, {"CHEAP", true}, {"DEAR", false}});
  const OutcomeAnalysis analysis =
      AnalyseOutcomesBayes(Model("(ANOMALY-THRESHOLD -3)"), reader, {"ROCK1"}, "FH");
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kAnomaly);
  EXPECT_THAT(analysis.why, HasSubstr("log-likelihood -3.04 is below the model's threshold -3.00"));
  EXPECT_TRUE(analysis.recovery.empty());
}

TEST(BayesOutcomeAnalysis, AReadingAgainstAnEntryWeighsInsteadOfEliminating) {
  // F true is against C's -1: the thesis's MOA eliminates C at once and asks nothing more;
  // here C keeps 0.17, and the two C-like readings that follow bring it to 0.46
  const OutcomeModel model = Model();
  ScriptedReader eliminating({{"F", true}, {"CHEAP", false}, {"DEAR", false}});
  EXPECT_EQ(AnalyseOutcomes(model, eliminating, {"ROCK1"}, "FH").identified, "A");
  EXPECT_THAT(eliminating.asked, ElementsAre("F"));
  ScriptedReader reader({{"F", true}, {"CHEAP", false}, {"DEAR", false}});
  const OutcomeAnalysis analysis = AnalyseOutcomesBayes(model, reader, {"ROCK1"}, "FH");
  EXPECT_NEAR(analysis.tests_run[0].posterior[2], 0.170, 1e-3);
  EXPECT_NEAR(analysis.posterior[2], 0.461, 1e-3);
  EXPECT_EQ(analysis.identified, "A");
}

TEST(BayesOutcomeAnalysis, ATestWithoutAReadingIsNotRepeatedAndTheNextOneIsBought) {
  ScriptedReader reader({{"F", true}, {"DEAR", false}});  // CHEAP gives no reading
  const OutcomeAnalysis analysis = AnalyseOutcomesBayes(Model(), reader, {"ROCK1"}, "FH");
  EXPECT_THAT(reader.asked, ElementsAre("F", "CHEAP", "DEAR"));
  // A at 0.69 after DEAR false: short of 0.95 with a reading missing, as the thesis's MOA
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kAmbiguous);
  EXPECT_THAT(analysis.why, HasSubstr("an information-gathering action gave no reading; the "
                                      "likeliest, A, has posterior"));
  ScriptedReader sure({{"F", false}});  // B or C at 0.97 without any acquiring
  EXPECT_EQ(AnalyseOutcomesBayes(Model(), sure, {"ROCK1"}, "FH").identified, "B");
}

TEST(BayesOutcomeAnalysis, RunsTheTestTheRecoveryNeedsWhenBothOutcomesShareIt) {
  // GRASP-SLIDE-OUT: both outcomes regrasp, so no test can change the recovery; but the thesis
  // runs PISV-BUMP-TEST for where the object is (5.2.3), and so must this MOA
  const std::string file = "core/knowledge/outcomes/grasp_slide_out.kb";
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(test::ReadData(file), file);
  ASSERT_TRUE(parsed.ok());
  const OutcomeModel& model = parsed.value->models.front();
  ScriptedReader reader({{"PISV-BUMP-TEST", false}});
  const OutcomeAnalysis analysis = AnalyseOutcomesBayes(model, reader, {"ROCK1"}, "FH");
  EXPECT_THAT(reader.asked, ElementsAre("PISV-BUMP-TEST"));
  EXPECT_EQ(analysis.identified, "SLIDE-OUT-NEGATIVE");
  ASSERT_FALSE(analysis.recovery.empty());
  EXPECT_EQ(analysis.recovery.front().name, "OPEN");
  // without its reading the regrasp has no place to go: ambiguous, as in the thesis's MOA
  ScriptedReader unread({});
  const OutcomeAnalysis blind = AnalyseOutcomesBayes(model, unread, {"ROCK1"}, "FH");
  EXPECT_EQ(blind.result, OutcomeAnalysis::Result::kAmbiguous);
  EXPECT_THAT(blind.why, HasSubstr("PISV-BUMP-TEST gave no reading, and the recovery of"));
}

}  // namespace
}  // namespace mend::recovery
