// One writer per campaign directory: an exclusive flock(2) on the directory itself, held for the
// life of the object. The kernel drops it when the process dies (a SIGKILL leaves nothing
// stale), and no lock file is needed to take it; the holder's pid is written to DIR/.mend-lock
// while it holds the lock, so that a refused writer can name it (a killed holder's file is
// stale but harmless: the lock is gone with it, and the next holder writes its own pid).
#ifndef MEND_TOOLS_CAMPAIGN_IO_DIR_LOCK_H_
#define MEND_TOOLS_CAMPAIGN_IO_DIR_LOCK_H_

#include <string>

namespace mend::campaign {

// The file in a locked directory that names the writer's pid.
inline constexpr const char* kLockFileName = ".mend-lock";

class DirectoryLock {
 public:
  // Locks the existing directory `dir` at once, or throws UsageError "FLAG DIR: another mend
  // (pid N) is writing this campaign; ..." when a writer holds it. Writes nothing: call
  // WritePidFile() once the directory is known to be the campaign's.
  DirectoryLock(const std::string& flag, const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  // Writes this process's pid to DIR/.mend-lock (for the message of a refused writer); call
  // it holding the lock.
  static void WritePidFile(const std::string& dir);

 private:
  std::string dir_;
  int fd_ = -1;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_IO_DIR_LOCK_H_
