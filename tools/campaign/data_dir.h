// Where the mend binary finds its model and knowledge files, from any working directory.
#ifndef MEND_TOOLS_CAMPAIGN_DATA_DIR_H_
#define MEND_TOOLS_CAMPAIGN_DATA_DIR_H_

#include <filesystem>
#include <stdexcept>
#include <string>

namespace mend::campaign {

// Bad input the CLI reports with exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input already said as diagnostics (`file:line: error: ...` lines, core/diagnostic.h):
// the CLI prints what() as it is, without its "mend: error: " prefix, and exits 2.
class DiagnosticsError : public UsageError {
 public:
  using UsageError::UsageError;
};

// The data directory (the one holding mjcf/ and core/knowledge/), searched in this order:
// `flag` (--data-dir) if not empty; the MEND_DATA_DIR environment variable; the install
// location next to the binary (<prefix>/share/mend); the source tree the binary was built
// from. Throws UsageError saying what was tried when none holds mjcf/jpl_robot.xml.
std::filesystem::path FindDataDir(const std::string& flag);

// `file` as given if it exists or is absolute, else resolved against `data_dir`.
std::filesystem::path ResolveDataFile(const std::filesystem::path& data_dir,
                                      const std::string& file);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_DATA_DIR_H_
