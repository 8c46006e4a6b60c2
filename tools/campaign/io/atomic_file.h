// Writing an output file so that it is either complete or absent: never half-written.
#ifndef MEND_TOOLS_CAMPAIGN_IO_ATOMIC_FILE_H_
#define MEND_TOOLS_CAMPAIGN_IO_ATOMIC_FILE_H_

#include <string>

namespace mend::campaign {

// Writes `contents` to a temporary file beside `path`, then renames it over `path`. Creates
// missing parent directories. Throws UsageError (tools/campaign/io/data_dir.h) naming the path and
// the reason when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Checks, before any work, that `path` can be written as a file: not a directory, its parent a
// directory (or creatable) that may be written. Throws UsageError naming the path and the
// reason. Leaves nothing behind.
void CheckOutputFile(const std::string& path);

// Checks, before any work, that `path` is a directory, or can be created as one, that may be
// written. Throws UsageError naming `flag` (e.g. "--out"), the path and the reason. Leaves
// nothing behind.
void CheckOutputDir(const std::string& flag, const std::string& path);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_IO_ATOMIC_FILE_H_
