#include "tools/campaign/runner/campaign_runner.h"

#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>

#include "tools/campaign/external/policy_connection.h"
#include "tools/campaign/runner/campaign_files.h"
#include "tools/campaign/runner/campaign_trial.h"
#include "tools/campaign/runner/indexed_runner.h"
#include "tools/campaign/runner/provenance.h"

namespace mend::campaign {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// Writes completed records in item order: a record waits until every earlier one is written.
class OrderedWriter {
 public:
  OrderedWriter(RecordWriter* writer, int first) : writer_(writer), next_(first) {}

  // Keeps item `index`'s record and writes every record now in order; returns how many.
  int Offer(int index, json record, double wall_s) {
    pending_[index] = {std::move(record), wall_s};
    int written = 0;
    for (auto it = pending_.find(next_); it != pending_.end(); it = pending_.find(next_)) {
      writer_->Append(it->second.first, it->second.second);
      written_.push_back(std::move(it->second.first));
      pending_.erase(it);
      ++next_;
      ++written;
    }
    return written;
  }
  // The records written since the last call.
  std::vector<json> TakeWritten() { return std::exchange(written_, {}); }

 private:
  RecordWriter* writer_;
  int next_;
  std::map<int, std::pair<json, double>> pending_;
  std::vector<json> written_;
};

void Count(const json& record, CampaignProgress* progress) {
  auto& [successes, records] = progress->successes[record["policy"].get<std::string>()];
  successes += record["success"].get<bool>();
  ++records;
}

}  // namespace

std::string ShardName(int index, int count) {
  return count <= 1 ? "" : std::to_string(index) + "/" + std::to_string(count);
}

CampaignRunResult RunCampaign(const CampaignConfig& config, const CampaignRunOptions& options,
                              const core::Knowledge& knowledge,
                              const recovery::OutcomeModels* models) {
  const ShardPlan items(config.trials, config.policies, options.shard_index, options.shard_count);
  CampaignProgress progress;
  progress.total = items.size();
  progress.done = progress.resumed = PrepareCampaignDir(
      options.out_dir, config, items, ShardName(options.shard_index, options.shard_count),
      CampaignProvenance(config, options.data_dir), options.resume,
      [&](const json& record) { Count(record, &progress); });

  RecordWriter writer(options.out_dir);
  OrderedWriter ordered(&writer, progress.done);
  std::mutex mutex;
  const Clock::time_point started = Clock::now();
  const int first = progress.done;
  const int remaining = progress.total - first;
  const int workers = ClampJobs(options.jobs, remaining);
  // the external policies' stderr: DIR/policies/NAME.stderr.log
  const std::string policy_logs = options.out_dir + "/policies";
  if (!config.external_policies.empty()) std::filesystem::create_directories(policy_logs);
  if (options.started) options.started(workers);
  RunIndexed(
      remaining, workers,
      [&](int k) {
        const WorkItem item = items.At(first + k);
        const Clock::time_point t0 = Clock::now();
        CampaignTrial trial = RunCampaignTrial(config, item.trial, item.policy, options.data_dir,
                                               knowledge, models, {}, {}, policy_logs);
        const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(mutex);
        progress.done += ordered.Offer(first + k, std::move(trial.record), wall);
        for (const json& record : ordered.TakeWritten()) Count(record, &progress);
        progress.elapsed_s = std::chrono::duration<double>(Clock::now() - started).count();
        if (options.progress) options.progress(progress);
      },
      options.stop);
  CloseThreadConnections();  // the external policies this thread ran (--jobs 1)
  CampaignRunResult result;
  result.total = progress.total;
  result.written = progress.done - progress.resumed;
  result.interrupted = progress.done < progress.total;
  return result;
}

}  // namespace mend::campaign
