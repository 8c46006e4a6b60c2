// Tests for core/kb/sexpr.cc.
#include "core/kb/sexpr.h"

#include <gtest/gtest.h>

namespace mend::core {
namespace {

TEST(SExprTest, ReadsNestedListsWithLocationsAndSkipsComments) {
  std::vector<Diagnostic> diagnostics;
  const std::vector<SExpr> forms =
      ReadSExprs("; header\n(A (b c) ; trailing\n   D)\n(E)\n", "t.kb", &diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  ASSERT_EQ(forms.size(), 2u);
  EXPECT_EQ(ToString(forms[0]), "(A (b c) D)");
  EXPECT_EQ(forms[0].line, 2);
  EXPECT_EQ(forms[0].items[1].column, 4);
  EXPECT_EQ(forms[0].items[2].line, 3);
  EXPECT_EQ(forms[0].items[2].column, 4);
  EXPECT_EQ(forms[1].items[0].atom, "E");
}

TEST(SExprTest, AnUnclosedFormDoesNotSwallowTheNextOne) {
  std::vector<Diagnostic> diagnostics;
  const std::vector<SExpr> forms = ReadSExprs("(A (b c)\n(D)\n", "t.kb", &diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(FormatDiagnostic(diagnostics[0]),
            "t.kb:1:1: error: unbalanced parentheses: this '(' is never closed");
  ASSERT_EQ(forms.size(), 2u);
  EXPECT_EQ(ToString(forms[1]), "(D)");
}

TEST(SExprTest, UnclosedAtEndOfFileIsReportedAtTheOpeningParenthesis) {
  std::vector<Diagnostic> diagnostics;
  ReadSExprs("(A)\n  (B (c\n", "t.kb", &diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics[0].location.line, 2);
  EXPECT_EQ(diagnostics[0].location.column, 3);
}

TEST(SExprTest, AFormNestedTooDeepIsLeftOutAndTheRestIsRead) {
  std::vector<Diagnostic> diagnostics;
  const std::string deep = "(A " + std::string(100, '(') + "x" + std::string(100, ')') + " B " +
                           std::string(70, '(') + std::string(70, ')') + ")\n(C)\n";
  const std::vector<SExpr> forms = ReadSExprs(deep, "t.kb", &diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);  // one error for the form, however deep it goes again
  EXPECT_EQ(FormatDiagnostic(diagnostics[0]),
            "t.kb:1:67: error: lists nest more than 64 deep here; the form is left out");
  ASSERT_EQ(forms.size(), 1u);
  EXPECT_EQ(ToString(forms[0]), "(C)");
  // 64 deep is allowed
  diagnostics.clear();
  ReadSExprs(std::string(64, '(') + std::string(64, ')'), "t.kb", &diagnostics);
  EXPECT_TRUE(diagnostics.empty());
}

TEST(SExprTest, ADeepListOpenAtColumnOneStillEndsTheForm) {
  std::vector<Diagnostic> diagnostics;
  const std::vector<SExpr> forms =
      ReadSExprs("(A " + std::string(70, '(') + "\n(B)\n", "t.kb", &diagnostics);
  ASSERT_EQ(diagnostics.size(), 2u);
  EXPECT_EQ(diagnostics[0].message, "unbalanced parentheses: this '(' is never closed");
  ASSERT_EQ(forms.size(), 1u);  // the too deep form is left out
  EXPECT_EQ(ToString(forms[0]), "(B)");
}

TEST(SExprTest, QuoteFormShowsAHugeFormCut) {
  std::vector<Diagnostic> diagnostics;
  std::string wide = "(";
  for (int i = 0; i < 100000; ++i) wide += " ATOM";
  const std::vector<SExpr> forms = ReadSExprs(wide + ")", "t.kb", &diagnostics);
  ASSERT_EQ(forms.size(), 1u);
  EXPECT_EQ(QuoteForm(forms[0]),
            "'(ATOM ATOM ATOM ATOM ATOM ATOM ATOM ATOM ATOM ATOM ATOM ATOM "
            "ATO...'");
}

}  // namespace
}  // namespace mend::core
