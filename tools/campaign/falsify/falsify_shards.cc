#include "tools/campaign/falsify/falsify_shards.h"

#include <filesystem>
#include <regex>

#include "tools/campaign/falsify/falsify_lines.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string IterationDir(const std::string& dir, int iteration) {
  return dir + "/shards/" + std::to_string(iteration);
}

}  // namespace

std::vector<int> ShardOfIteration::Positions() const {
  std::vector<int> positions;
  for (int i = 0; i < size; ++i) {
    if ((first_trial + i) % count == shard) positions.push_back(i);
  }
  return positions;
}

std::string ShardOfIteration::Path(const std::string& dir) const {
  return IterationDir(dir, iteration) + "/" + std::to_string(shard) + "-of-" +
         std::to_string(count) + ".jsonl";
}

std::string ShardOfIteration::TimingPath(const std::string& dir) const {
  const std::string path = Path(dir);
  return path.substr(0, path.size() - std::string(".jsonl").size()) + ".timing.json";
}

std::optional<std::vector<json>> ReadShardFile(const std::string& dir,
                                               const ShardOfIteration& shard,
                                               const std::vector<Latent>& batch,
                                               const LatentSpace& space) {
  const std::string path = shard.Path(dir);
  if (!fs::exists(path)) return std::nullopt;
  std::vector<json> lines = ReadJsonLines(path, false);
  const std::vector<int> positions = shard.Positions();
  for (size_t k = 0; k < lines.size() || k < positions.size(); ++k) {
    const std::string at = path + ":" + std::to_string(k + 1) + ": ";
    if (k >= lines.size()) {
      throw UsageError(path + ": holds " + std::to_string(lines.size()) + " trials, shard " +
                       std::to_string(shard.shard) + "/" + std::to_string(shard.count) +
                       " of iteration " + std::to_string(shard.iteration) + " has " +
                       std::to_string(positions.size()));
    }
    if (k >= positions.size()) throw UsageError(at + "a trial more than the shard has");
    const json& line = lines[k];
    const std::string problem = SearchLineProblem(line);
    if (!problem.empty()) throw UsageError(at + problem);
    const int trial = shard.first_trial + positions[k];
    if (line["trial"].get<int>() != trial || line["iteration"].get<int>() != shard.iteration) {
      throw UsageError(at + "trial " + std::to_string(trial) + " of iteration " +
                       std::to_string(shard.iteration) + " expected");
    }
    if (!SameWorld(line, batch[positions[k]], space)) {
      throw UsageError(at + "not the world this search proposes for trial " +
                       std::to_string(trial) + " (another build, or a file edited by hand?)");
    }
  }
  return lines;
}

void WriteShardFile(const std::string& dir, const ShardOfIteration& shard,
                    const std::vector<json>& lines, double trials_s) {
  fs::create_directories(IterationDir(dir, shard.iteration));
  WriteFileAtomically(shard.TimingPath(dir), json{{"trials_s", trials_s}}.dump() + "\n");
  WriteFileAtomically(shard.Path(dir), LinesText(lines));
}

std::optional<std::vector<json>> JoinShardFiles(const std::string& dir, int iteration, int count,
                                                int first_trial, const std::vector<Latent>& batch,
                                                const LatentSpace& space, std::vector<int>* missing,
                                                double* tasks_s) {
  missing->clear();
  std::vector<json> joined(batch.size());
  double seconds = 0;  // the tasks' trials_s, added only once the iteration is whole
  for (int s = 0; s < count; ++s) {
    const ShardOfIteration shard{iteration, s, count, first_trial, static_cast<int>(batch.size())};
    std::optional<std::vector<json>> lines = ReadShardFile(dir, shard, batch, space);
    if (!lines) {
      missing->push_back(s);
      continue;
    }
    const std::vector<int> positions = shard.Positions();
    for (size_t k = 0; k < positions.size(); ++k) joined[positions[k]] = std::move((*lines)[k]);
    try {
      const std::vector<json> timing = ReadJsonLines(shard.TimingPath(dir), false);
      if (timing.size() == 1 && timing[0].is_object() && timing[0].contains("trials_s") &&
          timing[0]["trials_s"].is_number()) {
        seconds += timing[0]["trials_s"].get<double>();
      }
    } catch (const UsageError&) {
      // timing is not a result: a missing or unreadable file adds nothing
    }
  }
  if (!missing->empty()) return std::nullopt;
  *tasks_s += seconds;
  return joined;
}

void RemoveShardFiles(const std::string& dir, int iteration) {
  const fs::path folder = IterationDir(dir, iteration);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  static const std::regex kShardFile(R"([0-9]+-of-[0-9]+\.(jsonl|timing\.json)(\.tmp-[0-9]+)?)");
  std::vector<fs::path> ours;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
    if (entry.is_regular_file(ec) &&
        std::regex_match(entry.path().filename().string(), kShardFile)) {
      ours.push_back(entry.path());
    }
  }
  for (const fs::path& path : ours) fs::remove(path, ec);
  fs::remove(folder, ec);  // only when empty
  fs::remove(dir + "/shards", ec);
}

}  // namespace mend::campaign
