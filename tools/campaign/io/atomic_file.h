// Writing an output file so that it is either complete or absent: never half-written.
#ifndef MEND_TOOLS_CAMPAIGN_IO_ATOMIC_FILE_H_
#define MEND_TOOLS_CAMPAIGN_IO_ATOMIC_FILE_H_

#include <string>

namespace mend::campaign {

// Writes `contents` to a temporary file beside `path`, then renames it over `path`. Creates
// missing parent directories. A symbolic link to a regular file is written through (the file it
// names is replaced, the link stays); a FIFO, a device, a socket, a directory or a link to one
// of them, and a link to nothing, are refused. Throws UsageError (io/usage_error.h) naming the
// path and the reason when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// The file a write to `path` replaces: `path` itself when it is a regular file or missing, the
// regular file a symbolic link resolves to; throws UsageError for anything else (see above).
std::string OutputTarget(const std::string& path);

// The path that names standard output for --json.
inline constexpr const char* kStdout = "-";

// WriteFileAtomically, or `contents` on stdout when `path` is "-".
void WriteOutputFile(const std::string& path, const std::string& contents);

// Checks, before any work, that `path` can be written as a file ("-", stdout, always can): a
// regular file or none (OutputTarget), its parent a directory (or creatable) that may be
// written. Throws UsageError naming the path and the
// reason. Leaves nothing behind.
void CheckOutputFile(const std::string& path);

// Checks, before any work, that `path` is a directory, or can be created as one, that may be
// written. Throws UsageError naming `flag` (e.g. "--out"), the path and the reason. Leaves
// nothing behind.
void CheckOutputDir(const std::string& flag, const std::string& path);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_IO_ATOMIC_FILE_H_
