// Tests for core/plan/plan_parser.cc (and, for references to actions, plan_validator.cc).
#include "core/plan/plan_parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ostream>

#include "core/kb/kb_parser.h"
#include "core/plan/plan_validator.h"
#include "core/text_file.h"

namespace mend::core {
namespace {

using ::testing::ElementsAre;

KnowledgeBase SmallKb() {
  return *ParseKnowledgeBase(
              "(ACTION-TYPE OPEN () EFFECTOR)\n(ACTION-TYPE GRASP (rock) EFFECTOR)\n"
              "(ACTION-TYPE LOCATE (rock) SENSOR)\n",
              "t.kb")
              .value;
}

// Syntax diagnostics, or, when the file parses, those of validation against SmallKb().
std::vector<Diagnostic> Diagnose(const std::string& text) {
  Parsed<PlanLibrary> parsed = ParsePlans(text, "t.plan");
  if (!parsed.ok()) return parsed.diagnostics;
  return ValidatePlans(*parsed.value, SmallKb());
}

TEST(PlanParserTest, ThesisNotationLoads) {
  const Parsed<PlanLibrary> parsed = ParsePlans(
      "# PICKUP of thesis 2.6\nPICKUP = (rock)\nBEGIN\n  LOCATE(rock);\n  OPEN;\n  "
      "GRASP(rock)\nEND\n"
      "TWICE = (a, b) BEGIN PICKUP(a); PICKUP(b); END\nOPENING = BEGIN OPEN END\n",
      "t.plan");
  ASSERT_TRUE(parsed.ok()) << FormatDiagnostic(parsed.diagnostics.at(0));
  EXPECT_THAT(parsed.value->Names(), ElementsAre("OPENING", "PICKUP", "TWICE"));
  const PlanDefinition& pickup = *parsed.value->Find("PICKUP");
  EXPECT_THAT(pickup.params, ElementsAre("rock"));
  ASSERT_EQ(pickup.steps.size(), 3u);
  EXPECT_EQ(pickup.steps[0].name, "LOCATE");
  EXPECT_THAT(pickup.steps[0].args, ElementsAre("rock"));
  EXPECT_TRUE(pickup.steps[1].args.empty());
  EXPECT_EQ(pickup.location.line, 2);
  EXPECT_EQ(pickup.steps[2].location.line, 6);
  EXPECT_EQ(pickup.steps[2].location.column, 3);
  EXPECT_THAT(parsed.value->Find("TWICE")->params, ElementsAre("a", "b"));
  EXPECT_TRUE(parsed.value->Find("OPENING")->params.empty());
  EXPECT_TRUE(ValidatePlans(*parsed.value, SmallKb()).empty());
}

TEST(PlanParserTest, AConstantArgumentIsKept) {
  const Parsed<PlanLibrary> parsed = ParsePlans("P = BEGIN GRASP(ROCK2) END", "t.plan");
  ASSERT_TRUE(parsed.ok());
  EXPECT_THAT(parsed.value->Find("P")->steps[0].args, ElementsAre("ROCK2"));
}

struct MalformedPlan {
  const char* name;
  std::string text;
  std::string first_diagnostic;
};

// gtest prints a case by its name (not as raw bytes, which hold pointers and change per run).
void PrintTo(const MalformedPlan& c, std::ostream* os) {
  *os << c.name;
}

class MalformedPlanTest : public ::testing::TestWithParam<MalformedPlan> {};

TEST_P(MalformedPlanTest, ReportsTheMessageAtItsLineAndColumn) {
  const std::vector<Diagnostic> diagnostics = Diagnose(GetParam().text);
  ASSERT_FALSE(diagnostics.empty());
  EXPECT_EQ(FormatDiagnostic(diagnostics[0]), GetParam().first_diagnostic);
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, MalformedPlanTest,
    ::testing::Values(
        MalformedPlan{"MissingSemicolon", "P = (rock)\nBEGIN\n  OPEN\n  GRASP(rock)\nEND\n",
                      "t.plan:4:3: error: expected ';' or END after step OPEN, found 'GRASP'"},
        MalformedPlan{"MissingEnd", "P = (rock) BEGIN OPEN; GRASP(rock)\n",
                      "t.plan:1:12: error: plan 'P': BEGIN has no matching END"},
        MalformedPlan{"UnbalancedParenthesis", "P = (rock) BEGIN GRASP(rock; OPEN END",
                      "t.plan:1:28: error: unbalanced parentheses: expected ')' to close the '(' "
                      "at line 1:23, found ';'"},
        MalformedPlan{"UndeclaredParameter", "P = (rock) BEGIN GRASP(rok) END",
                      "t.plan:1:24: error: parameter 'rok' is not declared by plan P; did you "
                      "mean 'rock'?"},
        MalformedPlan{"UnknownStep", "P = (rock) BEGIN GRAPS(rock) END",
                      "t.plan:1:18: error: 'GRAPS' is neither an action nor a plan; did you mean "
                      "'GRASP'?"},
        MalformedPlan{"WrongArity", "P = (rock) BEGIN OPEN; GRASP(rock, rock) END",
                      "t.plan:1:24: error: action GRASP takes 1 argument (rock), got 2"},
        MalformedPlan{"PlanDefinedTwice", "P = (r) BEGIN OPEN END\nP = (r) BEGIN OPEN END\n",
                      "t.plan:2:1: error: plan 'P' is defined twice; first defined at line 1:1"},
        MalformedPlan{"PlanCallsItself", "P = (r) BEGIN Q(r) END\nQ = (r) BEGIN OPEN; P(r) END\n",
                      "t.plan:1:1: error: plan 'P' calls itself: P -> Q -> P"},
        MalformedPlan{"MisspeltBegin", "P = (r) BEGN OPEN END",
                      "t.plan:1:9: error: expected BEGIN in plan P, found 'BEGN'; did you mean "
                      "'BEGIN'?"},
        MalformedPlan{"LowerCasePlanName", "pickup = (r) BEGIN OPEN END",
                      "t.plan:1:1: error: a plan name must be upper case, not 'pickup'"},
        MalformedPlan{"UnexpectedCharacter", "P = (r) BEGIN OPEN; @ END",
                      "t.plan:1:21: error: unexpected character '@'"},
        MalformedPlan{"MissingEquals", "P (r) BEGIN OPEN END",
                      "t.plan:1:3: error: expected '=' after the plan name P, found '('"},
        MalformedPlan{"PlanNamedLikeAnAction", "GRASP = (r) BEGIN OPEN END",
                      "t.plan:1:1: error: plan 'GRASP' has the name of an action defined at "
                      "t.kb:2"},
        MalformedPlan{"ParameterDeclaredTwice", "P = (r, r) BEGIN OPEN END",
                      "t.plan:1:9: error: parameter 'r' is declared twice"},
        MalformedPlan{"EmptyBody", "P = (r) BEGIN END", "t.plan:1:9: error: plan 'P' has no steps"},
        MalformedPlan{"MixedCaseArgument", "P = (r) BEGIN GRASP(Rock) END",
                      "t.plan:1:21: error: argument 'Rock' is neither a parameter nor a "
                      "constant"}),
    [](const ::testing::TestParamInfo<MalformedPlan>& info) {
      return std::string(info.param.name);
    });

TEST(PlanParserTest, ErrorsInOnePlanDoNotHideTheNextPlansErrors) {
  PlanLibrary plans;
  std::vector<Diagnostic> diagnostics;
  plans = ParsePlansPartially("P = (r) BEGIN OPEN GRASP(r) END\nQ = (r) BEGIN GRASP(r) END\n",
                              "t.plan", &diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].location.line, 1);
  EXPECT_THAT(plans.Names(), ElementsAre("Q"));  // P is not built
}

//---------------------------------------------------------------------------------------------
// Hostile input (oversized, deeply nested, malformed)

TEST(PlanParserTest, CrOnlyCrlfAndByteOrderMarkReadAsLfFiles) {
  const std::string lf = "# pick it up\nP = (rock) BEGIN\n  OPEN; GRASP(rock)\nEND\n";
  std::string cr = lf, crlf;
  for (char& c : cr) c = c == '\n' ? '\r' : c;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  for (const std::string& text : {cr, crlf, "\xef\xbb\xbf" + lf}) {
    const Parsed<PlanLibrary> parsed = ParsePlans(text, "t.plan");
    ASSERT_TRUE(parsed.ok()) << FormatDiagnostics(parsed.diagnostics);  // CR only: one comment
    EXPECT_EQ(parsed.value->Find("P")->steps.size(), 2u);
    EXPECT_EQ(parsed.value->Find("P")->steps[1].location.line, 3);
  }
}

TEST(PlanParserTest, ControlBytesAndLongNamesAreEscapedAndCut) {
  const std::vector<Diagnostic> control = Diagnose("P = (r) BEGIN OPEN; \x1b END");
  EXPECT_EQ(FormatDiagnostic(control.at(0)), R"(t.plan:1:21: error: unexpected character '\x1b')");
  const std::string name(100000, 'q');
  const std::vector<Diagnostic> long_name = Diagnose(name + " = (r) BEGIN OPEN END");
  EXPECT_EQ(FormatDiagnostic(long_name.at(0)),
            "t.plan:1:1: error: a plan name must be upper case, not '" +
                std::string(kMaxQuotedBytes, 'q') + "...'");
}

TEST(PlanParserTest, BinaryGarbageStopsAtTheErrorLimit) {
  std::vector<Diagnostic> diagnostics;
  ParsePlansPartially(std::string(1 << 20, '\x01'), "bin.plan", &diagnostics);
  ASSERT_EQ(diagnostics.size(), kMaxErrorsPerFile + 1);
  EXPECT_EQ(FormatDiagnostic(diagnostics.back()),
            "bin.plan: note: too many errors (100); the rest of the file is not checked");
}

TEST(PlanParserTest, CallsNestedDeeperThanInstantiationExpandsAreReported) {
  std::string chain;
  for (int i = 0; i < 2000; ++i) {
    chain += "P" + std::to_string(i) + " = BEGIN P" + std::to_string(i + 1) + " END\n";
  }
  chain += "P2000 = BEGIN OPEN END\n";
  const std::vector<Diagnostic> diagnostics = Diagnose(chain);
  ASSERT_FALSE(diagnostics.empty());
  EXPECT_THAT(FormatDiagnostic(diagnostics[0]),
              ::testing::StartsWith("t.plan:1:1: error: plan calls nest more than 32 deep: P0 -> "
                                    "P1 -> P2 -> "));
  // 32 deep is allowed
  std::string ok;
  for (int i = 0; i < 31; ++i) {
    ok += "P" + std::to_string(i) + " = BEGIN P" + std::to_string(i + 1) + " END\n";
  }
  ok += "P31 = BEGIN OPEN END\n";
  EXPECT_TRUE(Diagnose(ok).empty()) << FormatDiagnostics(Diagnose(ok));
}

}  // namespace
}  // namespace mend::core
