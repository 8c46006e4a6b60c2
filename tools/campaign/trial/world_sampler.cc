#include "tools/campaign/trial/world_sampler.h"

#include <algorithm>
#include <random>
#include <set>

#include "sim/errors/random_stream.h"

namespace mend::campaign {
namespace {

constexpr std::array<const char*, kConfigArmJoints> kArmJointKeys = {
    "waist", "shoulder", "boom", "wrist_roll", "wrist_pitch", "hand_roll"};
constexpr std::array<const char*, kConfigPotChannels> kPotKeys = {
    "waist",       "shoulder",  "boom",        "wrist_roll",
    "wrist_pitch", "hand_roll", "finger_left", "finger_right"};
constexpr std::array<const char*, 3> kAxes = {"x", "y", "z"};

// Each key draws from a stream of its own, seeded by the trial and the key's name: adding,
// removing or changing one distribution never shifts the draws of another.
class KeyedDraws : public WorldDraws {
 public:
  explicit KeyedDraws(uint64_t trial_seed)
      : base_(sim::StreamSeed(trial_seed, sim::RandomStream::kCampaignWorld)) {}

  std::mt19937_64 Stream(const std::string& key) const {
    uint64_t h = 1469598103934665603ull;  // FNV-1a of the key
    for (unsigned char c : key) h = (h ^ c) * 1099511628211ull;
    return std::mt19937_64(sim::TrialSeed(base_, h));
  }
  double Draw(const std::string& key, const Distribution& d) const override {
    std::mt19937_64 rng = Stream(key);
    return d.Draw(rng);
  }

 private:
  uint64_t base_;
};

// The distributions of a config by dotted key, in the order records list them.
std::vector<std::pair<std::string, const Distribution*>> Distributions(const CampaignConfig& c) {
  std::vector<std::pair<std::string, const Distribution*>> all = {
      {"rock.x", &c.rock_x},      {"rock.y", &c.rock_y},      {"rock.yaw", &c.rock_yaw},
      {"rock.half_x", &c.half_x}, {"rock.half_y", &c.half_y}, {"rock.half_z", &c.half_z},
  };
  if (c.mass) all.emplace_back("rock.mass", &*c.mass);
  if (c.friction) all.emplace_back("rock.friction", &*c.friction);
  for (int i = 0; i < 3; ++i) {
    all.emplace_back(std::string("camera.offset_") + kAxes[i], &c.camera_offset[i]);
  }
  for (int i = 0; i < 3; ++i) {
    all.emplace_back(std::string("camera.rotation_") + kAxes[i], &c.camera_rotation[i]);
  }
  for (int i = 0; i < kConfigPotChannels; ++i) {
    all.emplace_back(std::string("potentiometer.") + kPotKeys[i], &c.pot_offset[i]);
  }
  if (c.clutter_probability > 0) {
    all.emplace_back("clutter.x", &c.clutter_x);
    all.emplace_back("clutter.y", &c.clutter_y);
  }
  if (c.touch_sigma) all.emplace_back("noise.touch_sigma", &*c.touch_sigma);
  if (c.station_survey_sigma) {
    all.emplace_back("noise.station_survey_sigma", &*c.station_survey_sigma);
  }
  if (c.image_sigma) all.emplace_back("noise.image_sigma", &*c.image_sigma);
  return all;
}

// Whether each injection happens: one draw per group (or per ungrouped injection).
std::vector<bool> InjectionsThatHappen(const CampaignConfig& config, const WorldDraws& draws) {
  std::vector<bool> happens(config.injections.size(), false);
  std::map<std::string, double> group_draw, group_used;
  for (size_t i = 0; i < config.injections.size(); ++i) {
    const ServoInjection& injection = config.injections[i];
    if (injection.group.empty()) {
      happens[i] = draws.Unit("servo.injection." + injection.name) < injection.probability;
      continue;
    }
    if (!group_draw.count(injection.group)) {
      group_draw[injection.group] = draws.Unit("servo.group." + injection.group);
    }
    const double lo = group_used[injection.group];
    const double hi = lo + injection.probability;
    happens[i] = group_draw[injection.group] >= lo && group_draw[injection.group] < hi;
    group_used[injection.group] = hi;
  }
  return happens;
}

sim::ActionServoInjection DrawInjection(const ServoInjection& injection, const WorldDraws& draws) {
  sim::ActionServoInjection out;
  out.name = injection.name;
  out.action = injection.action;
  out.motion = injection.motion;
  const std::string prefix = "servo.injection." + injection.name + ".";
  const double scale = injection.scale ? draws.Draw(prefix + "scale", *injection.scale) : 0;
  for (int j = 0; j < kConfigArmJoints; ++j) {
    if (injection.scale) {
      out.offset[j] = scale * injection.direction[j];
    } else if (injection.joints[j]) {
      out.offset[j] = draws.Draw(prefix + kArmJointKeys[j], *injection.joints[j]);
    }
  }
  return out;
}

}  // namespace

WorldSample SampleWorld(const CampaignConfig& config, int trial) {
  const uint64_t seed = sim::TrialSeed(config.seed, static_cast<uint64_t>(trial));
  return SampleWorld(config, trial, seed, KeyedDraws(seed));
}

WorldSample SampleWorld(const CampaignConfig& config, int trial, uint64_t seed,
                        const WorldDraws& draws) {
  WorldSample sample;
  sample.trial = trial;
  sample.seed = seed;
  for (const auto& [key, distribution] : Distributions(config)) {
    sample.values[key] = draws.Draw(key, *distribution);
  }
  sample.wedged = draws.Unit("rock.wedged") < config.wedged_probability;
  sample.clutter = draws.Unit("clutter") < config.clutter_probability;
  const std::vector<bool> happens = InjectionsThatHappen(config, draws);
  for (size_t i = 0; i < config.injections.size(); ++i) {
    if (!happens[i]) continue;
    const ServoInjection& injection = config.injections[i];
    // an injection without an action only overrides world values (a heavy rock, say)
    if (!injection.action.empty()) sample.injections.push_back(DrawInjection(injection, draws));
    for (const auto& [key, distribution] : injection.overrides) {
      sample.values[key] =
          draws.Draw("servo.injection." + injection.name + ".override." + key, distribution);
    }
  }
  if (config.sweep) {
    const Sweep& sweep = *config.sweep;
    sample.values[sweep.key] = sweep.values[static_cast<size_t>(trial) % sweep.values.size()];
  }
  return sample;
}

std::vector<WorldDrawKey> WorldDrawKeys(const CampaignConfig& config) {
  std::vector<WorldDrawKey> keys;
  const auto add = [&](const std::string& key, const Distribution& d, bool happens) {
    keys.push_back({key, d, false, happens && d.kind != Distribution::Kind::kFixed});
  };
  const auto add_unit = [&](const std::string& key, double probability) {
    keys.push_back({key, Distribution::Uniform(0, 1), true, probability > 0 && probability < 1});
  };
  for (const auto& [key, distribution] : Distributions(config)) add(key, *distribution, true);
  add_unit("rock.wedged", config.wedged_probability);
  add_unit("clutter", config.clutter_probability);
  std::map<std::string, double> group_total;
  std::map<std::string, int> group_members;
  for (const ServoInjection& injection : config.injections) {
    if (injection.group.empty()) continue;
    group_total[injection.group] += injection.probability;
    group_members[injection.group] += injection.probability > 0;
  }
  std::set<std::string> groups;
  for (const ServoInjection& injection : config.injections) {
    if (injection.group.empty()) {
      add_unit("servo.injection." + injection.name, injection.probability);
    } else if (groups.insert(injection.group).second) {
      // a group's draw picks one of its injections, or none when their sum is below 1
      const double total = group_total[injection.group];
      const int members = group_members[injection.group];
      keys.push_back({"servo.group." + injection.group, Distribution::Uniform(0, 1), true,
                      members > 1 || (members == 1 && total < 1)});
    }
  }
  for (const ServoInjection& injection : config.injections) {
    const bool happens = injection.probability > 0;
    const std::string prefix = "servo.injection." + injection.name + ".";
    if (!injection.action.empty()) {
      if (injection.scale) add(prefix + "scale", *injection.scale, happens);
      for (int j = 0; j < kConfigArmJoints; ++j) {
        if (!injection.scale && injection.joints[j]) {
          add(prefix + kArmJointKeys[j], *injection.joints[j], happens);
        }
      }
    }
    for (const auto& [key, distribution] : injection.overrides) {
      add(prefix + "override." + key, distribution, happens);
    }
  }
  return keys;
}

std::vector<core::Vec3> SampledRockSizes(CampaignConfig config, uint64_t seed, int count) {
  config.seed = seed;
  std::vector<core::Vec3> sizes;
  for (int trial = 0; trial < count; ++trial) {
    const WorldSample sample = SampleWorld(config, trial);
    sizes.push_back({sample.values.at("rock.half_x"), sample.values.at("rock.half_y"),
                     sample.values.at("rock.half_z")});
  }
  return sizes;
}

std::string DefaultScene(const CampaignConfig& config) {
  if (!config.scene.empty()) return config.scene;
  return config.plan == "COLLECT" ? "mjcf/collect.xml" : "mjcf/pickup.xml";
}

sim::TrialConfig TrialConfigFor(const CampaignConfig& config, const WorldSample& sample,
                                const std::string& data_dir) {
  const auto value = [&](const std::string& key) { return sample.values.at(key); };
  sim::TrialConfig trial;
  const std::string scene = sample.clutter ? "mjcf/clutter.xml" : DefaultScene(config);
  trial.scene = scene.front() == '/' ? scene : data_dir + "/" + scene;
  trial.plan = config.plan;
  trial.args = {config.rock};
  if (config.plan == "COLLECT") trial.args.push_back(config.station);
  trial.seed = sample.seed;
  trial.arm_errors.servo_probability = config.servo_probability;
  for (int j = 0; j < kConfigArmJoints; ++j)
    trial.arm_errors.servo_sigma[j] = config.servo_sigma[j];
  trial.arm_errors.pot_sigma = {};
  std::array<double, sim::kPotChannels> pots{};
  for (int i = 0; i < kConfigPotChannels; ++i) {
    pots[i] = value(std::string("potentiometer.") + kPotKeys[i]);
  }
  trial.pot_offsets = pots;
  trial.camera_error_fixed = sim::CameraCalibrationError::Fixed(
      {value("camera.rotation_x"), value("camera.rotation_y"), value("camera.rotation_z")},
      {value("camera.offset_x"), value("camera.offset_y"), value("camera.offset_z")});
  trial.rock.size = core::Vec3{value("rock.half_x"), value("rock.half_y"), value("rock.half_z")};
  if (sample.values.count("rock.mass")) trial.rock.mass = value("rock.mass");
  if (sample.values.count("rock.friction")) trial.rock.friction = value("rock.friction");
  trial.rock.anchored = sample.wedged;
  trial.rock_pose = sim::RockPose{value("rock.x"), value("rock.y"), value("rock.yaw")};
  if (sample.clutter) trial.obstacle_position = {{value("clutter.x"), value("clutter.y")}};
  trial.action_servo_injections = sample.injections;
  if (sample.values.count("noise.touch_sigma")) {
    trial.arm_errors.touch_sigma = value("noise.touch_sigma");
  }
  if (sample.values.count("noise.station_survey_sigma")) {
    trial.station_survey.sigma = value("noise.station_survey_sigma");
  }
  if (sample.values.count("noise.image_sigma")) trial.eye.noise_sigma = value("noise.image_sigma");
  return trial;
}

nlohmann::json WorldToJson(const WorldSample& sample,
                           const std::vector<sim::FiredInjection>* applied) {
  nlohmann::json world = nlohmann::json::object();
  for (const auto& [key, v] : sample.values) world[key] = v;
  world["wedged"] = sample.wedged;
  world["clutter"] = sample.clutter;
  nlohmann::json injections = nlohmann::json::array();
  for (const sim::ActionServoInjection& injection : sample.injections) {
    const auto same = [&](const sim::FiredInjection& f) { return f.name == injection.name; };
    if (applied && std::none_of(applied->begin(), applied->end(), same)) continue;
    injections.push_back({{"name", injection.name},
                          {"action", injection.action},
                          {"motion", injection.motion},
                          {"offset", injection.offset}});
  }
  world["injections"] = injections;
  return world;
}

}  // namespace mend::campaign
