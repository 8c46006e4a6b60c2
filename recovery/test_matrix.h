// A test-by-outcome matrix (design.md section 4, Fig 5.4; Appendix 2) and its CSV loader.
// Entry 1: the test must be true in that outcome; -1: must be false; 0: either.
#ifndef MEND_RECOVERY_TEST_MATRIX_H_
#define MEND_RECOVERY_TEST_MATRIX_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"

namespace mend::recovery {

//---------------------------------------------------------------------------------------------
// The matrix

struct TestMatrix {
  std::vector<std::string> outcomes;      // column names
  std::vector<std::string> tests;         // row names
  std::vector<std::vector<int>> entries;  // entries[test][outcome], each 1, -1 or 0
  std::vector<double> costs;              // per test; 1 each when the file has no cost column
  std::vector<double> priors;             // per outcome; uniform when the file has no prior row
  bool has_costs = false;
  bool has_priors = false;

  int NumOutcomes() const { return static_cast<int>(outcomes.size()); }
  int NumTests() const { return static_cast<int>(tests.size()); }
};

// The matrix with every cost 1 (unless `use_costs`) and uniform priors (unless `use_priors`).
TestMatrix WithObjective(const TestMatrix& matrix, bool use_costs, bool use_priors);

//---------------------------------------------------------------------------------------------
// CSV loading

// Value or error: a matrix, or the first error with its 1-based line and column.
struct TestMatrixLoad {
  std::optional<TestMatrix> matrix;
  core::Diagnostic diagnostic;  // the error when `matrix` is empty
  std::string error;            // FormatDiagnostic(diagnostic): "FILE:LINE:COL: error: MESSAGE"
  int line = 0;
  int column = 0;
};

// Parses CSV `text` read from `file` (used in messages). Row 1: a corner cell, then the
// outcome names, optionally a column headed `cost`. Then one row per test: its name, one entry
// per outcome (1, -1 or 0) and its cost (a positive number) in the cost column. An optional
// row named `prior` gives positive outcome priors (its cost cell empty). Cells are trimmed;
// blank lines and lines starting with '#' are skipped; quoting is not supported. Reports
// ragged rows, bad entries, bad numbers, duplicate and empty names. CR, CRLF and a byte-order
// mark are read as text files are (core/text_file.h); at most kMaxTableFileBytes.
TestMatrixLoad ParseTestMatrix(std::string_view text, const std::string& file);

// Reads (core::ReadTextFile) and parses the test matrix at `path`.
TestMatrixLoad LoadTestMatrixFile(const std::string& path);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_TEST_MATRIX_H_
