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

// Where a world's draws come from. Every draw of SampleWorld goes through Draw with a key that
// names it ("rock.x", "rock.wedged", "servo.group.servo", "servo.injection.NAME.scale", ...;
// WorldDrawKeys lists them), so a falsifier can supply draws of its own (a world from a search
// distribution) while the sampler's rules (groups, overrides, the sweep) stay one code.
class WorldDraws {
 public:
  virtual ~WorldDraws() = default;
  // A draw of `key`, distributed as `distribution` under the nominal world.
  virtual double Draw(const std::string& key, const Distribution& distribution) const = 0;
  // A uniform number in [0, 1) for a yes/no draw of `key`.
  double Unit(const std::string& key) const { return Draw(key, Distribution::Uniform(0, 1)); }
};

// The world trial `trial` with seed `seed` draws from `draws`.
WorldSample SampleWorld(const CampaignConfig& config, int trial, uint64_t seed,
                        const WorldDraws& draws);

// A key SampleWorld may draw, with its nominal distribution (a yes/no draw: U(0, 1)) and what
// the draw decides when it is one: the probability below which it says yes (wedged, clutter,
// an ungrouped injection) or, for a group, 1 (its injections split [0, 1)).
struct WorldDrawKey {
  std::string key;
  Distribution distribution;
  bool unit = false;  // a yes/no (or group) draw
  // Whether the draw can change the world: false for a fixed value, a yes/no with probability
  // 0 or 1, and the draws of an injection that never happens.
  bool varies = true;
};

// Every key SampleWorld(config, ...) may draw, in a fixed order (the record's keys, then the
// yes/no draws, then each injection's); a sweep's key is drawn but replaced.
std::vector<WorldDrawKey> WorldDrawKeys(const CampaignConfig& config);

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
