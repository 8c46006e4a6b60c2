// The library side of `mend check FILE...`: validate knowledge and plan files without running
// anything. The CLI prints FormatDiagnostic(d) (core/diagnostic.h) for each and exits 2 when
// HasErrors(...) is true.
#ifndef MEND_CORE_CHECK_H_
#define MEND_CORE_CHECK_H_

#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace mend::core {

// Every diagnostic of the .kb and .plan files at `paths`, checked together (plans against the
// actions of the kb files, the kb's corrective steps against the plans). A set without a .kb
// file is checked alone and gets a note that steps were not checked against actions.
std::vector<Diagnostic> CheckFiles(const std::vector<std::string>& paths);

// Each diagnostic formatted on its own line, `file:line:col: error: message\n`.
std::string FormatDiagnostics(const std::vector<Diagnostic>& diagnostics);

}  // namespace mend::core

#endif  // MEND_CORE_CHECK_H_
