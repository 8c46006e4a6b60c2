#include "tools/campaign/io/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/text_file.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {
namespace {

// The pid in DIR/.mend-lock, or "" when it cannot be read (the writer has not written it yet).
std::string HolderPid(const std::string& dir) {
  core::Parsed<std::string> text =
      core::ReadTextFile(dir + "/" + kLockFileName, 64, core::TextMode::kBytes);
  if (!text.ok()) return "";
  std::string pid = *text.value;
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.find_first_not_of("0123456789") == std::string::npos ? pid : "";
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& flag, const std::string& dir) : dir_(dir) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    throw UsageError(flag + " " + dir +
                     ": cannot open the directory to lock it: " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int error = errno;
  ::close(fd_);
  fd_ = -1;
  if (error != EWOULDBLOCK) {
    throw UsageError(flag + " " + dir + ": cannot lock the directory: " + std::strerror(error));
  }
  const std::string pid = HolderPid(dir);
  throw UsageError(flag + " " + dir + ": another mend" + (pid.empty() ? "" : " (pid " + pid + ")") +
                   " is writing this campaign; wait for it to finish, or choose another "
                   "directory");
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

void DirectoryLock::WritePidFile(const std::string& dir) {
  WriteFileAtomically(dir + "/" + kLockFileName, std::to_string(::getpid()) + "\n");
}

}  // namespace mend::campaign
