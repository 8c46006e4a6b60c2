#include "tools/campaign/runner/eye_evaluation_runner.h"

#include <map>
#include <memory>

#include "tools/campaign/runner/indexed_runner.h"

namespace mend::campaign {

sim::EyeEvalSummary RunEyeEvaluation(const std::string& scene, const sim::EyeEvalConfig& config,
                                     int jobs) {
  if (config.placements <= 0) return sim::SummariseEyeEvaluation({}, config.distance_bin);
  sim::World first(scene);  // a bad scene or a missing rock fails here, before any thread
  std::vector<sim::PlacementScore> placements(config.placements);
  placements[0] = sim::ScorePlacement(&first, config, 0);
  RunIndexed(config.placements - 1, ClampJobs(jobs, config.placements - 1), [&](int k) {
    // each worker thread keeps a World of the scene: a placement resets it to its home pose
    thread_local std::map<std::string, std::unique_ptr<sim::World>> worlds;
    std::unique_ptr<sim::World>& world = worlds[scene];
    if (!world) world = std::make_unique<sim::World>(scene);
    placements[k + 1] = sim::ScorePlacement(world.get(), config, k + 1);
  });
  return sim::SummariseEyeEvaluation(std::move(placements), config.distance_bin);
}

}  // namespace mend::campaign
