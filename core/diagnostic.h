// Diagnostics for untrusted input files: `file:line:col: error: message`, collected, not thrown.
// Every parser reports through a DiagnosticSink (at most kMaxErrorsPerFile errors a file), quotes
// what it echoes from its input with QuoteInput (control bytes escaped, long tokens cut), and is
// printed with FormatDiagnostics (at most kMaxPrintedDiagnostics lines, then "N more").
#ifndef MEND_CORE_DIAGNOSTIC_H_
#define MEND_CORE_DIAGNOSTIC_H_

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mend::core {

//---------------------------------------------------------------------------------------------
// Diagnostics

// Where something was written: a file and a 1-based line and column (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

enum class DiagnosticSeverity { kError, kWarning, kNote };

struct Diagnostic {
  SourceLocation location;
  DiagnosticSeverity severity = DiagnosticSeverity::kError;
  std::string message;
};

// An error diagnostic at `location`.
Diagnostic MakeError(const SourceLocation& location, std::string message);

// `file:line:col: error: message` (the line and column are left out when unknown). Control
// bytes and invalid UTF-8 in the file name and message are escaped, and a message longer than
// kMaxMessageBytes is cut, so that nothing read from a file reaches the terminal raw.
std::string FormatDiagnostic(const Diagnostic& diagnostic);

// True when any diagnostic is an error (warnings and notes do not stop a load).
bool HasErrors(const std::vector<Diagnostic>& diagnostics);

// The number of errors among `diagnostics`.
std::size_t CountErrors(const std::vector<Diagnostic>& diagnostics);

// Value-or-error: `value` is set only when the input had no error; `diagnostics` holds every
// message found, in file order.
template <typename T>
struct Parsed {
  std::optional<T> value;
  std::vector<Diagnostic> diagnostics;

  bool ok() const { return value.has_value(); }
};

//---------------------------------------------------------------------------------------------
// Limits

// The most errors one file reports; its parser stops there, with a note saying so.
inline constexpr std::size_t kMaxErrorsPerFile = 100;
// The most diagnostics FormatDiagnostics prints before one line "N more errors not shown".
inline constexpr std::size_t kMaxPrintedDiagnostics = 20;
// The most bytes of input QuoteInput echoes; longer tokens end in "...".
inline constexpr std::size_t kMaxQuotedBytes = 64;
// The most bytes of a formatted message.
inline constexpr std::size_t kMaxMessageBytes = 1024;

//---------------------------------------------------------------------------------------------
// Echoing input

// `text` with each control byte (and DEL, and each byte that is not part of valid UTF-8)
// written as \n, \t, \r or \xHH, and a backslash as itself.
std::string EscapeControlBytes(std::string_view text);

// EscapeControlBytes of `text` cut after `max_bytes` bytes of it (at a character boundary),
// with "..." when cut: for text from a file that is shown without quotes.
std::string EscapeInput(std::string_view text, std::size_t max_bytes);

// 'text' in single quotes for a message: escaped (EscapeControlBytes) and cut after
// kMaxQuotedBytes bytes of input (at a character boundary) with "..." before the closing quote.
std::string QuoteInput(std::string_view text);

//---------------------------------------------------------------------------------------------
// Collecting

// Where a parser reports. Errors past `max_errors` are dropped and the parser is told to stop
// (full()); Finish() then adds one note saying where checking stopped.
class DiagnosticSink {
 public:
  DiagnosticSink(std::vector<Diagnostic>* out, std::string file,
                 std::size_t max_errors = kMaxErrorsPerFile)
      : out_(out), base_(out->size()), file_(std::move(file)), max_errors_(max_errors) {}

  // Adds `diagnostic` unless the sink is full and it is an error.
  void Add(Diagnostic diagnostic);
  // Adds an error at `at`.
  void Error(const SourceLocation& at, std::string message) {
    Add(MakeError(at, std::move(message)));
  }
  // True once `max_errors` errors were added: the parser should stop reading.
  bool full() const { return errors_ >= max_errors_; }
  std::size_t errors() const { return errors_; }
  // Sorts the diagnostics this sink added by line and column (stable: equal places keep their
  // order); then, when full, adds the note "too many errors ...; the rest is not checked".
  void Finish();

 private:
  std::vector<Diagnostic>* out_;
  std::size_t base_;  // where this sink's diagnostics start in `out_`
  std::string file_;
  std::size_t max_errors_;
  std::size_t errors_ = 0;
  bool finished_ = false;
};

//---------------------------------------------------------------------------------------------
// Printing

// Each diagnostic formatted on its own line, `file:line:col: error: message\n`: the first
// `max_shown`, then one line "N more errors not shown".
std::string FormatDiagnostics(const std::vector<Diagnostic>& diagnostics,
                              std::size_t max_shown = kMaxPrintedDiagnostics);

}  // namespace mend::core

#endif  // MEND_CORE_DIAGNOSTIC_H_
