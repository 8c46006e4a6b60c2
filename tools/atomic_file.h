// Writing an output file so that it is either complete or absent: never half-written.
#ifndef MEND_TOOLS_ATOMIC_FILE_H_
#define MEND_TOOLS_ATOMIC_FILE_H_

#include <string>

namespace mend::tools {

// Writes `contents` to a temporary file beside `path`, then renames it over `path`. Creates
// missing parent directories. Throws UsageError (tools/data_dir.h) naming the path and the
// reason when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace mend::tools

#endif  // MEND_TOOLS_ATOMIC_FILE_H_
