// A campaign's configuration (bench/campaigns/*.toml): the task, the policies and budget, and
// every error distribution a trial's world is sampled from. Parsed from TOML with toml++; every
// error names the file, the line and the key. The file format, key by key, is described in
// bench/campaigns/README.md.
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_CAMPAIGN_CONFIG_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_CAMPAIGN_CONFIG_H_

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/campaign/config/distribution.h"

namespace mend::campaign {

// Arm joints in kinematic order (sim/physics/robot_index.h): waist shoulder boom wrist_roll
// wrist_pitch hand_roll; then the fingers for potentiometers.
inline constexpr int kConfigArmJoints = 6;
inline constexpr int kConfigPotChannels = 8;

// A servo error injected into one motion of one action (thesis 2.3.1): with `probability`
// per trial, MOVETO number `motion` (0 = its first) of the first execution of `action` ends
// offset by a per-joint draw (rad; the boom in m). Joints not given are 0.
struct ServoInjection {
  std::string name;    // for records and reports, e.g. "mhtg-lowering"
  std::string action;  // e.g. "MOVE-HAND-TO-GRASP"; empty for a world variant
  int motion = 0;
  double probability = 1;
  std::array<std::optional<Distribution>, kConfigArmJoints> joints;
  // The joint offsets are drawn as one common factor times a fixed direction when `scale` is
  // set: offset[j] = scale draw * direction[j] (a servo error along one motion).
  std::optional<Distribution> scale;
  std::array<double, kConfigArmJoints> direction{};
  // Injections sharing a non-empty `group` exclude each other: one uniform draw per group
  // and trial picks at most one of them, each with its probability (their sum at most 1).
  std::string group;
  // World values that replace the config's when this injection happens, by dotted key
  // ("rock.half_x", "camera.offset_x", ...): e.g. a hand-roll error tried on a long rock. When
  // two injections of a trial override the same key, the later one in the file wins. An
  // injection with no joint, no scale and no action is a world variant: it injects nothing and
  // only applies its overrides (e.g. a rock too wide to grasp, exclusive with the servo errors of
  // its group).
  std::map<std::string, Distribution> overrides;
  int line = 0;  // where it is defined (for messages)
};

// A parameter swept over values (`[sweep]`): trial k uses values[k % values.size()].
struct Sweep {
  std::string key;  // a distribution's dotted key, e.g. "camera.offset_x"
  std::vector<double> values;
};

// An external policy of `[policies.NAME]` (external_policies.h): a program mend starts and
// talks to over stdin/stdout, one JSON object per line.
struct ExternalPolicySpec {
  std::string name;
  std::vector<std::string> command;  // argv; command[0] is looked up on PATH
  std::string dir;                   // its working directory, absolute
  double decision_timeout_s = 10;    // the longest mend waits for any one reply
  int line = 0;                      // where [policies.NAME] is
};

// The most trials a campaign (or `mend discover`) runs.
inline constexpr int kMaxTrials = 10'000'000;

struct CampaignConfig {
  std::string path;  // the file it came from
  std::string name;  // [campaign] name; parsing gives the file's stem when it is not set

  // [campaign]
  int trials = 300;
  uint64_t seed = 1;
  std::vector<std::string> policies{"none", "retry", "replan", "fra", "moa", "mend"};
  int budget = 3;       // recoveries (patches, retries, replans) per trial, every policy
  int retry_limit = 2;  // policy retry: repeats of one failed action
  int jobs = 0;         // 0: the machine's thread count
  // Per-trial limits: a trial whose simulated time or wall time (s) passes its limit is stopped
  // and recorded with status "timeout". The simulated limit is part of the trial (a replay
  // stops where the campaign did); the wall limit guards against a trial that hangs, and
  // depends on the machine.
  double trial_sim_limit_s = 600;
  double trial_wall_limit_s = 1800;
  // An outcome-model file (e.g. written by `mend learn`) whose models replace the shipped
  // ones of their actions; written relative to the config file's folder, held absolute; empty:
  // the shipped models.
  std::string outcome_model;

  // [policies.NAME], in file order
  std::vector<ExternalPolicySpec> external_policies;

  // [task]
  std::string plan = "PICKUP";  // PICKUP or COLLECT
  std::string rock = "ROCK1";
  std::string station = "STATION1";  // COLLECT only
  std::string scene;                 // empty: mjcf/pickup.xml or mjcf/collect.xml by plan

  // [rock]: pose (m, rad), half extents (m), mass (kg; absent: the density's), friction
  // against the robot (absent: the model's), probability of being wedged in the ground.
  Distribution rock_x = Distribution::Fixed(0.6), rock_y, rock_yaw;
  Distribution half_x = Distribution::Fixed(0.03), half_y = Distribution::Fixed(0.025),
               half_z = Distribution::Fixed(0.03);
  std::optional<Distribution> mass, friction;
  double wedged_probability = 0;

  // [camera]: the calibration error of the stereo head, offset (m) and rotation vector (rad),
  // per world axis.
  std::array<Distribution, 3> camera_offset, camera_rotation;

  // [potentiometer]: the reading offset of each channel (rad; the boom in m), drawn once per
  // trial: waist shoulder boom wrist_roll wrist_pitch hand_roll finger_left finger_right.
  std::array<Distribution, kConfigPotChannels> pot_offset;

  // [servo]: background servo noise at every MOVETO: with `probability`, a normal offset with
  // these sigmas per joint.
  double servo_probability = 0;
  std::array<double, kConfigArmJoints> servo_sigma{};
  // [[servo.injection]]
  std::vector<ServoInjection> injections;

  // [clutter]: with `probability`, a boulder (mjcf/clutter.xml's obstacle1) stands at (x, y).
  double clutter_probability = 0;
  Distribution clutter_x = Distribution::Fixed(0.45), clutter_y = Distribution::Fixed(-0.3);

  // [noise]: sensor noise levels, drawn once per trial (each optional; absent: the defaults
  // of sim/errors/error_sources.h, station_survey.h and sim/units/mujoco_eye.h). touch_sigma
  // (N) of every touch reading; station_survey_sigma (m) of each coordinate of the stations'
  // known places; image_sigma (grey levels of 255) of every pixel of every camera image.
  std::optional<Distribution> touch_sigma, station_survey_sigma, image_sigma;

  std::optional<Sweep> sweep;

  // Every key the file set, dotted, with its line (for messages of later checks).
  std::map<std::string, int> key_lines;
};

// One diagnostic: "FILE:LINE: error: KEY: message".
struct ConfigError {
  std::string file;
  int line = 0;
  std::string key;
  std::string message;
  std::string ToString() const;
};

// Parses `text` (named `path` in messages). Returns the config, or fills `errors` with every
// problem found (unknown keys with did-you-mean, wrong types, out-of-range values, bad
// distributions) and returns nothing.
std::optional<CampaignConfig> ParseCampaignConfig(const std::string& text, const std::string& path,
                                                  std::vector<ConfigError>* errors);

// Reads and parses file `path`; a missing or unreadable file is one error at line 0.
std::optional<CampaignConfig> LoadCampaignConfig(const std::string& path,
                                                 std::vector<ConfigError>* errors);

//----------------------------------------------------------------------------------------------
// Distributions by dotted key (what overrides and [sweep] name)

// Every distribution key, in file order: rock.x rock.y rock.yaw rock.half_x rock.half_y
// rock.half_z rock.mass rock.friction, camera.offset_x .. camera.rotation_z,
// potentiometer.waist .. potentiometer.finger_right, clutter.x clutter.y.
const std::vector<std::string>& DistributionKeys();

// The distribution `key` names in `config`; nullopt for an unknown key or an optional one left
// out (rock.mass, rock.friction).
std::optional<Distribution> GetDistribution(const CampaignConfig& config, std::string_view key);

// Sets the distribution `key` names (an override, a swept value); false for an unknown key.
bool SetDistribution(CampaignConfig* config, std::string_view key, const Distribution& value);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_CAMPAIGN_CONFIG_H_
