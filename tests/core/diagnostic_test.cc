// Tests for core/diagnostic.cc.
#include "core/diagnostic.h"

#include <gtest/gtest.h>

namespace mend::core {
namespace {

TEST(DiagnosticTest, FormatsFileLineColumnSeverityAndMessage) {
  EXPECT_EQ(FormatDiagnostic(MakeError({"a.kb", 3, 7}, "unknown relation 'X'")),
            "a.kb:3:7: error: unknown relation 'X'");
  EXPECT_EQ(FormatDiagnostic(MakeError({"a.kb", 3, 0}, "m")), "a.kb:3: error: m");
  EXPECT_EQ(FormatDiagnostic(MakeError({"a.kb", 0, 0}, "cannot read file")),
            "a.kb: error: cannot read file");
  Diagnostic note = MakeError({"", 1, 1}, "n");
  note.severity = DiagnosticSeverity::kNote;
  EXPECT_EQ(FormatDiagnostic(note), "<input>:1:1: note: n");
}

TEST(DiagnosticTest, OnlyErrorsCount) {
  Diagnostic warning = MakeError({"f", 1, 1}, "w");
  warning.severity = DiagnosticSeverity::kWarning;
  EXPECT_FALSE(HasErrors({warning}));
  EXPECT_TRUE(HasErrors({warning, MakeError({"f", 2, 1}, "e")}));
  EXPECT_FALSE(HasErrors({}));
}

}  // namespace
}  // namespace mend::core
