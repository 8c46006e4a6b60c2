#include "recovery/test_matrix.h"

#include <cmath>
#include <set>
#include <utility>

#include "core/number_text.h"
#include "core/text_file.h"

namespace mend::recovery {
namespace {

struct Cell {
  std::string text;  // trimmed
  int column = 0;    // 1-based column of the cell's first character (after trimming)
};

struct Row {
  std::vector<Cell> cells;
  int line = 0;
  int end_column = 0;  // column just past the last character of the line
};

// Splits one line at commas, trimming each cell and remembering where it starts.
Row SplitRow(std::string_view line, int line_number) {
  Row row;
  row.line = line_number;
  row.end_column = static_cast<int>(line.size()) + 1;
  size_t start = 0;
  while (true) {
    size_t comma = line.find(',', start);
    size_t end = comma == std::string_view::npos ? line.size() : comma;
    size_t first = start, last = end;
    while (first < last && (line[first] == ' ' || line[first] == '\t')) ++first;
    while (last > first && (line[last - 1] == ' ' || line[last - 1] == '\t')) --last;
    row.cells.push_back(
        {std::string(line.substr(first, last - first)), static_cast<int>(first) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return row;
}

// The non-blank, non-comment lines of `text`, split into cells.
std::vector<Row> SplitRows(std::string_view text) {
  std::vector<Row> rows;
  int line_number = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t newline = text.find('\n', start);
    size_t end = newline == std::string_view::npos ? text.size() : newline;
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_number;
    size_t first = line.find_first_not_of(" \t");
    if (first != std::string_view::npos && line[first] != '#') {
      rows.push_back(SplitRow(line, line_number));
    }
    if (newline == std::string_view::npos) break;
    start = newline + 1;
  }
  return rows;
}

std::optional<double> ParsePositive(const std::string& text) {
  return core::ToNumber(text, 0, HUGE_VAL, /*open_lo=*/true).value;
}

using core::QuoteInput;

// Parses line by line, stopping at the first error.
class Parser {
 public:
  explicit Parser(const std::string& file) : file_(file) {}

  TestMatrixLoad Parse(std::string_view text);

 private:
  bool Fail(int line, int column, const std::string& message);
  bool ParseHeader(const Row& row);
  bool ParseTestRow(const Row& row);
  bool ParsePriorRow(const Row& row);

  std::string file_;
  TestMatrixLoad load_;
  TestMatrix matrix_;
  int cost_column_ = -1;            // index of the cost cell in a row, or -1
  std::vector<int> outcome_cells_;  // cell index of each outcome
  std::set<std::string> test_names_;
};

bool Parser::Fail(int line, int column, const std::string& message) {
  load_.line = line;
  load_.column = column;
  load_.diagnostic = core::MakeError(core::SourceLocation{file_, line, column}, message);
  load_.error = core::FormatDiagnostic(load_.diagnostic);
  return false;
}

// Names are printed and written to JSON: UTF-8 text without control bytes.
bool IsPrintable(const std::string& name) {
  return core::EscapeControlBytes(name) == name;
}

bool Parser::ParseHeader(const Row& row) {
  std::set<std::string> names;
  for (size_t i = 1; i < row.cells.size(); ++i) {
    const Cell& cell = row.cells[i];
    if (cell.text == "cost") {
      if (cost_column_ >= 0) return Fail(row.line, cell.column, "second 'cost' column");
      cost_column_ = static_cast<int>(i);
      continue;
    }
    if (cell.text.empty()) return Fail(row.line, cell.column, "empty outcome name");
    if (!IsPrintable(cell.text)) {
      return Fail(
          row.line, cell.column,
          "outcome name " + QuoteInput(cell.text) + " is not UTF-8 text without control bytes");
    }
    if (!names.insert(cell.text).second) {
      return Fail(row.line, cell.column, "duplicate outcome " + QuoteInput(cell.text));
    }
    matrix_.outcomes.push_back(cell.text);
    outcome_cells_.push_back(static_cast<int>(i));
  }
  if (matrix_.outcomes.empty()) {
    return Fail(row.line, row.end_column, "the first row names no outcomes");
  }
  matrix_.has_costs = cost_column_ >= 0;
  return true;
}

bool Parser::ParseTestRow(const Row& row) {
  const Cell& name = row.cells[0];
  if (name.text.empty()) return Fail(row.line, name.column, "empty test name");
  if (!IsPrintable(name.text)) {
    return Fail(row.line, name.column,
                "test name " + QuoteInput(name.text) + " is not UTF-8 text without control bytes");
  }
  if (!test_names_.insert(name.text).second) {
    return Fail(row.line, name.column, "duplicate test " + QuoteInput(name.text));
  }
  std::vector<int> entries;
  for (int index : outcome_cells_) {
    const Cell& cell = row.cells[index];
    if (cell.text == "1" || cell.text == "+1") {
      entries.push_back(1);
    } else if (cell.text == "-1") {
      entries.push_back(-1);
    } else if (cell.text == "0") {
      entries.push_back(0);
    } else {
      return Fail(row.line, cell.column,
                  "entry " + QuoteInput(cell.text) + " for test " + QuoteInput(name.text) +
                      " is not 1, -1 or 0");
    }
  }
  double cost = 1;
  if (cost_column_ >= 0) {
    const Cell& cell = row.cells[cost_column_];
    auto value = ParsePositive(cell.text);
    if (!value) {
      return Fail(row.line, cell.column,
                  "cost " + QuoteInput(cell.text) + " of test " + QuoteInput(name.text) +
                      " is not a positive number");
    }
    cost = *value;
  }
  matrix_.tests.push_back(name.text);
  matrix_.entries.push_back(std::move(entries));
  matrix_.costs.push_back(cost);
  return true;
}

bool Parser::ParsePriorRow(const Row& row) {
  if (matrix_.has_priors) return Fail(row.line, row.cells[0].column, "second 'prior' row");
  for (int index : outcome_cells_) {
    const Cell& cell = row.cells[index];
    auto value = ParsePositive(cell.text);
    if (!value) {
      return Fail(row.line, cell.column,
                  "prior " + QuoteInput(cell.text) + " is not a positive number");
    }
    matrix_.priors.push_back(*value);
  }
  if (cost_column_ >= 0 && !row.cells[cost_column_].text.empty()) {
    return Fail(row.line, row.cells[cost_column_].column, "the 'prior' row has no cost");
  }
  matrix_.has_priors = true;
  return true;
}

TestMatrixLoad Parser::Parse(std::string_view raw) {
  if (raw.size() > core::kMaxTableFileBytes) {
    Fail(1, 1, "the file is larger than the limit of " + core::ByteCount(core::kMaxTableFileBytes));
    return std::move(load_);
  }
  std::string storage;
  std::vector<Row> rows = SplitRows(core::PrepareText(raw, &storage));
  if (rows.empty()) {
    Fail(1, 1, "no header row (outcome names)");
    return std::move(load_);
  }
  if (!ParseHeader(rows[0])) return std::move(load_);
  const size_t width = rows[0].cells.size();
  for (size_t r = 1; r < rows.size(); ++r) {
    const Row& row = rows[r];
    if (row.cells.size() != width) {
      int column = row.cells.size() > width ? row.cells[width].column : row.end_column;
      Fail(row.line, column,
           "row has " + std::to_string(row.cells.size()) + " cells, the header has " +
               std::to_string(width));
      return std::move(load_);
    }
    bool ok = row.cells[0].text == "prior" ? ParsePriorRow(row) : ParseTestRow(row);
    if (!ok) return std::move(load_);
  }
  if (matrix_.tests.empty()) {
    Fail(rows.back().line, 1, "no test rows");
    return std::move(load_);
  }
  if (!matrix_.has_priors) matrix_.priors.assign(matrix_.outcomes.size(), 1.0);
  load_.matrix = std::move(matrix_);
  return std::move(load_);
}

}  // namespace

TestMatrix WithObjective(const TestMatrix& matrix, bool use_costs, bool use_priors) {
  TestMatrix result = matrix;
  if (!use_costs) result.costs.assign(result.tests.size(), 1.0);
  if (!use_priors) result.priors.assign(result.outcomes.size(), 1.0);
  return result;
}

TestMatrixLoad ParseTestMatrix(std::string_view text, const std::string& file) {
  return Parser(file).Parse(text);
}

TestMatrixLoad LoadTestMatrixFile(const std::string& path) {
  core::Parsed<std::string> text = core::ReadTextFile(path, core::kMaxTableFileBytes);
  if (text.ok()) return ParseTestMatrix(*text.value, path);
  TestMatrixLoad load;
  load.diagnostic = text.diagnostics.front();
  load.error = core::FormatDiagnostic(load.diagnostic);
  return load;
}

}  // namespace mend::recovery
