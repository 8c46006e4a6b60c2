// Tests for core/kb/kb_parser.cc.
#include "core/kb/kb_parser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ostream>
#include <random>

#include "core/text_file.h"

namespace mend::core {
namespace {

using ::testing::ElementsAre;

constexpr char kGrasp[] =
    "; a small knowledge file\n"
    "(ACTION-TYPE GRASP (rock) EFFECTOR)\n"
    "(PRECONDITION GRASP (rock) WITHIN-GRASP (rock))\n"
    "(OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT)\n"
    "(CONSTRAINT GRASP (rock) GRASPABLE (rock))\n"
    "(RESULT GRASP (rock) IN-HAND (rock))\n"
    "(ACTION-TYPE OPEN () EFFECTOR)\n"
    "(RESULT OPEN () (OPEN-HAND))\n";

TEST(KbParserTest, ValidFileLoadsEveryRelation) {
  const std::string text =
      std::string(kGrasp) +
      "(PTRIG (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) FINISH-UP)\n"
      "(PTRIG (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) NTRIG)\n"
      "(TO-CORRECT (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) OPEN GRASP (rock))\n"
      "(UNDO-STEPS (PRECONDITION GRASP (rock) WITHIN-GRASP (rock)) OPEN)\n"
      "(REDO-STEPS (PRECONDITION GRASP (rock) WITHIN-GRASP (rock)) GRASP (rock))\n"
      "(SEVERITY (PRECONDITION GRASP (rock) WITHIN-GRASP (rock)) 3)\n"
      "(DECIDER (PRECONDITION GRASP (rock) WITHIN-GRASP (rock)) SIMPLE)\n";
  const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(text, "t.kb");
  ASSERT_TRUE(parsed.ok()) << FormatDiagnostic(parsed.diagnostics.at(0));
  EXPECT_TRUE(parsed.diagnostics.empty());
  const ActionModel& grasp = *parsed.value->FindAction("GRASP");
  EXPECT_THAT(grasp.params, ElementsAre("rock"));
  EXPECT_EQ(grasp.type, ActionType::kEffector);
  EXPECT_EQ(grasp.location.line, 2);
  ASSERT_EQ(grasp.failure_reasons.size(), 3u);
  const FailureReason& slide = *grasp.FindReason(FailureKind::kOperational, {"SLIDE-OUT", {}});
  EXPECT_THAT(slide.triggers, ElementsAre("FINISH-UP", "NTRIG"));
  EXPECT_TRUE(slide.CanGoUntriggered());
  ASSERT_EQ(slide.to_correct.size(), 2u);
  EXPECT_EQ(slide.to_correct[0].name, "OPEN");
  EXPECT_EQ(slide.to_correct[1].name, "GRASP");
  EXPECT_THAT(slide.to_correct[1].args, ElementsAre("rock"));
  EXPECT_EQ(slide.decider, DeciderClass::kComplex);  // the default
  const FailureReason& within =
      *grasp.FindReason(FailureKind::kPrecondition, {"WITHIN-GRASP", {"rock"}});
  EXPECT_EQ(within.severity, 3);
  EXPECT_EQ(within.decider, DeciderClass::kSimple);
  EXPECT_EQ(within.undo_steps.at(0).name, "OPEN");
  EXPECT_EQ(within.redo_steps.at(0).name, "GRASP");
  EXPECT_EQ(grasp.results.at(0), (Proposition{"IN-HAND", {"rock"}}));
  EXPECT_EQ(parsed.value->FindAction("OPEN")->results.at(0), (Proposition{"OPEN-HAND", {}}));
  EXPECT_TRUE(parsed.value->UnresolvedSteps().empty());
}

TEST(KbParserTest, PropositionsMayBeWrittenInThreeWays) {
  const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(
      "(ACTION-TYPE A (x y) EFFECTOR)\n(RESULT A (x y) (EMPTY-HAND))\n"
      "(RESULT A (x y) IN-CONTACT (x y))\n(RESULT A (x y) (AT x ?s))\n(RESULT A (x y) DONE)\n",
      "t.kb");
  ASSERT_TRUE(parsed.ok());
  EXPECT_THAT(parsed.value->FindAction("A")->results,
              ElementsAre(Proposition{"EMPTY-HAND", {}}, Proposition{"IN-CONTACT", {"x", "y"}},
                          Proposition{"AT", {"x", "?s"}}, Proposition{"DONE", {}}));
}

TEST(KbParserTest, StepsNamingNoActionAreLeftForThePlanLibrary) {
  const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(
      std::string(kGrasp) +
          "(TO-CORRECT (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) REGRASP (rock))\n",
      "t.kb");
  ASSERT_TRUE(parsed.ok());
  ASSERT_EQ(parsed.value->UnresolvedSteps().size(), 1u);
  EXPECT_EQ(parsed.value->UnresolvedSteps()[0].name, "REGRASP");
  EXPECT_EQ(parsed.value->UnresolvedSteps()[0].location.line, 9);
  EXPECT_EQ(parsed.value->UnresolvedSteps()[0].location.column, 56);
}

TEST(KbParserTest, EveryErrorOfTheFileIsReportedInOrderAndNothingIsBuilt) {
  const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(
      "(ACTION-TYPE OPEN () EFFECTOR)\n(RESLUT OPEN () (OPEN-HAND))\n(RESULT OPN () (OPEN-HAND))\n",
      "t.kb");
  EXPECT_FALSE(parsed.ok());
  ASSERT_EQ(parsed.diagnostics.size(), 2u);
  EXPECT_EQ(parsed.diagnostics[0].location.line, 2);
  EXPECT_EQ(parsed.diagnostics[1].location.line, 3);
  EXPECT_EQ(parsed.diagnostics[1].message,
            "action 'OPN' is not defined (no ACTION-TYPE); did you mean 'OPEN'?");
}

struct MalformedCase {
  const char* name;
  std::string text;
  std::string first_diagnostic;  // formatted
};

// gtest prints a case by its name (not as raw bytes, which hold pointers and change per run).
void PrintTo(const MalformedCase& c, std::ostream* os) {
  *os << c.name;
}

class MalformedKbTest : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedKbTest, ReportsTheMessageAtItsLineAndColumn) {
  const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(GetParam().text, "t.kb");
  EXPECT_FALSE(parsed.ok());
  ASSERT_FALSE(parsed.diagnostics.empty());
  EXPECT_EQ(FormatDiagnostic(parsed.diagnostics[0]), GetParam().first_diagnostic);
}

const std::string kBase = kGrasp;  // 8 lines; added triples start on line 9

INSTANTIATE_TEST_SUITE_P(
    Catalogue, MalformedKbTest,
    ::testing::Values(
        MalformedCase{"UnclosedParenthesis",
                      "(ACTION-TYPE OPEN () EFFECTOR\n(RESULT OPEN () (OPEN-HAND))\n",
                      "t.kb:1:1: error: unbalanced parentheses: this '(' is never closed"},
        MalformedCase{"StrayClosingParenthesis", "(ACTION-TYPE OPEN () EFFECTOR))\n",
                      "t.kb:1:31: error: unbalanced parentheses: ')' has no matching '('"},
        MalformedCase{"UnknownRelation", kBase + "(PRECONDITON GRASP (rock) (OPEN-HAND))\n",
                      "t.kb:9:2: error: unknown relation 'PRECONDITON'; did you mean "
                      "'PRECONDITION'?"},
        MalformedCase{"TooFewArguments", "(ACTION-TYPE OPEN ())\n",
                      "t.kb:1:2: error: wrong number of arguments: ACTION-TYPE takes 3 (action, "
                      "parameter list, EFFECTOR or SENSOR), got 2"},
        MalformedCase{"TooManyArguments", kBase + "(RESULT OPEN () (OPEN-HAND) EXTRA)\n",
                      "t.kb:9:2: error: wrong number of arguments: RESULT takes 3 (action, "
                      "parameter list, condition), got 4"},
        MalformedCase{"UndefinedAction", kBase + "(PRECONDITION GRAPS (rock) (OPEN-HAND))\n",
                      "t.kb:9:15: error: action 'GRAPS' is not defined (no ACTION-TYPE); did "
                      "you mean 'GRASP'?"},
        MalformedCase{"UndeclaredParameter", kBase + "(RESULT GRASP (rock) TOUCHING-HAND (rok))\n",
                      "t.kb:9:37: error: parameter 'rok' is not declared by GRASP (rock); did "
                      "you mean 'rock'?"},
        MalformedCase{"ActionDefinedTwice", kBase + "(ACTION-TYPE GRASP (rock) SENSOR)\n",
                      "t.kb:9:14: error: action 'GRASP' is defined twice; first defined at line "
                      "2:1"},
        MalformedCase{"FactGivenTwice", kBase + "(RESULT GRASP (rock) IN-HAND (rock))\n",
                      "t.kb:9:1: error: (RESULT GRASP IN-HAND(rock)) is given twice; first at "
                      "line 6:1"},
        MalformedCase{"ParameterListDiffersFromDeclaration",
                      kBase + "(RESULT GRASP (object) TOUCHING-HAND (object))\n",
                      "t.kb:9:15: error: parameter list (object) of GRASP does not match its "
                      "declaration (rock) at line 2:1"},
        MalformedCase{"UndeclaredFailureReason",
                      kBase + "(SEVERITY (OPERATIONAL-ERROR GRASP (rock) SLIDEOUT) 1)\n",
                      "t.kb:9:11: error: failure reason (OPERATIONAL-ERROR GRASP (rock) "
                      "SLIDEOUT) is not declared; did you mean 'SLIDE-OUT'?"},
        MalformedCase{"UnknownTrigger",
                      kBase + "(PTRIG (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) NTRG)\n",
                      "t.kb:9:51: error: unknown trigger 'NTRG'; did you mean 'NTRIG'?"},
        MalformedCase{"UnknownDeciderClass",
                      kBase + "(DECIDER (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) SIMPEL)\n",
                      "t.kb:9:53: error: DECIDER class is SIMPLE or COMPLEX, not 'SIMPEL'; did "
                      "you mean 'SIMPLE'?"},
        MalformedCase{"ToCorrectOnAPrecondition",
                      kBase + "(TO-CORRECT (PRECONDITION GRASP (rock) WITHIN-GRASP (rock)) OPEN)\n",
                      "t.kb:9:1: error: precondition and information errors take UNDO-STEPS and "
                      "REDO-STEPS, not TO-CORRECT"},
        MalformedCase{"StepsForAConstraint",
                      kBase + "(UNDO-STEPS (CONSTRAINT GRASP (rock) GRASPABLE (rock)) OPEN)\n",
                      "t.kb:9:1: error: UNDO-STEPS cannot apply to a constraint: MEND cannot "
                      "correct a constraint error and asks for human aid (thesis 4.5)"},
        MalformedCase{"MixedCaseSymbol", kBase + "(RESULT GRASP (rock) TOUCHING-HAND (Rock))\n",
                      "t.kb:9:37: error: symbol 'Rock' mixes upper and lower case: parameters "
                      "are lower case, constants upper case"},
        MalformedCase{"StepWithWrongArity",
                      kBase + "(TO-CORRECT (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) GRASP)\n",
                      "t.kb:9:56: error: GRASP takes 1 argument(s) (rock), got 0"},
        MalformedCase{"SeverityNotAnInteger",
                      kBase + "(SEVERITY (OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT) HIGH)\n",
                      "t.kb:9:54: error: SEVERITY is an integer, not 'HIGH'"},
        MalformedCase{"UpperCaseParameterDeclared", "(ACTION-TYPE GRASP (ROCK) EFFECTOR)\n",
                      "t.kb:1:21: error: parameter 'ROCK' must be a lower-case name"},
        MalformedCase{"FailureReasonOfTheWrongRelation",
                      kBase + "(SEVERITY (RESULT GRASP (rock) IN-HAND (rock)) 1)\n",
                      "t.kb:9:12: error: a failure reason is an OPERATIONAL-ERROR, NEEDED, "
                      "PRECONDITION or CONSTRAINT triple, not 'RESULT'"},
        MalformedCase{
            "NullPlanNotAlone",
            kBase + "(UNDO-STEPS (PRECONDITION GRASP (rock) WITHIN-GRASP (rock)) NULL-PLAN OPEN)\n",
            "t.kb:9:61: error: NULL-PLAN stands alone: it means no steps"},
        MalformedCase{"AtomOutsideAForm", "ACTION-TYPE\n",
                      "t.kb:1:1: error: 'ACTION-TYPE' stands outside any '(...)' form"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) {
      return std::string(info.param.name);
    });

TEST(KbParserTest, MissingFileIsADiagnostic) {
  const Parsed<KnowledgeBase> parsed = LoadKnowledgeBaseFile("/nonexistent/actions.kb");
  EXPECT_FALSE(parsed.ok());
  EXPECT_EQ(FormatDiagnostic(parsed.diagnostics.at(0)),
            "/nonexistent/actions.kb: error: cannot read the file: No such file or directory");
}

//---------------------------------------------------------------------------------------------
// Hostile input (oversized, deeply nested, malformed): each class of defect, with its message and
// line

constexpr char kSeverity[] =
    "(ACTION-TYPE LOCATE (rock) SENSOR)\n"
    "(OPERATIONAL-ERROR LOCATE (rock) INACCURACY)\n"
    "(SEVERITY (OPERATIONAL-ERROR LOCATE (rock) INACCURACY) 1)\n";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

std::string FirstError(const Parsed<KnowledgeBase>& parsed) {
  EXPECT_FALSE(parsed.ok());
  return parsed.diagnostics.empty() ? "" : FormatDiagnostic(parsed.diagnostics.front());
}

TEST(KbParserTest, SeverityBeyondIntRangeIsADiagnosticNotAnException) {
  // was "mend: internal error: stoi"
  EXPECT_EQ(FirstError(ParseKnowledgeBase(Replace(kSeverity, " 1)", " 99999999999)"), "t.kb")),
            "t.kb:3:56: error: SEVERITY '99999999999' is out of range -1000000..1000000");
  EXPECT_EQ(FirstError(ParseKnowledgeBase(Replace(kSeverity, " 1)", " 2147483648)"), "t.kb")),
            "t.kb:3:56: error: SEVERITY '2147483648' is out of range -1000000..1000000");
  EXPECT_EQ(FirstError(ParseKnowledgeBase(Replace(kSeverity, " 1)", " 1.5)"), "t.kb")),
            "t.kb:3:56: error: SEVERITY is an integer, not '1.5'");
  const Parsed<KnowledgeBase> negative =
      ParseKnowledgeBase(Replace(kSeverity, " 1)", " -1000000)"), "t.kb");
  ASSERT_TRUE(negative.ok());
  EXPECT_EQ(negative.value->FindAction("LOCATE")->failure_reasons[0].severity, -1000000);
}

TEST(KbParserTest, FiftyThousandNestedParenthesesAreADiagnosticNotAStackOverflow) {
  // was SIGSEGV; at top level a few hundred thousand did the same
  for (const std::string& text :
       {"(ACTION-TYPE X " + std::string(50000, '('), std::string(300000, '('),
        "(A " + std::string(50000, '(') + std::string(50001, ')')}) {
    const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(text, "deep.kb");
    ASSERT_FALSE(parsed.ok());
    bool nesting = false;
    for (const Diagnostic& d : parsed.diagnostics) {
      nesting = nesting || d.message == "lists nest more than 64 deep here; the form is left out";
    }
    EXPECT_TRUE(nesting) << FormatDiagnostics(parsed.diagnostics);
  }
  const Parsed<KnowledgeBase> deep =
      ParseKnowledgeBase("(ACTION-TYPE X " + std::string(50000, '('), "deep.kb");
  EXPECT_EQ(FormatDiagnostic(deep.diagnostics.at(0)),
            "deep.kb:1:1: error: unbalanced "
            "parentheses: this '(' is never closed");
  EXPECT_THAT(FormatDiagnostics(deep.diagnostics),
              ::testing::HasSubstr("deep.kb:1:79: error: lists nest more than 64 deep here; the "
                                   "form is left out\n"));
}

std::string ReplaceAll(const std::string& text, char from, const std::string& to) {
  std::string out;
  for (char c : text) out += c == from ? to : std::string(1, c);
  return out;
}

TEST(KbParserTest, CrOnlyCrlfAndByteOrderMarkReadAsLfFiles) {
  const std::string lf = std::string("; comment\n") + kSeverity;
  for (const std::string& text :
       {ReplaceAll(lf, '\n', "\r"), ReplaceAll(lf, '\n', "\r\n"), "\xef\xbb\xbf" + lf}) {
    const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(text, "t.kb");
    ASSERT_TRUE(parsed.ok()) << FormatDiagnostics(parsed.diagnostics);  // CR only: zero forms
    EXPECT_EQ(parsed.value->FindAction("LOCATE")->failure_reasons[0].severity, 1);
    EXPECT_EQ(parsed.value->FindAction("LOCATE")->location.line, 2);
  }
  // an error in a CR-only file has its line
  EXPECT_EQ(FirstError(ParseKnowledgeBase("; c\r(A)\r", "cr.kb")),
            "cr.kb:2:2: error: unknown relation 'A'");
}

TEST(KbParserTest, HugeSymbolsAndControlBytesAreEscapedAndCut) {
  const std::string symbol(1 << 20, 'a');
  const Parsed<KnowledgeBase> parsed =
      ParseKnowledgeBase("(ACTION-TYPE " + symbol + " () EFFECTOR)\n(\x1b[2J\x07)\n", "t.kb");
  ASSERT_EQ(parsed.diagnostics.size(), 2u);
  EXPECT_EQ(FormatDiagnostic(parsed.diagnostics[0]),
            "t.kb:1:14: error: expected an action name (an upper-case name), found '" +
                std::string(kMaxQuotedBytes, 'a') + "...'");
  EXPECT_EQ(FormatDiagnostic(parsed.diagnostics[1]),
            R"(t.kb:2:2: error: unknown relation '\x1b[2J\x07')");
}

TEST(KbParserTest, AFileOfDuplicatesStopsAtTheErrorLimit) {
  // was 137 MB of messages for 50 MB; now at most kMaxErrorsPerFile, then a note
  std::string text;
  for (int i = 0; i < 40000; ++i) text += "(ACTION-TYPE A () EFFECTOR)\n";
  const Parsed<KnowledgeBase> parsed = ParseKnowledgeBase(text, "dup.kb");
  ASSERT_EQ(parsed.diagnostics.size(), kMaxErrorsPerFile + 1);
  EXPECT_EQ(FormatDiagnostic(parsed.diagnostics[0]),
            "dup.kb:2:14: error: action 'A' is defined twice; first defined at line 1:1");
  EXPECT_EQ(FormatDiagnostic(parsed.diagnostics.back()),
            "dup.kb: note: too many errors (100); the rest of the file is not checked");
  EXPECT_THAT(FormatDiagnostics(parsed.diagnostics),
              ::testing::EndsWith("80 more errors and 1 note not shown\n"));
}

TEST(KbParserTest, TextAboveTheSizeLimitIsRefused) {
  const Parsed<KnowledgeBase> parsed =
      ParseKnowledgeBase(std::string(kMaxKnowledgeFileBytes + 1, ' '), "big.kb");
  EXPECT_EQ(FirstError(parsed),
            "big.kb: error: the file is larger than the limit of 4194304 bytes (4 MiB)");
}

TEST(KbParserTest, RandomMutationsOfTheShippedFileAreDiagnosedNeverThrown) {
  // 16 of 500 such mutations ended in "mend: internal error: stoi"
  const Parsed<std::string> shipped = ReadTextFile(
      std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/actions.kb", kMaxKnowledgeFileBytes);
  ASSERT_TRUE(shipped.ok());
  std::mt19937 random(12);
  const std::string alphabet = "()0123456789-;\n \"AZaz?";
  for (int trial = 0; trial < 500; ++trial) {
    std::string text = *shipped.value;
    for (int edit = 0; edit < 8; ++edit) {
      const std::size_t at = random() % text.size();
      switch (random() % 3) {
        case 0:
          text[at] = alphabet[random() % alphabet.size()];
          break;
        case 1:
          text.insert(at, std::string(1 + random() % 12, alphabet[random() % 11]));
          break;
        default:
          text.erase(at, 1 + random() % 8);
      }
    }
    Parsed<KnowledgeBase> parsed;
    ASSERT_NO_THROW(parsed = ParseKnowledgeBase(text, "m.kb")) << "trial " << trial;
    EXPECT_EQ(parsed.ok(), !HasErrors(parsed.diagnostics));
    EXPECT_LE(CountErrors(parsed.diagnostics), kMaxErrorsPerFile);
  }
}

}  // namespace
}  // namespace mend::core
