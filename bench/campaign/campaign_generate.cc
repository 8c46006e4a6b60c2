// A synthetic campaign for the scale bench (bench/campaign/million.sh): N trials under every
// policy of a config, written as S shard directories, each what `mend campaign --shard I/S`
// writes (config.toml, shard.txt, provenance.json, results.jsonl, timing.jsonl), or with
// --shards 0 as one directory as `mend campaign --merge` writes it. The records have the keys
// and shapes of real ones (tools/campaign/records/trial_record.cc; the world of trial 0 of
// smoke.toml), with trial, seed (sim::TrialSeed), policy, success, status and failures drawn
// from the trial's seed, so that the summary is not trivial. No physics runs.
//   build/bench/campaign/bench_campaign_generate --out DIR [--trials N] [--shards S]
//       [--config FILE]      N = 10^6, S = 100, FILE = bench/campaigns/smoke.toml
//   build/bench/campaign/bench_campaign_generate --finish DIR
//       summary.json and report.html of DIR as FinishCampaign writes them (no pictures)
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model_parser.h"
#include "sim/errors/random_stream.h"
#include "tools/campaign/config/canonical_toml.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/runner/campaign_finish.h"
#include "tools/campaign/runner/campaign_runner.h"
#include "tools/campaign/runner/provenance.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
const std::string kData = MEND_BENCH_DATA_DIR;

// The world of trial 0 of smoke.toml, as its records hold it.
constexpr const char* kWorld = R"({"camera.offset_x":0.005761812181725834,
"camera.offset_y":-0.0006289388935343827,"camera.offset_z":-0.002603618617512633,
"camera.rotation_x":0.0,"camera.rotation_y":0.0,"camera.rotation_z":0.0,"clutter":true,
"clutter.x":0.45,"clutter.y":-0.3,"injections":[{"action":"MOVE-HAND-TO-GRASP","motion":1,
"name":"mhtg-waist","offset":[-0.04,0.0,0.0,0.0,0.0,0.0]}],
"potentiometer.boom":0.00013407575094868902,"potentiometer.finger_left":0.0,
"potentiometer.finger_right":0.0,"potentiometer.hand_roll":-0.0005172780552734708,
"potentiometer.shoulder":-0.00041453547415696575,"potentiometer.waist":0.00022748446469695867,
"potentiometer.wrist_pitch":0.0004244746082295022,"potentiometer.wrist_roll":0.0009674018215758731,
"rock.half_x":0.0342899079305299,"rock.half_y":0.03094024935607867,"rock.half_z":0.05,
"rock.mass":4.0,"rock.x":0.609939478794547,"rock.y":0.012582107943141515,
"rock.yaw":-0.032345411503205884,"wedged":false})";

// A first failure as the smoke campaign meets them.
struct FailureKind {
  const char* action;
  const char* label;
  int node;
  const char* trigger;
  const char* cause;    // "" none known
  const char* outcome;  // "" not labelled
  const char* reason;   // the explanation's leaf reason
  bool needs_a_person;
};
constexpr FailureKind kFailures[] = {
    {"MOVE-HAND-TO-GRASP(ROCK1)", "NODE-C", 2, "SATURATION", "SERVO-ERROR@MOVE-HAND-TO-GRASP",
     "OUTSIDE-GRASP", "SERVO-ERROR", false},
    {"GRASP(ROCK1)", "NODE-D", 3, "FINGERS-CLOSED", "INACCURACY@LOCATE", "IN-GRASP",
     "LOCATION-INCORRECT", false},
    {"APPROACH(ROCK1)", "NODE-B", 1, "SATURATION", "COLLISION@APPROACH", "", "COLLISION", false},
    {"GRASP(ROCK1)", "NODE-D", 3, "TOLERANCE-EXCEEDED", "GRASPABLE@GRASP", "PALM-TOUCH",
     "NOT-GRASPABLE", true},
    {"LIFT(ROCK1)", "NODE-E", 4, "FORCE-EXCEEDED", "MOVABLE@LIFT", "", "NOT-MOVABLE", true},
    {"GRASP(ROCK1)", "NODE-D", 3, "FINGERS-CLOSED", "", "LEFT-TOUCH", "SLID", false},
};
constexpr const char* kOutcomes[] = {"IN-GRASP", "OUTSIDE-GRASP", "LEFT-TOUCH", "PALM-TOUCH"};

json FailureJson(const FailureKind& kind, const std::string& policy, const char* decision,
                 std::mt19937_64& rng) {
  const bool explains = policy == "fra" || policy == "mend";
  const bool identifies = (policy == "moa" || policy == "mend") && *kind.outcome;
  const std::string cause = *kind.cause ? kind.cause : "COLLISION@GRASP";
  const bool right = rng() % 10 < 6;
  const std::string explained = right ? cause : "SERVO-ERROR@MOVE-HAND-TO-GRASP";
  json f = {{"node", kind.node},
            {"label", kind.label},
            {"action", kind.action},
            {"trigger", kind.trigger},
            {"true_causes", *kind.cause ? json::array({kind.cause}) : json::array()},
            {"decision", decision},
            {"explanation", nullptr},
            {"diagnosis_correct", nullptr},
            {"identified_outcome", nullptr},
            {"true_outcome", *kind.outcome ? json(kind.outcome) : json(nullptr)}};
  if (explains) {
    f["explanation"] = {
        {"kind", explained},
        {"type", "operational"},
        {"reason", kind.reason},
        {"action", kind.action},
        {"chain", {{{"type", "operational"}, {"reason", kind.reason}, {"action", kind.action}}}}};
    f["diagnosis_correct"] = *kind.cause && explained == cause;
  }
  if (identifies) f["identified_outcome"] = rng() % 4 ? kind.outcome : kOutcomes[rng() % 4];
  return f;
}

// The record of trial `trial` under the policy `p` of `policies`, as one line of text.
std::string RecordLine(int trial, uint64_t seed, const std::vector<std::string>& policies,
                       std::size_t p, const std::string& world) {
  static constexpr double kRecovers[] = {0.0, 0.4, 0.25, 0.6, 0.55, 0.7};
  const std::string& policy = policies[p];
  std::mt19937_64 world_rng(seed);  // the same for every policy: they are paired
  const bool fails = world_rng() % 100 < 62;
  const FailureKind& kind = kFailures[world_rng() % std::size(kFailures)];
  std::mt19937_64 rng(seed ^ (0x9e3779b97f4a7c15ull * (p + 1)));
  const bool retries = policy != "none";
  const bool recovers = fails && retries && !kind.needs_a_person &&
                        double(rng() % 1000) < 1000 * kRecovers[std::min<std::size_t>(p, 5)];
  const bool success = !fails || recovers;
  std::string status = success               ? "success"
                       : !retries            ? "aborted"
                       : kind.needs_a_person ? "human_aid"
                                             : "budget_exhausted";
  if (rng() % 10000 == 0) status = rng() % 2 ? "sim_error" : "timeout";
  json failures = json::array();
  if (fails) {
    const char* decision = recovers ? "patched" : status == "human_aid" ? "human_aid" : "aborted";
    failures.push_back(FailureJson(kind, policy, decision, rng));
    if (recovers && rng() % 5 == 0) {
      failures.push_back(FailureJson(kFailures[rng() % 3], policy, "patched", rng));
    }
  }
  const int actions = 4 + 2 * static_cast<int>(failures.size()) + static_cast<int>(rng() % 3);
  const bool moa = (policy == "moa" || policy == "mend") && fails;
  const bool ok = success && status == "success";
  json record = {{"trial", trial},
                 {"seed", seed},
                 {"policy", policy},
                 {"status", status},
                 {"success", ok},
                 {"believed_success", ok},
                 {"false_success", false},
                 {"actions", actions},
                 {"info_actions", moa ? 1 + static_cast<int>(rng() % 3) : 0},
                 {"vision_calls", 1 + (policy == "replan" ? static_cast<int>(failures.size()) : 0)},
                 {"sim_time_s", 2.5 + 0.4 * actions + 1e-3 * static_cast<double>(rng() % 1000)},
                 {"failures", failures},
                 {"verdict", ok ? "rose 0.052 m, held by both fingers"
                                : "rose 0.000 m, not held by both fingers"}};
  if (status == "sim_error" || status == "timeout") record["error"] = "synthetic";
  // "world" sorts last: splice the trial's world text in rather than dump it for every policy
  std::string line = record.dump();
  line.pop_back();
  return line + ",\"world\":" + world + "}\n";
}

// One campaign directory being written.
struct OutDir {
  std::FILE* results = nullptr;
  std::FILE* timing = nullptr;
};

OutDir Open(const fs::path& dir, const std::string& config_text, const json& provenance,
            const std::string& shard) {
  fs::create_directories(dir);
  mend::campaign::WriteFileAtomically((dir / "config.toml").string(), config_text);
  mend::campaign::WriteFileAtomically((dir / "provenance.json").string(),
                                      provenance.dump(2) + "\n");
  if (!shard.empty()) mend::campaign::WriteFileAtomically((dir / "shard.txt").string(), shard);
  OutDir out{std::fopen((dir / "results.jsonl").string().c_str(), "wb"),
             std::fopen((dir / "timing.jsonl").string().c_str(), "wb")};
  if (!out.results || !out.timing) {
    std::fprintf(stderr, "cannot write into %s\n", dir.c_str());
    std::exit(1);
  }
  return out;
}

int Generate(const std::string& out, int trials, int shards, const std::string& config_path) {
  std::vector<mend::campaign::ConfigError> errors;
  std::optional<mend::campaign::CampaignConfig> config =
      mend::campaign::LoadCampaignConfig(config_path, &errors);
  if (!config) {
    std::fprintf(stderr, "%s: the config does not parse\n", config_path.c_str());
    return 2;
  }
  config->trials = trials;
  const std::string config_text = mend::campaign::CanonicalToml(*config);
  const json provenance = mend::campaign::CampaignProvenance(*config, kData);
  std::vector<OutDir> dirs;
  for (int i = 0; i < std::max(shards, 1); ++i) {
    dirs.push_back(shards == 0 ? Open(out, config_text, provenance, "")
                               : Open(fs::path(out) / ("shard-" + std::to_string(i)), config_text,
                                      provenance, mend::campaign::ShardName(i, shards)));
  }
  json world = json::parse(kWorld);
  for (int t = 0; t < trials; ++t) {
    const uint64_t seed = mend::sim::TrialSeed(config->seed, t);
    world["rock.x"] = 0.58 + 0.04 * double(seed % 1000) / 1000;
    const std::string world_text = world.dump();
    const OutDir& dir = dirs[shards == 0 ? 0 : t % shards];
    for (std::size_t p = 0; p < config->policies.size(); ++p) {
      const std::string line = RecordLine(t, seed, config->policies, p, world_text);
      const json timing = {{"trial", t},
                           {"policy", config->policies[p]},
                           {"wall_time_s", 0.05 + double(seed % 997) / 1000}};
      const std::string timing_line = timing.dump() + "\n";
      std::fwrite(line.data(), 1, line.size(), dir.results);
      std::fwrite(timing_line.data(), 1, timing_line.size(), dir.timing);
    }
  }
  bool ok = true;
  for (OutDir& dir : dirs) ok = std::fclose(dir.results) == 0 && std::fclose(dir.timing) == 0 && ok;
  if (!ok) std::fprintf(stderr, "write failed (disk full?)\n");
  return ok ? 0 : 1;
}

int Finish(const std::string& dir) {
  std::vector<mend::campaign::ConfigError> errors;
  auto config = mend::campaign::LoadCampaignConfig(dir + "/config.toml", &errors);
  auto knowledge = mend::core::LoadDefaultKnowledge(kData);
  auto models = mend::recovery::LoadOutcomeModelFiles(
      mend::recovery::DefaultOutcomeModelFiles(kData), *knowledge.value);
  if (!config || !knowledge.ok() || !models.ok()) {
    std::fprintf(stderr, "%s: cannot load the config, the knowledge or the models\n", dir.c_str());
    return 2;
  }
  mend::campaign::FinishOptions options;
  options.dir = dir;
  options.data_dir = kData;
  options.pictures = false;
  mend::campaign::FinishCampaign(*config, options, *knowledge.value, &*models.value);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out, finish, config = kData + "/bench/campaigns/smoke.toml";
  int trials = 1'000'000, shards = 100;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--out")
      out = value;
    else if (flag == "--finish")
      finish = value;
    else if (flag == "--config")
      config = value;
    else if (flag == "--trials")
      trials = std::atoi(value.c_str());
    else if (flag == "--shards")
      shards = std::atoi(value.c_str());
    else
      out.clear(), finish.clear(), i = argc;
  }
  if (!finish.empty()) return Finish(finish);
  if (out.empty() || trials < 0 || shards < 0) {
    std::fprintf(stderr,
                 "usage: %s --out DIR [--trials N] [--shards S (0: one merged directory)] "
                 "[--config FILE]\n       %s --finish DIR\n",
                 argv[0], argv[0]);
    return 2;
  }
  return Generate(out, trials, shards, config);
}
