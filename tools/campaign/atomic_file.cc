#include "tools/campaign/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tools/campaign/data_dir.h"

namespace mend::campaign {

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  if (ec) throw UsageError("cannot write " + path + ": " + ec.message());
  const fs::path temp = target.string() + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw UsageError("cannot write " + path + ": " + std::strerror(errno));
    out << contents;
    out.flush();
    if (!out) {
      fs::remove(temp, ec);
      throw UsageError("cannot write " + path + ": write failed");
    }
  }
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw UsageError("cannot write " + path + ": " + ec.message());
  }
}

void CheckOutputFile(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path file(path);
  if (fs::is_directory(file)) throw UsageError("cannot write " + path + ": it is a directory");
  fs::path parent = file.parent_path();
  while (!parent.empty() && !fs::exists(parent)) parent = parent.parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw UsageError("cannot write " + path + ": " + parent.string() + " is not a directory");
  }
}

}  // namespace mend::campaign
