// Tests for tools/campaign/learning/outcome_learning.h on hand-made discovery tables of the
// shipped MOVE-HAND-TO-GRASP model: the entry rule on the credible interval, pooling over
// training runs, the diff, and a written model that parses back to the learned entries.
#include "tools/campaign/learning/outcome_learning.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "recovery/outcome_model_parser.h"

namespace mend::campaign {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;

const recovery::OutcomeModel& Shipped() {
  static const recovery::OutcomeModel* model = [] {
    const std::string path =
        std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/outcomes/move_hand_to_grasp.kb";
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    auto parsed = recovery::ParseOutcomeModels(text.str(), path);
    EXPECT_TRUE(parsed.ok());
    return new recovery::OutcomeModel(parsed.value->models.at(0));
  }();
  return *model;
}

// Tables of `model`'s shape in which every test read as its shipped entry says, `n` readings
// per cell (a 0 entry: half true), and `n` failures labelled with each outcome.
DiscoveryTables AsShipped(const recovery::OutcomeModel& model, int n) {
  DiscoveryTables tables;
  tables.outcomes = model.outcomes;
  for (const recovery::OutcomeTest& test : model.tests) {
    tables.tests.push_back(test.name);
    std::vector<EmpiricalCell> row;
    for (const int entry : test.entries)
      row.push_back({entry == 1 ? n : entry == 0 ? n / 2 : 0, n});
    tables.empirical.push_back(row);
  }
  for (const std::string& outcome : model.outcomes) tables.frequencies[outcome] = n;
  tables.all_cases = n * static_cast<int>(model.outcomes.size());
  return tables;
}

TEST(LearnedEntryTest, TheRuleIsOnTheCredibleIntervalNotThePointEstimate) {
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(99, 103)), 1);  // 0.961: the interval from 0.910
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(37, 37)), 1);   // from 0.935
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(20, 20)), 0);   // all true, but from 0.883 only
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(31, 37)), 0);   // 0.838
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(0, 40)), -1);   // up to 0.060
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(2, 72)), -1);   // up to 0.086
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(3, 72)), 0);    // up to 0.107
  EXPECT_EQ(LearnedEntry(JeffreysPosterior(0, 0)), 0);     // no reading: either
}

TEST(OutcomeLearningTest, ReadingsAsTheModelSaysGiveItsEntriesBackAndNoDiff) {
  const LearnedModel learned = LearnOutcomeModel(Shipped(), {AsShipped(Shipped(), 60)});
  for (std::size_t t = 0; t < Shipped().tests.size(); ++t) {
    EXPECT_EQ(learned.model.tests[t].entries, Shipped().tests[t].entries)
        << Shipped().tests[t].name;
  }
  EXPECT_TRUE(LearnedDiff(learned).empty());
  EXPECT_EQ(learned.failures, 360);
}

TEST(OutcomeLearningTest, RunsArePooledCellByCell) {
  const recovery::OutcomeModel& model = Shipped();
  const int test = model.TestIndex("LEFT-BUMP-TEST");
  const int left = model.OutcomeIndex("LEFT-TOUCH");
  ASSERT_GE(test, 0);
  ASSERT_GE(left, 0);
  // 31 of 37 on one seed and 20 of 20 on another: 51 of 57 pooled, 0.895, the interval from
  // 0.80: 0, where the shipped entry is 1
  DiscoveryTables a = AsShipped(model, 37), b = AsShipped(model, 20);
  a.empirical[test][left] = {31, 37};
  const LearnedModel learned = LearnOutcomeModel(model, {a, b});
  const LearnedCell& cell = learned.cells[test][left];
  EXPECT_EQ(cell.posterior.true_count, 51);
  EXPECT_EQ(cell.posterior.n, 57);
  EXPECT_EQ(cell.shipped, 1);
  EXPECT_EQ(cell.entry, 0);
  EXPECT_EQ(learned.outcome_counts[left], 57);
  EXPECT_THAT(LearnedDiff(learned),
              Contains(HasSubstr("LEFT-BUMP-TEST on LEFT-TOUCH: 1 -> 0 (51 of 57 true, 95% "
                                 "credible [0.")));
  EXPECT_EQ(LearnedDiff(learned).size(), 1u);
}

TEST(OutcomeLearningTest, TheWrittenModelParsesBackToTheLearnedEntriesWithItsCounts) {
  const recovery::OutcomeModel& model = Shipped();
  DiscoveryTables tables = AsShipped(model, 40);
  const int test = model.TestIndex("TOUCH-TEST"), outside = model.OutcomeIndex("OUTSIDE-GRASP");
  tables.empirical[test][outside] = {7, 72};  // TOUCH-TEST on OUTSIDE-GRASP: -1 -> 0
  const LearnedModel learned = LearnOutcomeModel(model, {tables});
  const std::string text = LearnedModelText(learned, {"learned for a test"});
  EXPECT_THAT(text, HasSubstr("; learned for a test\n(OUTCOME-MODEL MHTG-OUTCOMES"));
  EXPECT_THAT(text, HasSubstr("OUTSIDE-GRASP 7 of 72 true, 95% credible [0."));
  auto parsed = recovery::ParseOutcomeModels(text, "learned.kb");
  ASSERT_TRUE(parsed.ok()) << text;
  const recovery::OutcomeModel& back = parsed.value->models.at(0);
  for (std::size_t t = 0; t < model.tests.size(); ++t) {
    EXPECT_EQ(back.tests[t].entries, learned.model.tests[t].entries) << model.tests[t].name;
    EXPECT_EQ(back.tests[t].cost, model.tests[t].cost) << model.tests[t].name;
  }
  EXPECT_EQ(back.tests[test].entries[outside], 0);
  EXPECT_EQ(back.rules.size(), model.rules.size());
  EXPECT_EQ(back.recoveries.size(), model.recoveries.size());
}

TEST(OutcomeLearningTest, TablesOfAnotherModelAreRefused) {
  DiscoveryTables tables = AsShipped(Shipped(), 10);
  tables.tests.pop_back();
  EXPECT_THAT([&] { LearnOutcomeModel(Shipped(), {tables}); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("another model")));
}

}  // namespace
}  // namespace mend::campaign
