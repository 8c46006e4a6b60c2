#include "tools/campaign/io/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {

namespace {

// What `mode` (stat's st_mode) is, for a refusal: "a FIFO (named pipe)", "a device", ...
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string OutputTarget(const std::string& path) {
  namespace fs = std::filesystem;
  struct stat link, target;
  if (::lstat(path.c_str(), &link) != 0) return path;  // a new file
  const bool symlink = S_ISLNK(link.st_mode);
  if (::stat(path.c_str(), &target) != 0) {
    throw UsageError("cannot write " + path +
                     ": it is a symbolic link to nothing; mend writes through a link only to an "
                     "existing regular file");
  }
  if (!S_ISREG(target.st_mode)) {
    throw UsageError("cannot write " + path + ": it is " + (symlink ? "a link to " : "") +
                     KindOf(target.st_mode) + "; mend writes only regular files" +
                     (S_ISDIR(target.st_mode) ? "" : " (--json - writes to stdout)"));
  }
  if (!symlink) return path;
  std::error_code ec;
  const fs::path resolved = fs::canonical(path, ec);  // written through: the link stays
  if (ec) throw UsageError("cannot write " + path + ": " + ec.message());
  return resolved.string();
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path target(OutputTarget(path));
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

namespace {

// Why nothing can be created below `path` ("" when something can): its nearest existing
// ancestor (or itself) must be a directory this process may write.
std::string CannotCreateBelow(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path existing = path;
  while (!existing.empty() && !fs::exists(existing, ec)) existing = existing.parent_path();
  if (existing.empty()) existing = ".";
  if (!fs::is_directory(existing, ec)) return existing.string() + " is not a directory";
  // access() says yes to root everywhere (even in /proc): try, with a directory removed at once
  std::string probe = (existing / ".mend-probe-XXXXXX").string();
  if (::access(existing.c_str(), W_OK | X_OK) != 0 || ::mkdtemp(probe.data()) == nullptr) {
    return existing.string() + " is not writable: " + std::strerror(errno);
  }
  ::rmdir(probe.c_str());
  return "";
}

}  // namespace

void CheckOutputFile(const std::string& path) {
  namespace fs = std::filesystem;
  if (path == kStdout) return;
  const fs::path file(OutputTarget(path));
  const std::string problem = CannotCreateBelow(file.parent_path());
  if (!problem.empty()) throw UsageError("cannot write " + path + ": " + problem);
}

void WriteOutputFile(const std::string& path, const std::string& contents) {
  if (path != kStdout) return WriteFileAtomically(path, contents);
  std::cout << contents << std::flush;
  if (!std::cout) throw UsageError("cannot write to stdout");
}

void CheckOutputDir(const std::string& flag, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw UsageError(flag + ": give a directory");
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
    throw UsageError(flag + " " + path + ": exists and is not a directory");
  }
  const std::string problem = CannotCreateBelow(path);
  if (!problem.empty()) throw UsageError(flag + " " + path + ": cannot create it: " + problem);
}

}  // namespace mend::campaign
