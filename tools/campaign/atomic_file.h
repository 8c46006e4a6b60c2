// Writing an output file so that it is either complete or absent: never half-written.
#ifndef MEND_TOOLS_CAMPAIGN_ATOMIC_FILE_H_
#define MEND_TOOLS_CAMPAIGN_ATOMIC_FILE_H_

#include <string>

namespace mend::campaign {

// Writes `contents` to a temporary file beside `path`, then renames it over `path`. Creates
// missing parent directories. Throws UsageError (tools/data_dir.h) naming the path and the
// reason when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Checks, before any work, that `path` can be written as a file: not a directory, its parent a
// directory (or creatable). Throws UsageError naming the path and the reason. Creates nothing.
void CheckOutputFile(const std::string& path);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_ATOMIC_FILE_H_
