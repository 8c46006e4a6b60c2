// Diagnostics for untrusted input files: `file:line:col: error: message`, collected, not thrown.
#ifndef MEND_CORE_DIAGNOSTIC_H_
#define MEND_CORE_DIAGNOSTIC_H_

#include <optional>
#include <string>
#include <vector>

namespace mend::core {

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

// `file:line:col: error: message` (the line and column are left out when unknown).
std::string FormatDiagnostic(const Diagnostic& diagnostic);

// True when any diagnostic is an error (warnings and notes do not stop a load).
bool HasErrors(const std::vector<Diagnostic>& diagnostics);

// Value-or-error: `value` is set only when the input had no error; `diagnostics` holds every
// message found, in file order.
template <typename T>
struct Parsed {
  std::optional<T> value;
  std::vector<Diagnostic> diagnostics;

  bool ok() const { return value.has_value(); }
};

}  // namespace mend::core

#endif  // MEND_CORE_DIAGNOSTIC_H_
