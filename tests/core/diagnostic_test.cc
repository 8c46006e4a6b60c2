// Tests for core/diagnostic.cc.
#include "core/diagnostic.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mend::core {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;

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
  EXPECT_EQ(CountErrors({warning, MakeError({"f", 2, 1}, "e")}), 1u);
}

TEST(DiagnosticTest, QuoteInputEscapesControlBytesAndInvalidUtf8) {
  EXPECT_EQ(QuoteInput("GRASP"), "'GRASP'");
  EXPECT_EQ(QuoteInput("A\x01\x1b[31mB\n\t\x7f"), R"('A\x01\x1b[31mB\n\t\x7f')");
  EXPECT_EQ(QuoteInput(std::string(1, '\0')), R"('\x00')");
  EXPECT_EQ(QuoteInput("caf\xc3\xa9"), "'caf\xc3\xa9'");       // valid UTF-8 stays
  EXPECT_EQ(QuoteInput("\xff\xc3("), R"('\xff\xc3(')");        // invalid bytes do not
  EXPECT_EQ(QuoteInput("\xed\xa0\x80"), R"('\xed\xa0\x80')");  // nor a surrogate
}

TEST(DiagnosticTest, QuoteInputCutsLongTokensAtACharacterBoundary) {
  const std::string symbol(1 << 20, 'A');
  EXPECT_EQ(QuoteInput(symbol), "'" + std::string(kMaxQuotedBytes, 'A') + "...'");
  EXPECT_EQ(QuoteInput(std::string(kMaxQuotedBytes, 'A')),
            "'" + std::string(kMaxQuotedBytes, 'A') + "'");
  // a two-byte character across the cut is kept whole
  const std::string accents = std::string(kMaxQuotedBytes - 1, 'a') + "\xc3\xa9\xc3\xa9";
  EXPECT_EQ(QuoteInput(accents), "'" + std::string(kMaxQuotedBytes - 1, 'a') + "\xc3\xa9...'");
}

TEST(DiagnosticTest, FormatDiagnosticEscapesAndBoundsEveryMessage) {
  // a message a parser built without QuoteInput still reaches the terminal escaped and bounded
  const std::string raw = "bad \x1b[2J" + std::string(1 << 20, 'B');
  const std::string line = FormatDiagnostic(MakeError({"f\x07.kb", 1, 2}, raw));
  EXPECT_THAT(line, ::testing::StartsWith(R"(f\x07.kb:1:2: error: bad \x1b[2JBBB)"));
  EXPECT_THAT(line, EndsWith("B..."));
  EXPECT_LT(line.size(), kMaxMessageBytes + 64);
}

TEST(DiagnosticTest, SinkStopsAtTheErrorLimitAndSaysWhereItStopped) {
  std::vector<Diagnostic> out;
  DiagnosticSink sink(&out, "d.kb", 3);
  for (int line = 10; line > 0; --line) {
    if (!sink.full()) sink.Error({"d.kb", line, 1}, "duplicate");
  }
  Diagnostic note = MakeError({"d.kb", 1, 1}, "a note");
  note.severity = DiagnosticSeverity::kNote;
  sink.Add(note);  // notes are kept past the limit
  EXPECT_TRUE(sink.full());
  sink.Finish();
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0].location.line, 1);  // sorted by place
  EXPECT_EQ(out[1].location.line, 8);
  EXPECT_EQ(FormatDiagnostic(out.back()),
            "d.kb: note: too many errors (3); the rest of the file is not checked");
}

TEST(DiagnosticTest, FormatDiagnosticsPrintsTheFirstAndCountsTheRest) {
  std::vector<Diagnostic> many;
  for (int line = 1; line <= 137; ++line) many.push_back(MakeError({"d.kb", line, 1}, "dup"));
  Diagnostic note = MakeError({"d.kb", 0, 0}, "too many");
  note.severity = DiagnosticSeverity::kNote;
  many.push_back(note);
  const std::string text = FormatDiagnostics(many);
  EXPECT_THAT(text, HasSubstr("d.kb:20:1: error: dup\n117 more errors and 1 note not shown\n"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("d.kb:21:1")));
  EXPECT_EQ(FormatDiagnostics({many[0]}), "d.kb:1:1: error: dup\n");
}

}  // namespace
}  // namespace mend::core
