// Sampling a trial's world from a campaign config: trial k's draws come from its own seed
// (sim::TrialSeed(config seed, k)) in a fixed order, before any policy is known, so every
// policy meets the same world.
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_WORLD_SAMPLER_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_WORLD_SAMPLER_H_

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/episodes/trial.h"
#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// What trial `trial` of a campaign drew.
struct WorldSample {
  int trial = 0;
  uint64_t seed = 0;                     // the trial's own seed
  std::map<std::string, double> values;  // every distribution's draw, by dotted key
  bool wedged = false;
  bool clutter = false;
  std::vector<sim::ActionServoInjection> injections;  // those that happen in this trial
};

// The draws of trial `trial`.
WorldSample SampleWorld(const CampaignConfig& config, int trial);

// The trial `sample` describes, with scenes under `data_dir` (which holds mjcf/).
sim::TrialConfig TrialConfigFor(const CampaignConfig& config, const WorldSample& sample,
                                const std::string& data_dir);

// The record's "world": every sampled value, the wedged and clutter draws and the injections
// (name, action, motion, offset), in a fixed key order. With `applied`, only the injections
// it lists (sim::TrialResult::fired_injections: those whose MOVETO ran); without, every one
// sampled.
nlohmann::json WorldToJson(const WorldSample& sample,
                           const std::vector<sim::FiredInjection>* applied = nullptr);

// The rock half extents (m) that trials 0..count-1 of `config` draw with campaign seed `seed`
// (rock.half_x, rock.half_y, rock.half_z of SampleWorld): eye-eval's rocks "from a config".
std::vector<core::Vec3> SampledRockSizes(CampaignConfig config, uint64_t seed, int count);

// The scene a config's task runs in when it names none.
std::string DefaultScene(const CampaignConfig& config);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_WORLD_SAMPLER_H_
