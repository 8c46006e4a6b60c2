#include "tools/campaign/falsify/failure_modes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "tools/campaign/falsify/normal_math.h"

namespace mend::campaign {
namespace {

using nlohmann::json;

// The nominal probability of a yes/no or group draw's branch `branch` at its value u: the
// length of the interval of u that gives it.
double BranchProbability(const CampaignConfig& config, const std::string& key,
                         const std::string& branch) {
  constexpr int kGrid = 1000;
  int hits = 0;
  for (int i = 0; i < kGrid; ++i) hits += BranchOf(config, key, (i + 0.5) / kGrid) == branch;
  return double(hits) / kGrid;
}

struct Defining {
  std::vector<int> dims;                        // continuous keys (latent dims)
  std::map<std::string, std::string> branches;  // unit keys
};

// `for_split`: the keys to split a signature's trials on, which may also lie on both sides (every
// trial at least kSplitScore from the median: two regions of one signature).
// Whether the draw `key` changed trial `z`'s world: an injection's draws only when the injection
// happened, the boulder's place only with the boulder.
bool DrawMatters(const CampaignConfig& config, const LatentSpace& space, const std::string& key,
                 const Latent& z) {
  const auto branch_of = [&](const std::string& unit) {
    for (int d = 0; d < space.dims(); ++d) {
      if (space.Key(d) == unit) return BranchOf(config, unit, NormalCdf(z[d]));
    }
    return std::string();
  };
  if (key.rfind("clutter.", 0) == 0) return branch_of("clutter") == "clutter";
  const std::string prefix = "servo.injection.";
  if (key.rfind(prefix, 0) != 0) return true;
  const std::string rest = key.substr(prefix.size());
  for (const ServoInjection& injection : config.injections) {
    if (rest.rfind(injection.name + ".", 0) != 0) continue;
    if (injection.group.empty()) return branch_of(prefix + injection.name) == injection.name;
    return branch_of("servo.group." + injection.group) == injection.name;
  }
  return true;
}

Defining DefiningKeys(const CampaignConfig& config, const LatentSpace& space,
                      const std::vector<SearchedTrial>& trials, const std::vector<int>& members,
                      bool for_split) {
  Defining out;
  for (int d = 0; d < space.dims(); ++d) {
    const WorldDrawKey& key = space.keys[space.searched[d]];
    bool matters = true;
    for (int m : members) matters = matters && DrawMatters(config, space, key.key, trials[m].z);
    if (!matters) continue;
    double lo = 1e300, hi = -1e300, nearest = 1e300;
    for (int m : members) {
      lo = std::min(lo, trials[m].z[d]);
      hi = std::max(hi, trials[m].z[d]);
      nearest = std::min(nearest, std::abs(trials[m].z[d]));
    }
    if (key.unit) {
      const std::string branch = BranchOf(config, key.key, NormalCdf(lo));
      bool same = true;
      for (int m : members)
        same = same && BranchOf(config, key.key, NormalCdf(trials[m].z[d])) == branch;
      if (same && BranchProbability(config, key.key, branch) < 0.5) out.branches[key.key] = branch;
      continue;
    }
    const bool one_side = lo > 0 || hi < 0;
    const bool defines =
        members.size() == 1 ? nearest >= kSingleScore : one_side && nearest >= kDefiningScore;
    const bool splits = for_split && members.size() > 1 && nearest >= kSplitScore;
    if (defines || splits) out.dims.push_back(d);
  }
  return out;
}

// Single-linkage clusters of `members` on `dims`.
std::vector<std::vector<int>> Link(const std::vector<SearchedTrial>& trials,
                                   const std::vector<int>& members, const std::vector<int>& dims) {
  std::vector<int> parent(members.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t a = 0; a < members.size(); ++a) {
    for (size_t b = a + 1; b < members.size(); ++b) {
      double d2 = 0;
      for (int d : dims) {
        const double diff = trials[members[a]].z[d] - trials[members[b]].z[d];
        d2 += diff * diff;
      }
      if (d2 < kLinkDistance * kLinkDistance) parent[root(int(a))] = root(int(b));
    }
  }
  std::map<int, std::vector<int>> groups;
  for (size_t i = 0; i < members.size(); ++i) groups[root(int(i))].push_back(members[i]);
  std::vector<std::vector<int>> out;
  for (auto& [r, g] : groups) out.push_back(std::move(g));
  return out;
}

double NominalLogDensity(const Latent& z) {
  double sum = 0;
  for (double v : z) sum += NormalLogDensity(v);
  return sum;
}

}  // namespace

json FailureSignature(const json& record) {
  const json& failures = record.at("failures");
  if (failures.empty()) {
    const std::string status = record.at("false_success").get<bool>()
                                   ? "false_success"
                                   : record.at("status").get<std::string>();
    return {{"action", "-"},
            {"trigger", status},
            {"true_causes", json::array()},
            {"true_outcome", "-"}};
  }
  const json& f = failures.front();
  const auto text = [&](const char* key) {
    return f.contains(key) && f.at(key).is_string() ? f.at(key) : json("-");
  };
  return {{"action", text("action")},
          {"trigger", text("trigger")},
          {"true_causes", f.value("true_causes", json::array())},
          {"true_outcome", text("true_outcome")}};
}

std::string BranchOf(const CampaignConfig& config, const std::string& key, double u) {
  if (key == "rock.wedged") return u < config.wedged_probability ? "wedged" : "not wedged";
  if (key == "clutter") return u < config.clutter_probability ? "clutter" : "no clutter";
  const std::string injection = "servo.injection.", group = "servo.group.";
  if (key.rfind(injection, 0) == 0) {
    const std::string name = key.substr(injection.size());
    for (const ServoInjection& i : config.injections) {
      if (i.name == name) return u < i.probability ? name : "no " + name;
    }
  }
  if (key.rfind(group, 0) == 0) {
    const std::string name = key.substr(group.size());
    double below = 0;
    for (const ServoInjection& i : config.injections) {
      if (i.group != name) continue;
      if (u >= below && u < below + i.probability) return i.name;
      below += i.probability;
    }
    return "none of group " + name;
  }
  return key;
}

std::vector<FailureMode> ClusterFailureModes(const CampaignConfig& config, const LatentSpace& space,
                                             const std::vector<SearchedTrial>& trials) {
  std::map<std::string, std::vector<int>> by_signature;
  std::map<std::string, json> signatures;
  for (size_t i = 0; i < trials.size(); ++i) {
    if (!trials[i].counterexample) continue;
    const json signature = FailureSignature(trials[i].record);
    by_signature[signature.dump()].push_back(static_cast<int>(i));
    signatures[signature.dump()] = signature;
  }
  std::vector<FailureMode> modes;
  for (const auto& [key, members] : by_signature) {
    const Defining group = DefiningKeys(config, space, trials, members, true);
    for (std::vector<int>& cluster : Link(trials, members, group.dims)) {
      FailureMode mode;
      mode.signature = signatures[key];
      mode.members = std::move(cluster);
      const Defining own = DefiningKeys(config, space, trials, mode.members, false);
      for (int d : own.dims) {
        RegionKey r{space.Key(d), 1e300, -1e300, 1e300, -1e300};
        const Distribution& distribution = space.keys[space.searched[d]].distribution;
        for (int m : mode.members) {
          const double z = trials[m].z[d];
          const double v = LatentValue(distribution, z);
          r.lo = std::min(r.lo, v), r.hi = std::max(r.hi, v);
          r.z_lo = std::min(r.z_lo, z), r.z_hi = std::max(r.z_hi, z);
        }
        mode.region.push_back(r);
      }
      mode.branches = own.branches;
      mode.representative = mode.members.front();
      for (int m : mode.members) {
        if (NominalLogDensity(trials[m].z) > NominalLogDensity(trials[mode.representative].z)) {
          mode.representative = m;
        }
      }
      modes.push_back(std::move(mode));
    }
  }
  std::stable_sort(modes.begin(), modes.end(), [&](const FailureMode& a, const FailureMode& b) {
    if (a.members.size() != b.members.size()) return a.members.size() > b.members.size();
    return trials[a.members.front()].index < trials[b.members.front()].index;
  });
  for (size_t i = 0; i < modes.size(); ++i) modes[i].id = "mode-" + std::to_string(i + 1);
  return modes;
}

}  // namespace mend::campaign
