// A world as latent normal scores: the falsifier's search space. Every draw the world sampler
// makes (trial/world_sampler.h, WorldDrawKeys) gets one standard normal score z, and the draw
// is the nominal distribution's value at that score: clip(mean + sigma z) for a normal (its clip
// kept), min + (max - min) Phi(z) for a uniform, and for a mixture Phi(z) picks the component
// by the cumulative weights and, rescaled within it, the component's value. So z ~ N(0, 1) for
// every key is exactly the config's nominal distribution, and any z lands within its support:
// a search that moves z can never leave it.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_LATENT_WORLD_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_LATENT_WORLD_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign {

// A point of the search space: one normal score per searched key, in LatentSpace order.
using Latent = std::vector<double>;

// The keys of a config's worlds and those a search moves (the draws that can change the world).
struct LatentSpace {
  std::vector<WorldDrawKey> keys;  // every draw of the sampler
  std::vector<int> searched;       // indices into keys of those that vary

  static LatentSpace Of(const CampaignConfig& config);
  int dims() const { return static_cast<int>(searched.size()); }
  const std::string& Key(int dim) const { return keys[searched[dim]].key; }
};

// The value of a draw of `distribution` at normal score `z` (see the file comment).
double LatentValue(const Distribution& distribution, double z);

// The world of trial `trial` (physics seed `seed`) at `z`. Throws std::logic_error when the
// sampler draws a key the space does not list (WorldDrawKeys and the sampler disagree).
WorldSample LatentWorld(const CampaignConfig& config, const LatentSpace& space, int trial,
                        uint64_t seed, const Latent& z);

// {"key": z, ...} of the searched keys, and back: nullopt (with `error` set) for a missing or
// unknown key or a value that is not a finite number.
nlohmann::json LatentToJson(const LatentSpace& space, const Latent& z);
std::optional<Latent> LatentFromJson(const LatentSpace& space, const nlohmann::json& json,
                                     std::string* error);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_LATENT_WORLD_H_
