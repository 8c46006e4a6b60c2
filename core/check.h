// The library side of `mend check FILE...`: validate knowledge and plan files without running
// anything. The CLI prints FormatDiagnostics(d) (core/diagnostic.h) and exits 2 when
// HasErrors(...) is true.
#ifndef MEND_CORE_CHECK_H_
#define MEND_CORE_CHECK_H_

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/knowledge_loader.h"
#include "core/text_file.h"

namespace mend::core {

// Every diagnostic of the .kb and .plan files at `paths`, checked together (plans against the
// actions of the kb files, the kb's corrective steps against the plans). A set without a .kb
// file is checked against the actions of `reference_kb` when one is named (its own diagnostics
// are reported, its steps are not checked against the plans), else alone with a note that steps
// were not checked against actions.
std::vector<Diagnostic> CheckFiles(const std::vector<std::string>& paths,
                                   const std::string& reference_kb = "");

// As CheckFiles, for files already read (ReadTextFile); also returns the knowledge when valid.
Parsed<Knowledge> CheckTexts(const std::vector<SourceText>& files,
                             const std::string& reference_kb = "");

}  // namespace mend::core

#endif  // MEND_CORE_CHECK_H_
