// Tests for recovery/outcome_model_parser.cc and recovery/outcome_model.cc: the shipped outcome
// models, their matrix, and malformed input (every error, with its line and column).
#include "recovery/outcome_model_parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/recovery/outcome_model_test_support.h"

namespace mend::recovery {
namespace {

using test::Edited;
using test::Messages;
using test::ReadData;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

std::vector<std::string> Errors(const std::string& text) {
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(text, "m.kb");
  EXPECT_EQ(parsed.ok(), parsed.diagnostics.empty());
  return Messages(parsed.diagnostics);
}

//---------------------------------------------------------------------------------------------
// The shipped models

TEST(OutcomeModelParserTest, ParsesTheShippedMoveHandToGraspModel) {
  const std::string file = "move_hand_to_grasp.kb";
  core::Parsed<OutcomeModels> parsed =
      ParseOutcomeModels(ReadData("core/knowledge/outcomes/" + file), file);
  ASSERT_TRUE(parsed.ok()) << Messages(parsed.diagnostics).front();
  ASSERT_EQ(parsed.value->models.size(), 1u);
  const OutcomeModel& m = parsed.value->models.front();
  EXPECT_EQ(m.name, "MHTG-OUTCOMES");
  EXPECT_EQ(m.where.line, 16);
  EXPECT_EQ(m.action, "MOVE-HAND-TO-GRASP");
  EXPECT_EQ(m.params, (std::vector<std::string>{"rock"}));
  EXPECT_THAT(m.applies_to, IsEmpty());
  EXPECT_EQ(m.outcomes, (std::vector<std::string>{"LEFT-TOUCH", "RIGHT-TOUCH", "DOUBLE-TOUCH",
                                                  "PALM-TOUCH", "IN-GRASP", "OUTSIDE-GRASP"}));
  std::vector<std::string> feedback, acquire;
  for (const OutcomeTest& t : m.tests) {
    (t.kind == OutcomeTest::Kind::kFeedback ? feedback : acquire).push_back(t.name);
  }
  EXPECT_EQ(feedback,
            (std::vector<std::string>{"HAND-ON-OBJECT", "PALM-ON-OBJECT", "HAND-ON-GROUND",
                                      "LEFT-TOUCH-SENSOR", "RIGHT-TOUCH-SENSOR"}));
  EXPECT_EQ(acquire, (std::vector<std::string>{"TOUCH-TEST", "VISION", "CENTRE-BUMP-TEST",
                                               "LEFT-BUMP-TEST", "RIGHT-BUMP-TEST"}));
  const OutcomeTest& hand = m.tests[m.TestIndex("HAND-ON-OBJECT")];
  EXPECT_EQ(hand.entries, (std::vector<int>{1, 1, 1, -1, -1, -1}));
  EXPECT_EQ(hand.cost, 0);
  EXPECT_EQ(hand.where.line, 26);
  EXPECT_EQ(hand.where.column, 13);
  const OutcomeTest& bump = m.tests[m.TestIndex("LEFT-BUMP-TEST")];
  EXPECT_EQ(bump.kind, OutcomeTest::Kind::kAcquire);
  EXPECT_EQ(bump.entries, (std::vector<int>{1, -1, 0, 0, 0, 0}));
  EXPECT_EQ(bump.cost, 3);
  EXPECT_EQ(m.tests[m.TestIndex("VISION")].cost, 10);
  ASSERT_EQ(m.rules.size(), 5u);
  EXPECT_EQ(m.rules[0].test, "TOUCH-TEST");
  EXPECT_EQ(m.rules[0].if_any, (std::vector<std::string>{"IN-GRASP", "PALM-TOUCH"}));
  EXPECT_EQ(m.rules[1].test, "VISION");
  EXPECT_EQ(m.rules[1].if_any, (std::vector<std::string>{"OUTSIDE-GRASP"}));
  EXPECT_EQ(m.rules[2].test, "CENTRE-BUMP-TEST");
  EXPECT_EQ(m.rules[2].if_any, (std::vector<std::string>{"DOUBLE-TOUCH"}));
  EXPECT_EQ(m.rules[3].test, "LEFT-BUMP-TEST");
  EXPECT_EQ(m.rules[4].test, "RIGHT-BUMP-TEST");
  EXPECT_EQ(m.rules[4].if_any, (std::vector<std::string>{"LEFT-TOUCH", "RIGHT-TOUCH"}));
  ASSERT_EQ(m.recoveries.size(), 6u);
  const OutcomeRecovery* left = m.RecoveryOf("LEFT-TOUCH");
  ASSERT_NE(left, nullptr);
  ASSERT_EQ(left->steps.size(), 1u);
  EXPECT_EQ(left->steps[0].name, "SEARCH-LEFT");
  EXPECT_EQ(left->steps[0].args, (std::vector<std::string>{"rock", "FAILURE-HAND"}));
  EXPECT_EQ(left->steps[0].location.line, 50);
  ASSERT_NE(m.RecoveryOf("PALM-TOUCH"), nullptr);
  EXPECT_THAT(m.RecoveryOf("PALM-TOUCH")->steps, IsEmpty());
  const OutcomeRecovery* outside = m.RecoveryOf("OUTSIDE-GRASP");
  ASSERT_NE(outside, nullptr);
  ASSERT_EQ(outside->steps.size(), 2u);
  EXPECT_EQ(outside->steps[0].name, "LOC-ACC");
  EXPECT_EQ(outside->steps[1].name, "MOVE-HAND-TO-GRASP");
  EXPECT_EQ(outside->steps[1].args, (std::vector<std::string>{"rock"}));
  EXPECT_EQ(m.OutcomeIndex("IN-GRASP"), 4);
  EXPECT_EQ(m.OutcomeIndex("NOWHERE"), -1);
  EXPECT_EQ(m.TestIndex("NO-SUCH-TEST"), -1);
  EXPECT_EQ(m.RecoveryOf("NOWHERE"), nullptr);
}

TEST(OutcomeModelParserTest, ParsesTheShippedGraspSlideOutModelWithAppliesTo) {
  core::Parsed<OutcomeModels> parsed =
      ParseOutcomeModels(ReadData("core/knowledge/outcomes/grasp_slide_out.kb"), "g.kb");
  ASSERT_TRUE(parsed.ok()) << Messages(parsed.diagnostics).front();
  ASSERT_EQ(parsed.value->models.size(), 1u);
  const OutcomeModel& m = parsed.value->models.front();
  EXPECT_EQ(m.name, "GRASP-SLIDE-OUT");
  EXPECT_EQ(m.action, "GRASP");
  EXPECT_EQ(m.applies_to,
            (std::vector<std::string>{"SLIDE-OUT", "WITHIN-GRASP", "LOCATION", "INACCURACY"}));
  EXPECT_EQ(m.outcomes, (std::vector<std::string>{"SLIDE-OUT-POSITIVE", "SLIDE-OUT-NEGATIVE"}));
  ASSERT_EQ(m.tests.size(), 1u);
  EXPECT_EQ(m.tests[0].entries, (std::vector<int>{1, -1}));
  EXPECT_EQ(m.tests[0].cost, 3);
  ASSERT_NE(m.RecoveryOf("SLIDE-OUT-NEGATIVE"), nullptr);
  EXPECT_EQ(m.RecoveryOf("SLIDE-OUT-NEGATIVE")->steps.size(), 3u);
  EXPECT_THAT(m.RecoveryOf("SLIDE-OUT-NEGATIVE")->steps[0].args, IsEmpty());
}

TEST(OutcomeModelParserTest, MatrixOfTheShippedModelHasEveryTestAndTheFileEntries) {
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(
      ReadData("core/knowledge/outcomes/move_hand_to_grasp.kb"), "move_hand_to_grasp.kb");
  ASSERT_TRUE(parsed.ok());
  const TestMatrix matrix = parsed.value->models.front().Matrix();
  EXPECT_EQ(matrix.NumOutcomes(), 6);
  ASSERT_EQ(matrix.NumTests(), 10);
  EXPECT_EQ(matrix.tests[0], "HAND-ON-OBJECT");
  EXPECT_EQ(matrix.tests[9], "RIGHT-BUMP-TEST");
  EXPECT_EQ(matrix.entries[0], (std::vector<int>{1, 1, 1, -1, -1, -1}));
  EXPECT_EQ(matrix.entries[3], (std::vector<int>{0, -1, 0, 0, 0, -1}));
  EXPECT_EQ(matrix.entries[5], (std::vector<int>{0, 0, 0, 1, 1, -1}));
  EXPECT_EQ(matrix.entries[7], (std::vector<int>{-1, -1, 1, 0, 0, 0}));  // CENTRE-BUMP-TEST
  EXPECT_EQ(matrix.entries[8], (std::vector<int>{1, -1, 0, 0, 0, 0}));   // LEFT-BUMP-TEST
  EXPECT_EQ(matrix.costs,
            (std::vector<double>{kFeedbackMatrixCost, kFeedbackMatrixCost, kFeedbackMatrixCost,
                                 kFeedbackMatrixCost, kFeedbackMatrixCost, 2, 10, 3, 3, 3}));
  EXPECT_TRUE(matrix.has_costs);
  EXPECT_EQ(matrix.priors, (std::vector<double>(6, 1.0)));
  EXPECT_FALSE(matrix.has_priors);
}

TEST(OutcomeModelParserTest, CsvMatrixIsTheFeedbackPartOfTheShippedModel) {
  const std::string csv_file = "core/knowledge/outcomes/mhtg_tests.csv";
  TestMatrixLoad csv = ParseTestMatrix(ReadData(csv_file), csv_file);
  ASSERT_TRUE(csv.matrix.has_value()) << csv.error;
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(
      ReadData("core/knowledge/outcomes/move_hand_to_grasp.kb"), "move_hand_to_grasp.kb");
  ASSERT_TRUE(parsed.ok());
  const OutcomeModel& m = *parsed.value->FindByName("MHTG-OUTCOMES");
  std::vector<std::string> names;
  std::vector<std::vector<int>> entries;
  for (const OutcomeTest& t : m.tests) {
    if (t.kind != OutcomeTest::Kind::kFeedback) continue;
    names.push_back(t.name);
    entries.push_back(t.entries);
  }
  EXPECT_EQ(csv.matrix->outcomes, m.outcomes);
  EXPECT_EQ(csv.matrix->tests, names);
  EXPECT_EQ(csv.matrix->entries, entries);
}

TEST(OutcomeModelParserTest, FindPrefersTheModelForTheReasonThenTheGeneralOne) {
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(
      "(OUTCOME-MODEL GENERAL (ACTION GRASP (rock)) (OUTCOMES A) (RECOVERY A NULL-PLAN))\n"
      "(OUTCOME-MODEL SLID (ACTION GRASP (rock)) (APPLIES-TO SLIDE-OUT) (OUTCOMES A)\n"
      "  (RECOVERY A NULL-PLAN))\n",
      "f.kb");
  ASSERT_TRUE(parsed.ok()) << Messages(parsed.diagnostics).front();
  const OutcomeModels& models = *parsed.value;
  EXPECT_EQ(models.Find("GRASP", "SLIDE-OUT"), models.FindByName("SLID"));
  EXPECT_EQ(models.Find("GRASP", "LOCATION"), models.FindByName("GENERAL"));
  EXPECT_EQ(models.Find("GRASP"), models.FindByName("GENERAL"));
  EXPECT_EQ(models.Find("LIFT"), nullptr);
  EXPECT_EQ(models.FindByName("NONE"), nullptr);
}

//---------------------------------------------------------------------------------------------
// Malformed input: every error, with its line and column

TEST(OutcomeModelParserTest, TheValidBaseParses) {
  EXPECT_THAT(Errors(Edited(0, "")), IsEmpty());
}

TEST(OutcomeModelParserTest, TooFewEntriesAreReportedAtTheTest) {
  EXPECT_THAT(Errors(Edited(4, "  (FEEDBACK F 1 -1)")),
              ElementsAre("m.kb:4:13: error: expected 3 entries (one per outcome), found 2"));
}

TEST(OutcomeModelParserTest, TooManyEntriesAreReportedAtTheFirstExtra) {
  EXPECT_THAT(Errors(Edited(4, "  (FEEDBACK F 1 -1 0 1)")),
              ElementsAre("m.kb:4:22: error: expected 3 entries (one per outcome), found 4"));
}

TEST(OutcomeModelParserTest, EntryMustBeOneMinusOneOrZero) {
  EXPECT_THAT(Errors(Edited(4, "  (FEEDBACK F 1 2 0)")),
              ElementsAre("m.kb:4:17: error: expected an entry 1, -1 or 0, found '2'"));
}

TEST(OutcomeModelParserTest, CostMustBePositive) {
  EXPECT_THAT(Errors(Edited(5, "  (ACQUIRE T 0 0 1 -1)")),
              ElementsAre("m.kb:5:14: error: expected a cost (a positive number), found '0'"));
  EXPECT_THAT(Errors(Edited(5, "  (ACQUIRE T 2s 0 1 -1)")),
              ElementsAre("m.kb:5:14: error: expected a cost (a positive number), found '2s'"));
}

TEST(OutcomeModelParserTest, EveryErrorOfTheFileIsReportedInOrder) {
  std::string text = Edited(4, "  (FEEDBACK F 1 2 0)");
  text.replace(text.find("(ACQUIRE T 2"), 12, "(ACQUIRE T x");
  EXPECT_THAT(Errors(text),
              ElementsAre("m.kb:4:17: error: expected an entry 1, -1 or 0, found '2'",
                          "m.kb:5:14: error: expected a cost (a positive number), found 'x'"));
}

TEST(OutcomeModelParserTest, UnknownClauseSuggestsTheNearest) {
  EXPECT_THAT(Errors(Edited(6, "  (ACQUIRE-WHN T LEFT RIGHT)")),
              ElementsAre("m.kb:6:4: error: unknown clause 'ACQUIRE-WHN'; did you mean "
                          "'ACQUIRE-WHEN'?"));
}

TEST(OutcomeModelParserTest, UnknownOutcomeInAcquireWhen) {
  EXPECT_THAT(Errors(Edited(6, "  (ACQUIRE-WHEN T LEFT RIHGT)")),
              ElementsAre("m.kb:6:24: error: 'RIHGT' is not an outcome of M; did you mean "
                          "'RIGHT'?"));
}

TEST(OutcomeModelParserTest, AcquireWhenNamesAnAcquireTest) {
  EXPECT_THAT(Errors(Edited(6, "  (ACQUIRE-WHEN F LEFT)")),
              ElementsAre("m.kb:6:17: error: 'F' is a FEEDBACK test: ACQUIRE-WHEN names an "
                          "ACQUIRE test (feedback is read without acting)"));
  EXPECT_THAT(Errors(Edited(6, "  (ACQUIRE-WHEN TT LEFT)")),
              ElementsAre("m.kb:6:17: error: 'TT' is not an ACQUIRE test of M; did you mean "
                          "'T'?"));
  EXPECT_THAT(Errors(Edited(6, "  (ACQUIRE-WHEN T)")),
              ElementsAre("m.kb:6:4: error: ACQUIRE-WHEN needs an ACQUIRE test and at least one "
                          "outcome"));
}

TEST(OutcomeModelParserTest, EveryOutcomeNeedsARecovery) {
  EXPECT_THAT(Errors(Edited(9, "  )")),
              ElementsAre("m.kb:3:24: error: outcome 'MISS' has no RECOVERY (write (RECOVERY "
                          "MISS NULL-PLAN) for none)"));
}

TEST(OutcomeModelParserTest, DuplicateRecoveryOfAnOutcome) {
  EXPECT_THAT(Errors(Edited(8, "  (RECOVERY LEFT NULL-PLAN)")),
              ElementsAre("m.kb:3:18: error: outcome 'RIGHT' has no RECOVERY (write (RECOVERY "
                          "RIGHT NULL-PLAN) for none)",
                          "m.kb:8:13: error: RECOVERY of LEFT is given twice; first at line 7:13"));
}

TEST(OutcomeModelParserTest, DuplicateTest) {
  EXPECT_THAT(
      Errors(Edited(5, "  (ACQUIRE T 2 0 1 -1)\n  (FEEDBACK T 1 1 1)")),
      ElementsAre("m.kb:6:13: error: test 'T' is defined twice; first defined at line 5:12"));
}

TEST(OutcomeModelParserTest, DuplicateOutcome) {
  EXPECT_THAT(Errors(Edited(3, "  (OUTCOMES LEFT RIGHT MISS LEFT)")),
              ElementsAre("m.kb:3:29: error: outcome 'LEFT' is listed twice"));
}

TEST(OutcomeModelParserTest, StepArgumentMustBeAParameterOrFailureHand) {
  EXPECT_THAT(Errors(Edited(7, "  (RECOVERY LEFT STEP (rok))")),
              ElementsAre("m.kb:7:24: error: argument 'rok' of STEP is neither a parameter of "
                          "MOVE (rock) nor FAILURE-HAND; did you mean 'rock'?"));
}

TEST(OutcomeModelParserTest, NullPlanStandsAlone) {
  EXPECT_THAT(Errors(Edited(8, "  (RECOVERY RIGHT NULL-PLAN OPEN)")),
              ElementsAre("m.kb:8:19: error: NULL-PLAN stands alone: it means no steps"));
  EXPECT_THAT(Errors(Edited(8, "  (RECOVERY RIGHT)")),
              ElementsAre("m.kb:8:3: error: RECOVERY of RIGHT needs steps, or NULL-PLAN for none"));
}

TEST(OutcomeModelParserTest, MissingActionOrOutcomes) {
  EXPECT_THAT(Errors(Edited(2, "  ; no action")),
              ElementsAre("m.kb:1:16: error: outcome model 'M' has no ACTION"));
  EXPECT_THAT(Errors(Edited(3, "  ; no outcomes")),
              ElementsAre("m.kb:1:16: error: outcome model 'M' has no OUTCOMES"));
  EXPECT_THAT(Errors(Edited(2, "  (ACTION MOVE (rock))\n  (ACTION MOVE (rock))")),
              ElementsAre("m.kb:3:3: error: ACTION is given twice; first at line 2:3"));
}

TEST(OutcomeModelParserTest, MalformedAction) {
  EXPECT_THAT(Errors(Edited(2, "  (ACTION MOVE rock)")),
              ElementsAre("m.kb:2:16: error: expected a parenthesised parameter list such as "
                          "(rock), found 'rock'"));
  EXPECT_THAT(Errors(Edited(2, "  (ACTION MOVE (rock) (frame))")),
              ElementsAre("m.kb:2:4: error: ACTION takes an action name and a parameter list, "
                          "e.g. (ACTION MOVE-HAND-TO-GRASP (rock)); got 3 element(s)"));
}

TEST(OutcomeModelParserTest, TopLevelFormsAreOutcomeModels) {
  EXPECT_THAT(Errors("(OUTCOME-MODLE M)\n"),
              ElementsAre("m.kb:1:2: error: a top-level form is (OUTCOME-MODEL NAME clause...), "
                          "not 'OUTCOME-MODLE'; did you mean 'OUTCOME-MODEL'?"));
  EXPECT_THAT(Errors("(OUTCOME-MODEL m)\n"),
              ElementsAre("m.kb:1:16: error: expected a model name (an upper-case name), found "
                          "'m'"));
}

TEST(OutcomeModelParserTest, DuplicateModelInOneFile) {
  const std::string model = Edited(0, "");
  EXPECT_THAT(Errors(model + model),
              ElementsAre("m.kb:10:16: error: outcome model 'M' is defined twice; first defined "
                          "at line 1:16"));
}

//---------------------------------------------------------------------------------------------
// Hostile input (oversized, deeply nested, malformed)

TEST(OutcomeModelParserTest, DeepNestingIsADiagnosticNotAStackOverflow) {
  // was SIGSEGV in `mend check` and `mend tests-min`
  const std::vector<std::string> errors =
      Errors("(OUTCOME-MODEL M (ACTION A ()) " + std::string(50000, '('));
  EXPECT_THAT(errors, ::testing::Contains(
                          "m.kb:1:1: error: unbalanced parentheses: this '(' is never closed"));
  EXPECT_THAT(errors, ::testing::Contains("m.kb:1:95: error: lists nest more than 64 deep here; "
                                          "the form is left out"));
}

TEST(OutcomeModelParserTest, CostMustBeAFiniteNumber) {
  for (const char* cost : {"nan", "inf", "1e999", "-nan"}) {
    EXPECT_THAT(Errors(Edited(5, std::string("  (ACQUIRE T ") + cost + " 0 1 -1)")),
                ElementsAre("m.kb:5:14: error: expected a cost (a positive number), found '" +
                            std::string(cost) + "'"))
        << cost;
  }
}

TEST(OutcomeModelParserTest, HugeEntriesAreErrorsNotExceptions) {
  EXPECT_THAT(Errors(Edited(4, "  (FEEDBACK F 99999999999999999999 -1 0)")),
              ElementsAre("m.kb:4:15: error: expected an entry 1, -1 or 0, found "
                          "'99999999999999999999'"));
}

TEST(OutcomeModelParserTest, CrOnlyAndByteOrderMarkParse) {
  std::string cr = Edited(0, "");
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  EXPECT_THAT(Errors(cr), IsEmpty());
  EXPECT_THAT(Errors("\xef\xbb\xbf" + Edited(0, "")), IsEmpty());
  EXPECT_THAT(Errors("\xef\xbb\xbf" + Edited(4, "  (FEEDBACK F 1 -1 2)")),
              ElementsAre("m.kb:4:20: error: expected an entry 1, -1 or 0, found '2'"));
}

TEST(OutcomeModelParserTest, ControlBytesAreEscaped) {
  EXPECT_THAT(Errors("(OUTCOME-MODEL M (\x1b[31m X))"),
              ::testing::Contains(R"(m.kb:1:19: error: unknown clause '\x1b[31m')"));
}

}  // namespace
}  // namespace mend::recovery
