// A campaign directory belongs to mend: mend writes only into a directory that is empty or that
// it marked as a campaign's (DIR/.mend-campaign, its first write), deletes there only the files
// it names, and lets one writer at a time in (io/dir_lock.h). A run, a resume, a merge and a
// report claim the directory for their whole life; readers (a merge's shards) claim nothing.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_DIR_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_DIR_H_

#include <memory>
#include <string>

#include "tools/campaign/io/dir_lock.h"

namespace mend::campaign {

// The marker: written first into a new campaign directory, before config.toml.
inline constexpr const char* kMarkerFileName = ".mend-campaign";

// Whether `dir` holds the marker (or, from a mend older than the marker, a provenance.json).
bool IsCampaignDir(const std::string& dir);

// What a writer needs of its directory.
enum class Claim {
  kCreate,    // a new campaign: an empty or missing directory, or a campaign's (created if missing)
  kExisting,  // --resume: a campaign's directory that exists
  kLockOnly,  // report: an existing directory (it writes DIR/report.html only), locked
};

// A writer's hold on its directory: the lock, and what claiming it wrote. The lock's pid file
// is removed when the claim ends; the directory and the marker too when it ends before Keep()
// (a refused run leaves the directory as it found it).
class CampaignDirClaim {
 public:
  // `created`, `marked`: what claiming wrote (undone unless kept); `pid_written`: the pid file
  // (removed at the end).
  CampaignDirClaim(std::unique_ptr<DirectoryLock> lock, std::string dir, bool created, bool marked,
                   bool pid_written);
  ~CampaignDirClaim();
  CampaignDirClaim(const CampaignDirClaim&) = delete;
  CampaignDirClaim& operator=(const CampaignDirClaim&) = delete;

  // The run has written its first files: keep the directory whatever happens next.
  void Keep() { keep_ = true; }

 private:
  std::unique_ptr<DirectoryLock> lock_;
  std::string dir_;
  bool created_, marked_, pid_written_, keep_ = false;
};

// Claims `dir` for a writer (`flag` names it in messages: "--out", "report"): refuses, as
// UsageError and before anything is written, a path that is not a directory, a directory that
// holds files but is not a campaign's (nothing of the user's is touched), and one another
// writer holds; creates it when missing (kCreate), locks it, marks it (kCreate) and writes the
// lock's pid. Hold the claim for as long as the directory is written.
std::unique_ptr<CampaignDirClaim> ClaimCampaignDir(const std::string& flag, const std::string& dir,
                                                   Claim claim);

// Writes the marker (the first write of a new campaign).
void MarkCampaignDir(const std::string& dir);

// Removes the outputs of an earlier run that a new run writes again: summary.json,
// report.html, results.jsonl, timing.jsonl, shard.txt and the pictures (RemovePictures).
void RemoveOwnOutputs(const std::string& dir);

// Removes the failure trees and snapshots mend wrote: trees/*.dot and *.svg,
// snapshots/*-overview.png,
// *-closeup.png and index.json, each a regular file, then trees/ and snapshots/ if that left them
// empty. Anything else there (a user's file, a folder) stays.
void RemovePictures(const std::string& dir);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_CAMPAIGN_DIR_H_
