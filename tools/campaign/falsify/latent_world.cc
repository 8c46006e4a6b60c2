#include "tools/campaign/falsify/latent_world.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "tools/campaign/falsify/normal_math.h"
#include "tools/campaign/summary/statistics.h"

namespace mend::campaign {
namespace {

// The value of a component (not a mixture) at uniform u in (0, 1).
double ComponentAt(const Distribution& d, double u) {
  switch (d.kind) {
    case Distribution::Kind::kFixed:
      return d.value;
    case Distribution::Kind::kUniform:
      return d.min + (d.max - d.min) * u;
    case Distribution::Kind::kNormal:
      return std::clamp(d.mean + d.sigma * NormalQuantile(u), d.lo, d.hi);
    case Distribution::Kind::kMixture:
      break;
  }
  throw std::logic_error("a mixture inside a mixture");
}

// The sampler's draws from the scores of a latent point.
class LatentDraws : public WorldDraws {
 public:
  LatentDraws(const LatentSpace& space, const Latent& z) {
    for (const WorldDrawKey& key : space.keys) scores_[key.key] = 0;
    for (int i = 0; i < space.dims(); ++i) scores_[space.Key(i)] = z.at(i);
  }
  double Draw(const std::string& key, const Distribution& distribution) const override {
    const auto it = scores_.find(key);
    if (it == scores_.end()) {
      throw std::logic_error("the world sampler drew '" + key + "', which WorldDrawKeys lacks");
    }
    return LatentValue(distribution, it->second);
  }

 private:
  std::map<std::string, double> scores_;
};

}  // namespace

LatentSpace LatentSpace::Of(const CampaignConfig& config) {
  LatentSpace space;
  space.keys = WorldDrawKeys(config);
  for (int i = 0; i < static_cast<int>(space.keys.size()); ++i) {
    const WorldDrawKey& key = space.keys[i];
    const bool swept = config.sweep && config.sweep->key == key.key;
    if (key.varies && !swept) space.searched.push_back(i);
  }
  return space;
}

double LatentValue(const Distribution& d, double z) {
  switch (d.kind) {
    case Distribution::Kind::kFixed:
      return d.value;
    case Distribution::Kind::kNormal:  // z itself, without a round trip through the CDF
      return std::clamp(d.mean + d.sigma * z, d.lo, d.hi);
    case Distribution::Kind::kUniform:
      return ComponentAt(d, NormalCdf(z));
    case Distribution::Kind::kMixture:
      break;
  }
  const double u = NormalCdf(z);
  double below = 0;
  for (size_t i = 0; i < d.components.size(); ++i) {
    const double w = d.weights[i];
    const bool last = i + 1 == d.components.size();
    if (w > 0 && (u < below + w || last)) {
      const double within = std::clamp((u - below) / w, 1e-300, 1 - 1e-16);
      return ComponentAt(d.components[i], within);
    }
    below += w;
  }
  return ComponentAt(d.components.back(), 0.5);
}

WorldSample LatentWorld(const CampaignConfig& config, const LatentSpace& space, int trial,
                        uint64_t seed, const Latent& z) {
  return SampleWorld(config, trial, seed, LatentDraws(space, z));
}

nlohmann::json LatentToJson(const LatentSpace& space, const Latent& z) {
  nlohmann::json json = nlohmann::json::object();
  for (int i = 0; i < space.dims(); ++i) json[space.Key(i)] = z.at(i);
  return json;
}

std::optional<Latent> LatentFromJson(const LatentSpace& space, const nlohmann::json& json,
                                     std::string* error) {
  if (!json.is_object()) {
    *error = "\"latent\" is not an object";
    return std::nullopt;
  }
  Latent z(space.dims());
  for (int i = 0; i < space.dims(); ++i) {
    const auto it = json.find(space.Key(i));
    if (it == json.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
      *error = "\"latent\" has no finite number for " + space.Key(i);
      return std::nullopt;
    }
    z[i] = it->get<double>();
  }
  if (static_cast<int>(json.size()) != space.dims()) {
    *error = "\"latent\" has keys the config does not draw";
    return std::nullopt;
  }
  return z;
}

}  // namespace mend::campaign
