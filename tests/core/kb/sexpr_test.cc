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

}  // namespace
}  // namespace mend::core
