#include "core/check.h"

#include <iterator>

#include "core/kb/kb_parser.h"

namespace mend::core {

Parsed<Knowledge> CheckTexts(const std::vector<SourceText>& files,
                             const std::string& reference_kb) {
  bool have_kb = false;
  for (const SourceText& file : files) have_kb = have_kb || file.path.ends_with(".kb");
  if (have_kb || reference_kb.empty()) return LoadKnowledgeTexts(files, /*require_kb=*/false);
  // the reference's own errors are reported: it is an input of this check too
  Parsed<KnowledgeBase> reference = LoadKnowledgeBaseFile(reference_kb);
  if (!reference.ok()) {
    Parsed<Knowledge> failed;
    failed.diagnostics = std::move(reference.diagnostics);
    return failed;
  }
  Parsed<Knowledge> checked = LoadKnowledgeTexts(files, /*require_kb=*/false, &*reference.value);
  return checked;
}

std::vector<Diagnostic> CheckFiles(const std::vector<std::string>& paths,
                                   const std::string& reference_kb) {
  std::vector<Diagnostic> diagnostics;
  const std::vector<SourceText> files = ReadKnowledgeFiles(paths, &diagnostics);
  if (files.empty() && !paths.empty()) return diagnostics;  // none could be read: said above
  Parsed<Knowledge> checked = CheckTexts(files, reference_kb);
  diagnostics.insert(diagnostics.end(), std::make_move_iterator(checked.diagnostics.begin()),
                     std::make_move_iterator(checked.diagnostics.end()));
  return diagnostics;
}

}  // namespace mend::core
