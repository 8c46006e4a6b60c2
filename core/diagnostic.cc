#include "core/diagnostic.h"

#include <algorithm>
#include <cstdio>
#include <tuple>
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

// The length of the valid UTF-8 character starting `text` (1..4), or 0 when it is not one.
std::size_t Utf8Length(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char first = byte(0);
  std::size_t length = 0;
  if (first < 0x80) return 1;
  if (first >= 0xc2 && first <= 0xdf) length = 2;
  if (first >= 0xe0 && first <= 0xef) length = 3;
  if (first >= 0xf0 && first <= 0xf4) length = 4;
  if (length == 0 || text.size() < length) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(i) & 0xc0) != 0x80) return 0;
  }
  // no overlong three- and four-byte forms, no surrogates, nothing above U+10FFFF
  if (first == 0xe0 && byte(1) < 0xa0) return 0;
  if (first == 0xed && byte(1) > 0x9f) return 0;
  if (first == 0xf0 && byte(1) < 0x90) return 0;
  if (first == 0xf4 && byte(1) > 0x8f) return 0;
  return length;
}

// Appends the character at the front of `text` to `out`, escaped; returns the bytes it used.
std::size_t AppendEscaped(std::string_view text, std::string* out) {
  const unsigned char c = static_cast<unsigned char>(text.front());
  if (c == '\n' || c == '\t' || c == '\r') {
    *out += c == '\n' ? "\\n" : c == '\t' ? "\\t" : "\\r";
    return 1;
  }
  const std::size_t length = Utf8Length(text);
  if (c < 0x20 || c == 0x7f || length == 0) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", c);
    *out += hex;
    return 1;
  }
  out->append(text.substr(0, length));
  return length;
}

// `text` escaped, cut after `max_bytes` bytes of it with "...".
std::string EscapeAndCut(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size() && i < max_bytes) i += AppendEscaped(text.substr(i), &out);
  if (i < text.size()) out += "...";
  return out;
}

}  // namespace

Diagnostic MakeError(const SourceLocation& location, std::string message) {
  return Diagnostic{location, DiagnosticSeverity::kError, std::move(message)};
}

std::string FormatDiagnostic(const Diagnostic& diagnostic) {
  const SourceLocation& at = diagnostic.location;
  std::string text = at.file.empty() ? "<input>" : EscapeControlBytes(at.file);
  if (at.line > 0) {
    text += ":" + std::to_string(at.line);
    if (at.column > 0) text += ":" + std::to_string(at.column);
  }
  text += ": ";
  text += SeverityName(diagnostic.severity);
  text += ": ";
  text += EscapeAndCut(diagnostic.message, kMaxMessageBytes);
  return text;
}

bool HasErrors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == DiagnosticSeverity::kError; });
}

std::size_t CountErrors(const std::vector<Diagnostic>& diagnostics) {
  return static_cast<std::size_t>(
      std::count_if(diagnostics.begin(), diagnostics.end(),
                    [](const Diagnostic& d) { return d.severity == DiagnosticSeverity::kError; }));
}

std::string EscapeControlBytes(std::string_view text) {
  return EscapeAndCut(text, text.size());
}

std::string EscapeInput(std::string_view text, std::size_t max_bytes) {
  return EscapeAndCut(text, max_bytes);
}

std::string QuoteInput(std::string_view text) {
  return "'" + EscapeAndCut(text, kMaxQuotedBytes) + "'";
}

void DiagnosticSink::Add(Diagnostic diagnostic) {
  if (diagnostic.severity == DiagnosticSeverity::kError) {
    if (full()) return;
    ++errors_;
  }
  out_->push_back(std::move(diagnostic));
}

void DiagnosticSink::Finish() {
  if (finished_) return;
  finished_ = true;
  std::stable_sort(out_->begin() + static_cast<std::ptrdiff_t>(base_), out_->end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     return std::tie(a.location.file, a.location.line, a.location.column) <
                            std::tie(b.location.file, b.location.line, b.location.column);
                   });
  if (!full()) return;
  Diagnostic note =
      MakeError(SourceLocation{file_, 0, 0}, "too many errors (" + std::to_string(max_errors_) +
                                                 "); the rest of the file is not checked");
  note.severity = DiagnosticSeverity::kNote;
  out_->push_back(std::move(note));
}

std::string FormatDiagnostics(const std::vector<Diagnostic>& diagnostics, std::size_t max_shown) {
  std::string text;
  const std::size_t shown = std::min(max_shown, diagnostics.size());
  for (std::size_t i = 0; i < shown; ++i) text += FormatDiagnostic(diagnostics[i]) + "\n";
  if (shown == diagnostics.size()) return text;
  std::size_t errors = 0;
  for (std::size_t i = shown; i < diagnostics.size(); ++i) {
    errors += diagnostics[i].severity == DiagnosticSeverity::kError;
  }
  const std::size_t others = diagnostics.size() - shown - errors;
  text += std::to_string(errors) + (errors == 1 ? " more error" : " more errors");
  if (others > 0) text += " and " + std::to_string(others) + (others == 1 ? " note" : " notes");
  return text + " not shown\n";
}

}  // namespace mend::core
