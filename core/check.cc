#include "core/check.h"

#include "core/knowledge_loader.h"

namespace mend::core {

std::vector<Diagnostic> CheckFiles(const std::vector<std::string>& paths) {
  return LoadKnowledgeFiles(paths, /*require_kb=*/false).diagnostics;
}

std::string FormatDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) text += FormatDiagnostic(d) + "\n";
  return text;
}

}  // namespace mend::core
