#include "tools/campaign/runner/campaign_dir.h"

#include <filesystem>
#include <system_error>

#include "core/diagnostic.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {
namespace fs = std::filesystem;

namespace {

// The first entry of `dir` (by name, so that the message is the same on every run), or "".
std::string FirstEntry(const fs::path& dir) {
  std::error_code ec;
  std::string first;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (first.empty() || name < first) first = name;
  }
  return first;
}

// Refuses `dir` unless it is missing, empty or a campaign's.
void CheckOwnership(const std::string& flag, const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) {
    throw UsageError(flag + " " + dir + ": exists and is not a directory");
  }
  if (IsCampaignDir(dir)) return;
  const std::string entry = FirstEntry(dir);
  if (entry.empty()) return;
  throw UsageError(flag + " " + dir + ": holds files that are not a mend campaign's (" +
                   core::QuoteInput(entry) +
                   ", ...); mend writes only into an empty directory or one it made: choose "
                   "another directory");
}

// Removes `path` when it is a regular file (never a directory, never through a link).
void RemoveFile(const fs::path& path) {
  std::error_code ec;
  if (fs::is_regular_file(fs::symlink_status(path, ec))) fs::remove(path, ec);
}

// Removes the regular files of `dir` whose names end in one of `suffixes`, then `dir` if empty.
void RemoveMatching(const fs::path& dir, std::initializer_list<std::string_view> suffixes) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) return;
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    for (std::string_view suffix : suffixes) {
      if (name.size() >= suffix.size() && name.ends_with(suffix)) doomed.push_back(entry.path());
    }
  }
  for (const fs::path& path : doomed) RemoveFile(path);
  if (fs::is_empty(dir, ec) && !ec) fs::remove(dir, ec);
}

}  // namespace

bool IsCampaignDir(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / kMarkerFileName, ec) ||
         fs::is_regular_file(fs::path(dir) / "provenance.json", ec);
}

CampaignDirClaim::CampaignDirClaim(std::unique_ptr<DirectoryLock> lock, std::string dir,
                                   bool created, bool marked, bool pid_written)
    : lock_(std::move(lock)),
      dir_(std::move(dir)),
      created_(created),
      marked_(marked),
      pid_written_(pid_written) {}

CampaignDirClaim::~CampaignDirClaim() {
  if (!lock_) return;
  std::error_code ec;
  if (!keep_) {
    if (marked_) fs::remove(fs::path(dir_) / kMarkerFileName, ec);
  }
  if (pid_written_) fs::remove(fs::path(dir_) / kLockFileName, ec);  // the holder leaves
  lock_.reset();
  if (!keep_ && created_) fs::remove(dir_, ec);  // only when empty
}

std::unique_ptr<CampaignDirClaim> ClaimCampaignDir(const std::string& flag, const std::string& dir,
                                                   Claim claim) {
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (claim != Claim::kCreate) {
    if (!exists) throw UsageError(flag + " " + dir + ": no such directory");
    if (!fs::is_directory(dir, ec)) throw UsageError(flag + " " + dir + ": is not a directory");
    if (claim == Claim::kLockOnly) {
      auto claimed = std::make_unique<CampaignDirClaim>(std::make_unique<DirectoryLock>(flag, dir),
                                                        dir, false, false, true);
      DirectoryLock::WritePidFile(dir);
      return claimed;
    }
    if (!IsCampaignDir(dir)) {
      throw UsageError(flag + " " + dir + ": holds no campaign (no " + kMarkerFileName + ")");
    }
  }
  CheckOwnership(flag, dir);
  if (!exists) {
    fs::create_directories(dir, ec);
    if (ec) throw UsageError(flag + " " + dir + ": cannot create the directory: " + ec.message());
  }
  auto claimed = std::make_unique<CampaignDirClaim>(std::make_unique<DirectoryLock>(flag, dir), dir,
                                                    !exists, !IsCampaignDir(dir), true);
  CheckOwnership(flag, dir);  // again, now that no other writer is inside
  if (!IsCampaignDir(dir)) MarkCampaignDir(dir);
  DirectoryLock::WritePidFile(dir);
  return claimed;
}

void MarkCampaignDir(const std::string& dir) {
  WriteFileAtomically(dir + "/" + kMarkerFileName,
                      "This directory is a mend campaign's. mend writes here only the files it "
                      "names (tools/campaign/runner/campaign_dir.h) and deletes nothing else.\n");
}

void RemoveOwnOutputs(const std::string& dir) {
  for (const char* name :
       {"summary.json", "report.html", "results.jsonl", "timing.jsonl", "shard.txt"}) {
    RemoveFile(fs::path(dir) / name);
  }
  RemovePictures(dir);
}

void RemovePictures(const std::string& dir) {
  RemoveMatching(fs::path(dir) / "trees", {".dot", ".svg"});
  RemoveMatching(fs::path(dir) / "snapshots", {"-overview.png", "-closeup.png", "index.json"});
}

}  // namespace mend::campaign
