// Where the mend binary finds its model and knowledge files, from any working directory.
#ifndef MEND_TOOLS_CAMPAIGN_IO_DATA_DIR_H_
#define MEND_TOOLS_CAMPAIGN_IO_DATA_DIR_H_

#include <filesystem>
#include <string>

#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {

// The data directory (the one holding mjcf/ and core/knowledge/), searched in this order:
// `flag` (--data-dir) if not empty; the MEND_DATA_DIR environment variable; the install
// location next to the binary (<prefix>/share/mend); the source tree the binary was built
// from. Throws UsageError saying what was tried when none holds mjcf/jpl_robot.xml.
std::filesystem::path FindDataDir(const std::string& flag);

// `file` as given if it exists or is absolute, else resolved against `data_dir`.
std::filesystem::path ResolveDataFile(const std::filesystem::path& data_dir,
                                      const std::string& file);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_IO_DATA_DIR_H_
