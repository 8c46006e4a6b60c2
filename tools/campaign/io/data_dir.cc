#include "tools/campaign/io/data_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <vector>

namespace mend::campaign {
namespace {

namespace fs = std::filesystem;

bool HoldsData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "mjcf" / "jpl_robot.xml", ec);
}

fs::path ExecutableDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

fs::path FindDataDir(const std::string& flag) {
  if (!flag.empty()) {
    if (HoldsData(flag)) return fs::absolute(flag);
    throw UsageError("--data-dir " + flag + ": no mjcf/jpl_robot.xml there");
  }
  if (const char* env = std::getenv("MEND_DATA_DIR"); env != nullptr && *env != '\0') {
    if (HoldsData(env)) return fs::absolute(env);
    throw UsageError(std::string("MEND_DATA_DIR=") + env + ": no mjcf/jpl_robot.xml there");
  }
  std::vector<fs::path> tried;
  fs::path exe_dir = ExecutableDir();
  if (!exe_dir.empty()) tried.push_back(exe_dir.parent_path() / "share" / "mend");
  tried.push_back(MEND_SOURCE_DATA_DIR);
  for (const fs::path& dir : tried) {
    if (HoldsData(dir)) return dir;
  }
  std::string message = "cannot find the model files (mjcf/jpl_robot.xml); tried";
  for (const fs::path& dir : tried) message += " " + dir.string();
  throw UsageError(message + "; pass --data-dir DIR or set MEND_DATA_DIR");
}

fs::path ResolveDataFile(const fs::path& data_dir, const std::string& file) {
  fs::path path(file);
  std::error_code ec;
  if (path.is_absolute()) return path;
  if (fs::exists(path, ec)) return fs::absolute(path);
  return data_dir / path;
}

}  // namespace mend::campaign
