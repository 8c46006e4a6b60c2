// Tests for recovery/outcome_model_writer.h: every shipped outcome model, written and parsed
// again, is the same model; notes become comments where they belong.
#include "recovery/outcome_model_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "recovery/outcome_model_parser.h"
#include "tests/recovery/outcome_model_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::HasSubstr;

OutcomeModels ParseOrFail(const std::string& text, const std::string& file) {
  auto parsed = ParseOutcomeModels(text, file);
  EXPECT_TRUE(parsed.ok()) << text;
  return parsed.ok() ? *parsed.value : OutcomeModels{};
}

void ExpectSameModel(const OutcomeModel& a, const OutcomeModel& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.action, b.action);
  EXPECT_EQ(a.params, b.params);
  EXPECT_EQ(a.applies_to, b.applies_to);
  EXPECT_EQ(a.outcomes, b.outcomes);
  ASSERT_EQ(a.tests.size(), b.tests.size());
  for (std::size_t i = 0; i < a.tests.size(); ++i) {
    EXPECT_EQ(a.tests[i].name, b.tests[i].name);
    EXPECT_EQ(a.tests[i].kind, b.tests[i].kind) << a.tests[i].name;
    EXPECT_EQ(a.tests[i].cost, b.tests[i].cost) << a.tests[i].name;
    EXPECT_EQ(a.tests[i].entries, b.tests[i].entries) << a.tests[i].name;
    ASSERT_EQ(a.tests[i].readings.size(), b.tests[i].readings.size()) << a.tests[i].name;
    for (std::size_t o = 0; o < a.tests[i].readings.size(); ++o) {
      EXPECT_EQ(a.tests[i].readings[o].true_count, b.tests[i].readings[o].true_count);
      EXPECT_EQ(a.tests[i].readings[o].count, b.tests[i].readings[o].count);
    }
  }
  EXPECT_EQ(a.frequencies, b.frequencies);
  EXPECT_EQ(a.anomaly_threshold, b.anomaly_threshold);
  ASSERT_EQ(a.rules.size(), b.rules.size());
  for (std::size_t i = 0; i < a.rules.size(); ++i) {
    EXPECT_EQ(a.rules[i].test, b.rules[i].test);
    EXPECT_EQ(a.rules[i].if_any, b.rules[i].if_any);
  }
  ASSERT_EQ(a.recoveries.size(), b.recoveries.size());
  for (std::size_t i = 0; i < a.recoveries.size(); ++i) {
    EXPECT_EQ(a.recoveries[i].outcome, b.recoveries[i].outcome);
    ASSERT_EQ(a.recoveries[i].steps.size(), b.recoveries[i].steps.size());
    for (std::size_t s = 0; s < a.recoveries[i].steps.size(); ++s) {
      EXPECT_EQ(a.recoveries[i].steps[s].name, b.recoveries[i].steps[s].name);
      EXPECT_EQ(a.recoveries[i].steps[s].args, b.recoveries[i].steps[s].args);
    }
  }
}

TEST(OutcomeModelWriterTest, EveryShippedModelReadsBackAsItself) {
  const std::vector<std::string> files = DefaultOutcomeModelFiles(MEND_TEST_DATA_DIR);
  ASSERT_GE(files.size(), 2u);
  for (const std::string& file : files) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    for (const OutcomeModel& model : ParseOrFail(text.str(), file).models) {
      const std::string written = OutcomeModelText(model);
      const OutcomeModels back = ParseOrFail(written, "written.kb");
      ASSERT_EQ(back.models.size(), 1u) << written;
      ExpectSameModel(model, back.models[0]);
    }
  }
}

TEST(OutcomeModelWriterTest, NotesAreCommentsBeforeTheModelAndAboveTheirRows) {
  const std::string text =
      "(OUTCOME-MODEL M (ACTION GRASP (rock)) (OUTCOMES A B) (FEEDBACK T1 1 -1) "
      "(ACQUIRE T2 2.5 0 1) (ACQUIRE T3 10 1 0) (ACQUIRE-WHEN T2 A) (RECOVERY A NULL-PLAN) "
      "(RECOVERY B OPEN APPROACH (rock)))";
  const OutcomeModel model = ParseOrFail(text, "m.kb").models.at(0);
  OutcomeModelNotes notes;
  notes.header = {"made by a test", ""};
  notes.test_comments = {{}, {"T2: 3 of 4 true"}};
  EXPECT_EQ(OutcomeModelText(model, notes),
            "; made by a test\n"
            ";\n"
            "(OUTCOME-MODEL M\n"
            "  (ACTION GRASP (rock))\n"
            "  (OUTCOMES A B)\n"
            "  (FEEDBACK T1 1 -1)\n"
            "  ; T2: 3 of 4 true\n"
            "  (ACQUIRE T2 2.5 0 1)\n"
            "  (ACQUIRE T3 10 1 0)\n"
            "  (ACQUIRE-WHEN T2 A)\n"
            "  (RECOVERY A NULL-PLAN)\n"
            "  (RECOVERY B OPEN APPROACH (rock)))\n");
}

TEST(OutcomeModelWriterTest, ALearnedModelsCountsAndThresholdReadBackExactly) {
  OutcomeModel model = ParseOrFail(test::Edited(0, ""), "m.kb").models.front();
  model.tests[0].readings = {{9, 10}, {0, 12}, {3, 7}};
  model.frequencies = {10, 12, 7};
  model.anomaly_threshold = -4.099857119188542;
  OutcomeModelNotes notes;
  notes.anomaly_threshold = {"calibrated"};
  const std::string text = OutcomeModelText(model, notes);
  EXPECT_NE(text.find("  (FEEDBACK F 1 -1 0)\n  (READINGS F 9/10 0/12 3/7)\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("  (FREQUENCIES 10 12 7)\n  ; calibrated\n"
                      "  (ANOMALY-THRESHOLD -4.099857119188542))"),
            std::string::npos)
      << text;
  ExpectSameModel(ParseOrFail(text, "learned.kb").models.front(), model);
}

}  // namespace
}  // namespace mend::recovery
