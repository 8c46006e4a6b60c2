#include "core/diagnostic.h"

#include <algorithm>
#include <utility>

namespace mend::core {
namespace {

const char* SeverityName(DiagnosticSeverity severity) {
  switch (severity) {
    case DiagnosticSeverity::kError:
      return "error";
    case DiagnosticSeverity::kWarning:
      return "warning";
    case DiagnosticSeverity::kNote:
      return "note";
  }
  return "error";
}

}  // namespace

Diagnostic MakeError(const SourceLocation& location, std::string message) {
  return Diagnostic{location, DiagnosticSeverity::kError, std::move(message)};
}

std::string FormatDiagnostic(const Diagnostic& diagnostic) {
  const SourceLocation& at = diagnostic.location;
  std::string text = at.file.empty() ? "<input>" : at.file;
  if (at.line > 0) {
    text += ":" + std::to_string(at.line);
    if (at.column > 0) text += ":" + std::to_string(at.column);
  }
  text += ": ";
  text += SeverityName(diagnostic.severity);
  text += ": ";
  text += diagnostic.message;
  return text;
}

bool HasErrors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == DiagnosticSeverity::kError; });
}

}  // namespace mend::core
