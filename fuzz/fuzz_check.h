// What every parser's fuzz target checks beyond "no crash": a value exactly when there is no
// error, at most kMaxErrorsPerFile errors, and every formatted message printable.
#ifndef MEND_FUZZ_FUZZ_CHECK_H_
#define MEND_FUZZ_FUZZ_CHECK_H_

#include <cstdlib>
#include <vector>

#include "core/diagnostic.h"

namespace mend::fuzz {

inline void CheckDiagnostics(bool ok, const std::vector<core::Diagnostic>& diagnostics) {
  if (ok == core::HasErrors(diagnostics)) std::abort();
  if (core::CountErrors(diagnostics) > core::kMaxErrorsPerFile) std::abort();
  for (const core::Diagnostic& d : diagnostics) {
    const std::string line = core::FormatDiagnostic(d);
    if (line.size() > core::kMaxMessageBytes * 4 + d.location.file.size() * 4 + 64) std::abort();
    for (char c : line) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) std::abort();
    }
  }
}

}  // namespace mend::fuzz

#endif  // MEND_FUZZ_FUZZ_CHECK_H_
