// Tests for recovery/test_matrix.cc.
#include "recovery/test_matrix.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mend::recovery {
namespace {

TEST(TestMatrixTest, ParsesNamesEntriesCostsAndPriors) {
  TestMatrixLoad load = ParseTestMatrix(
      "# a comment\n"
      "test, A, B, cost\n"
      "\n"
      "T1, 1, -1, 2.5\r\n"
      "T2, 0, +1, 1\n"
      "prior, 0.25, 0.75,\n",
      "m.csv");
  ASSERT_TRUE(load.matrix.has_value()) << load.error;
  const TestMatrix& m = *load.matrix;
  EXPECT_EQ(m.outcomes, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(m.tests, (std::vector<std::string>{"T1", "T2"}));
  EXPECT_EQ(m.entries, (std::vector<std::vector<int>>{{1, -1}, {0, 1}}));
  EXPECT_EQ(m.costs, (std::vector<double>{2.5, 1}));
  EXPECT_EQ(m.priors, (std::vector<double>{0.25, 0.75}));
  EXPECT_TRUE(m.has_costs);
  EXPECT_TRUE(m.has_priors);
}

TEST(TestMatrixTest, WithoutCostColumnOrPriorRowDefaultsToOnes) {
  TestMatrixLoad load = ParseTestMatrix("x,A,B,C\nT,1,-1,0\n", "m.csv");
  ASSERT_TRUE(load.matrix.has_value()) << load.error;
  EXPECT_EQ(load.matrix->costs, (std::vector<double>{1}));
  EXPECT_EQ(load.matrix->priors, (std::vector<double>{1, 1, 1}));
  EXPECT_FALSE(load.matrix->has_costs);
  EXPECT_FALSE(load.matrix->has_priors);
}

TEST(TestMatrixTest, WithObjectiveDropsCostsAndPriorsNotAskedFor) {
  TestMatrixLoad load = ParseTestMatrix("x,A,B,cost\nT,1,-1,3\nprior,1,3,\n", "m.csv");
  ASSERT_TRUE(load.matrix.has_value()) << load.error;
  TestMatrix plain = WithObjective(*load.matrix, false, false);
  EXPECT_EQ(plain.costs, (std::vector<double>{1}));
  EXPECT_EQ(plain.priors, (std::vector<double>{1, 1}));
  TestMatrix both = WithObjective(*load.matrix, true, true);
  EXPECT_EQ(both.costs, (std::vector<double>{3}));
  EXPECT_EQ(both.priors, (std::vector<double>{1, 3}));
}

TEST(TestMatrixTest, ShortRowNamesTheEndOfTheLine) {
  TestMatrixLoad load = ParseTestMatrix("x,A,B\nT1,1,-1\nT2,1\n", "m.csv");
  EXPECT_FALSE(load.matrix.has_value());
  EXPECT_EQ(load.error, "m.csv:3:5: error: row has 2 cells, the header has 3");
  EXPECT_EQ(load.line, 3);
  EXPECT_EQ(load.column, 5);
}

TEST(TestMatrixTest, LongRowNamesTheFirstExtraCell) {
  TestMatrixLoad load = ParseTestMatrix("x,A,B\n\nT1,1,-1,0\n", "m.csv");
  EXPECT_EQ(load.error, "m.csv:3:9: error: row has 4 cells, the header has 3");
}

TEST(TestMatrixTest, BadEntryNamesItsCell) {
  TestMatrixLoad load = ParseTestMatrix("x,A,B\nT1, 1, yes\n", "m.csv");
  EXPECT_EQ(load.error, "m.csv:2:8: error: entry 'yes' for test 'T1' is not 1, -1 or 0");
}

TEST(TestMatrixTest, BadCostAndPriorAreReported) {
  EXPECT_EQ(ParseTestMatrix("x,A,B,cost\nT1,1,-1,-2\n", "m.csv").error,
            "m.csv:2:9: error: cost '-2' of test 'T1' is not a positive number");
  EXPECT_EQ(ParseTestMatrix("x,A,B\nT1,1,-1\nprior,1,zero\n", "m.csv").error,
            "m.csv:3:9: error: prior 'zero' is not a positive number");
}

TEST(TestMatrixTest, DuplicateAndEmptyNamesAreReported) {
  EXPECT_EQ(ParseTestMatrix("x,A,A\nT,1,-1\n", "m.csv").error,
            "m.csv:1:5: error: duplicate outcome 'A'");
  EXPECT_EQ(ParseTestMatrix("x,A,B\nT,1,-1\nT,-1,1\n", "m.csv").error,
            "m.csv:3:1: error: duplicate test 'T'");
  EXPECT_EQ(ParseTestMatrix("x,A,\nT,1,-1\n", "m.csv").error,
            "m.csv:1:5: error: empty outcome name");
}

TEST(TestMatrixTest, EmptyFilesAreReported) {
  EXPECT_EQ(ParseTestMatrix("", "m.csv").error, "m.csv:1:1: error: no header row (outcome names)");
  EXPECT_EQ(ParseTestMatrix("x\n", "m.csv").error,
            "m.csv:1:2: error: the first row names no outcomes");
  EXPECT_EQ(ParseTestMatrix("x,A,B\n", "m.csv").error, "m.csv:1:1: error: no test rows");
}

//---------------------------------------------------------------------------------------------
// Hostile input (oversized, deeply nested, malformed)

TEST(TestMatrixTest, CrOnlyAndByteOrderMarkReadAsLf) {
  for (const std::string& text : {std::string("x,A,B\rT1,1,-1\rT2,0,1\r"),
                                  std::string("\xef\xbb\xbfx,A,B\r\nT1,1,-1\r\nT2,0,1\r\n")}) {
    TestMatrixLoad load = ParseTestMatrix(text, "m.csv");
    ASSERT_TRUE(load.matrix.has_value()) << load.error;
    EXPECT_EQ(load.matrix->outcomes, (std::vector<std::string>{"A", "B"}));
    EXPECT_EQ(load.matrix->tests.size(), 2u);
  }
  EXPECT_EQ(ParseTestMatrix("x,A,B\rT1,1,-1\rT2,0,7\r", "m.csv").error,
            "m.csv:3:6: error: entry '7' for test 'T2' is not 1, -1 or 0");
}

TEST(TestMatrixTest, NanInfiniteAndOutOfRangeNumbersAreRefused) {
  EXPECT_EQ(ParseTestMatrix("x,A,cost\nT,1,nan\n", "m.csv").error,
            "m.csv:2:5: error: cost 'nan' of test 'T' is not a positive number");
  EXPECT_EQ(ParseTestMatrix("x,A,cost\nT,1,1e999\n", "m.csv").error,
            "m.csv:2:5: error: cost '1e999' of test 'T' is not a positive number");
  EXPECT_EQ(ParseTestMatrix("x,A\nT,1\nprior,inf\n", "m.csv").error,
            "m.csv:3:7: error: prior 'inf' is not a positive number");
}

TEST(TestMatrixTest, ControlBytesAndLongCellsAreEscapedAndCut) {
  EXPECT_EQ(ParseTestMatrix("x,A,B\nT,1,\x07\n", "m.csv").error,
            R"(m.csv:2:5: error: entry '\x07' for test 'T' is not 1, -1 or 0)");
  // names are printed and written to JSON: a control byte or invalid UTF-8 in one is refused
  EXPECT_EQ(ParseTestMatrix("x,A,B\nT\x1b,1,-1\n", "m.csv").error,
            R"(m.csv:2:1: error: test name 'T\x1b' is not UTF-8 text without control bytes)");
  EXPECT_EQ(ParseTestMatrix("x,A\xff,B\nT,1,-1\n", "m.csv").error,
            R"(m.csv:1:3: error: outcome name 'A\xff' is not UTF-8 text without control bytes)");
  const std::string cell(100000, '9');
  EXPECT_EQ(ParseTestMatrix("x,A\nT," + cell + "\n", "m.csv").error,
            "m.csv:2:3: error: entry '" + std::string(core::kMaxQuotedBytes, '9') +
                "...' for test 'T' is not 1, -1 or 0");
}

TEST(TestMatrixTest, LoadRefusesADirectoryWithADiagnostic) {
  const TestMatrixLoad load = LoadTestMatrixFile("/tmp");
  EXPECT_FALSE(load.matrix.has_value());
  EXPECT_EQ(load.error, "/tmp: error: cannot read the file: it is a directory");
  EXPECT_EQ(load.diagnostic.location.file, "/tmp");
}

}  // namespace
}  // namespace mend::recovery
