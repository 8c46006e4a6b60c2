#include "tools/campaign/config/campaign_config.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "core/diagnostic.h"
#include "core/suggest.h"
#include "core/text_file.h"
#include "tools/campaign/config/config_reader.h"
#include "tools/campaign/config/config_schema.h"
#include "tools/campaign/config/external_policies.h"
#include "tools/campaign/config/servo_reader.h"
#include "tools/campaign/config/toml_shape.h"

namespace mend::campaign {
namespace {

constexpr double kGroupTolerance = 1e-9;
const std::vector<std::string> kSections = {"campaign",      "task",    "rock",    "camera",
                                            "potentiometer", "servo",   "clutter", "noise",
                                            "sweep",         "policies"};
const std::vector<std::string> kPlans = {"PICKUP", "COLLECT"};

template <typename T, typename U>
void Set(const std::optional<U>& value, T* out) {
  if (value) *out = static_cast<T>(*value);
}

// Section `name` of the file, or null when absent or not a table (reported).
const toml::table* Section(ConfigReader& r, const toml::table& root, const std::string& name) {
  const toml::node* node = root.get(name);
  if (node == nullptr) return nullptr;
  r.Record(name, *node);
  if (node->is_table()) return node->as_table();
  r.Error(*node, name, "expected a table ([" + name + "]), got " + TypeName(*node));
  return nullptr;
}

// The distributions of `section`: keys `extra` besides them are the caller's.
void ReadDistributions(ConfigReader& r, const toml::table& t, const std::string& section,
                       const std::vector<std::string>& extra, CampaignConfig* c) {
  std::vector<std::string> allowed;
  for (const DistributionField& field : DistributionFields()) {
    if (field.section == section) allowed.push_back(field.name);
  }
  allowed.insert(allowed.end(), extra.begin(), extra.end());
  r.CheckKeys(t, section, allowed, "[" + section + "]");
  for (const DistributionField& field : DistributionFields()) {
    if (field.section != section) continue;
    const std::optional<Distribution> d = r.Dist(t, section, field.name, field.range);
    if (d) SetDistribution(c, field.key(), *d);
  }
}

// A name from `known`, reported as unknown with a hint otherwise.
bool KnownName(ConfigReader& r, const toml::node& node, const std::string& key,
               const std::string& what, const std::string& name,
               const std::vector<std::string>& known) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return true;
  std::string hint = core::DidYouMean(name, known);
  if (hint.empty()) {
    hint = "; expected one of ";
    for (std::size_t i = 0; i < known.size(); ++i) hint += (i > 0 ? ", " : "") + known[i];
  }
  r.Error(node, key, "unknown " + what + " '" + name + "'" + hint);
  return false;
}

void ReadPolicies(ConfigReader& r, const toml::table& t, CampaignConfig* c) {
  const toml::node* node = t.get("policies");
  if (node == nullptr) return;
  const std::string key = "campaign.policies";
  r.Record(key, *node);
  const toml::array* array = node->as_array();
  if (array == nullptr || array->empty()) {
    r.Error(*node, key,
            array == nullptr ? "expected an array of policy names, got " + TypeName(*node)
                             : std::string("needs at least one policy"));
    return;
  }
  std::vector<std::string> policies;
  const int before = r.reported();
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_key = key + "[" + std::to_string(i) + "]";
    if (!element.is_string()) {
      r.Error(element, element_key, "expected a policy name, got " + TypeName(element));
      continue;
    }
    const std::string name = element.as_string()->get();
    r.Record(element_key, element);  // the names are checked later (trial/campaign_policies.h)
    if (std::find(policies.begin(), policies.end(), name) != policies.end()) {
      r.Error(element, element_key, "policy '" + name + "' is listed twice");
      continue;
    }
    policies.push_back(name);
  }
  if (r.reported() == before) c->policies = policies;
}

void ReadCampaign(ConfigReader& r, const toml::table& t, CampaignConfig* c) {
  r.CheckKeys(t, "campaign",
              {"name", "trials", "seed", "policies", "budget", "retry_limit", "jobs",
               "trial_sim_limit_s", "trial_wall_limit_s", "outcome_model"},
              "[campaign]");
  Set(r.String(t, "campaign", "name"), &c->name);
  Set(r.Integer(t, "campaign", "trials", 1, kMaxTrials), &c->trials);
  Set(r.Integer(t, "campaign", "seed", 0, std::numeric_limits<int64_t>::max()), &c->seed);
  ReadPolicies(r, t, c);
  Set(r.Integer(t, "campaign", "budget", 0, 100), &c->budget);
  Set(r.Integer(t, "campaign", "retry_limit", 0, 100), &c->retry_limit);
  Set(r.Integer(t, "campaign", "jobs", 0, 1024), &c->jobs);
  const ValueRange limit{0, 1e7, /*open_lo=*/true, "a time limit", "s"};
  Set(r.Number(t, "campaign", "trial_sim_limit_s", limit), &c->trial_sim_limit_s);
  Set(r.Number(t, "campaign", "trial_wall_limit_s", limit), &c->trial_wall_limit_s);
  if (const std::optional<std::string> file = r.String(t, "campaign", "outcome_model")) {
    if (file->empty()) {
      r.Error(LineOf(*t.get("outcome_model")), "campaign.outcome_model",
              "must not be empty (leave it out for the shipped outcome models)");
    } else {
      // absolute, so that the canonical config in a campaign folder names the same file
      const std::filesystem::path given(*file);
      std::error_code error;
      const std::filesystem::path full = std::filesystem::absolute(
          given.is_absolute() ? given : std::filesystem::path(c->path).parent_path() / given,
          error);
      c->outcome_model = (error ? given : full).lexically_normal().string();
    }
  }
}

// A string that must not be empty.
void ReadName(ConfigReader& r, const toml::table& t, const std::string& name, std::string* out) {
  const std::optional<std::string> value = r.String(t, "task", name);
  if (!value) return;
  if (value->empty()) {
    r.Error(LineOf(*t.get(name)), "task." + name, "must not be empty");
    return;
  }
  *out = *value;
}

void ReadTask(ConfigReader& r, const toml::table& t, CampaignConfig* c) {
  r.CheckKeys(t, "task", {"plan", "rock", "station", "scene"}, "[task]");
  if (const std::optional<std::string> plan = r.String(t, "task", "plan"); plan) {
    if (KnownName(r, *t.get("plan"), "task.plan", "plan", *plan, kPlans)) c->plan = *plan;
  }
  ReadName(r, t, "rock", &c->rock);
  ReadName(r, t, "station", &c->station);
  Set(r.String(t, "task", "scene"), &c->scene);
}

void ReadRock(ConfigReader& r, const toml::table& t, CampaignConfig* c) {
  ReadDistributions(r, t, "rock", {"wedged_probability"}, c);
  Set(r.Number(t, "rock", "wedged_probability", ProbabilityRange()), &c->wedged_probability);
}

void ReadClutter(ConfigReader& r, const toml::table& t, CampaignConfig* c) {
  ReadDistributions(r, t, "clutter", {"probability"}, c);
  Set(r.Number(t, "clutter", "probability", ProbabilityRange()), &c->clutter_probability);
}

void ReadSweep(ConfigReader& r, const toml::table& t, int line, CampaignConfig* c) {
  r.CheckKeys(t, "sweep", {"key", "values"}, "[sweep]");
  Sweep sweep;
  const DistributionField* field = nullptr;
  if (const std::optional<std::string> key = r.String(t, "sweep", "key"); key) {
    if (KnownName(r, *t.get("key"), "sweep.key", "distribution key", *key, DistributionKeys())) {
      sweep.key = *key;
      field = FindDistributionField(*key);
    }
  } else if (!t.contains("key")) {
    r.Error(line, "sweep.key", "missing: the distribution to sweep, e.g. \"camera.offset_x\"");
  }
  const toml::node* values = t.get("values");
  if (values == nullptr) {
    r.Error(line, "sweep.values", "missing: the values to sweep, e.g. [0, 0.02, 0.04]");
    return;
  }
  r.Record("sweep.values", *values);
  const toml::array* array = values->as_array();
  if (array == nullptr || array->empty()) {
    r.Error(*values, "sweep.values", "expected a non-empty array of numbers");
    return;
  }
  const int before = r.reported();
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::optional<double> v =
        r.NumberOf(*array->get(i), "sweep.values[" + std::to_string(i) + "]",
                   field != nullptr ? field->range : ValueRange{});
    if (v) sweep.values.push_back(*v);
  }
  if (r.reported() == before && field != nullptr) c->sweep = sweep;
}

// Every injection's probability within its group sums to at most 1, and names are unique.
void CheckInjections(ConfigReader& r, const CampaignConfig& c) {
  std::map<std::string, double> sums;
  std::map<std::string, std::size_t> names;
  for (std::size_t i = 0; i < c.injections.size(); ++i) {
    const ServoInjection& injection = c.injections[i];
    const std::string prefix = "servo.injection[" + std::to_string(i) + "]";
    auto line = [&](const std::string& key) {
      auto it = c.key_lines.find(prefix + "." + key);
      return it != c.key_lines.end() ? it->second : injection.line;
    };
    if (auto [it, added] = names.emplace(injection.name, i); !added) {
      r.Error(line("name"), prefix + ".name",
              "the name '" + injection.name + "' is taken by servo.injection[" +
                  std::to_string(it->second) + "]");
    }
    if (injection.group.empty()) continue;
    double& sum = sums[injection.group];
    const bool was_within = sum <= 1 + kGroupTolerance;
    sum += injection.probability;
    if (was_within && sum > 1 + kGroupTolerance) {
      r.Error(line("probability"), prefix + ".probability",
              "the probabilities of group '" + injection.group + "' sum to " + ExactNumber(sum) +
                  " here; at most 1");
    }
  }
}

std::string Stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

}  // namespace

std::string ConfigError::ToString() const {
  // core's formatter escapes control bytes and bounds the length; a long key is cut
  const std::string shown_key = key.size() > core::kMaxQuotedBytes ? core::QuoteInput(key) : key;
  return core::FormatDiagnostic(core::MakeError(core::SourceLocation{file, line, 0},
                                                (key.empty() ? "" : shown_key + ": ") + message));
}

std::optional<CampaignConfig> ParseCampaignConfig(const std::string& text, const std::string& path,
                                                  std::vector<ConfigError>* errors) {
  std::vector<ConfigError> local;
  if (errors == nullptr) errors = &local;
  toml::table root;
  if (text.size() > core::kMaxConfigFileBytes) {
    errors->push_back(
        {path, 0, "",
         "the file is larger than the limit of " + core::ByteCount(core::kMaxConfigFileBytes)});
    return std::nullopt;
  }
  std::string storage;
  const std::string_view prepared = core::PrepareText(text, &storage);
  if (const std::optional<TomlShapeError> shape = CheckTomlShape(prepared)) {
    errors->push_back({path, shape->line, "", shape->message});
    return std::nullopt;
  }
  try {
    root = toml::parse(prepared, path);
  } catch (const toml::parse_error& e) {
    errors->push_back(
        {path, static_cast<int>(e.source().begin.line), "", std::string(e.description())});
    return std::nullopt;
  }
  CampaignConfig config;
  config.path = path;
  ConfigReader r(path, errors, &config.key_lines);
  r.CheckKeys(root, "", kSections, "a campaign config");
  ReadExternalPolicies(r, root, &config);  // first: [campaign] policies may name them
  if (const toml::table* t = Section(r, root, "campaign")) ReadCampaign(r, *t, &config);
  if (const toml::table* t = Section(r, root, "task")) ReadTask(r, *t, &config);
  if (const toml::table* t = Section(r, root, "rock")) ReadRock(r, *t, &config);
  if (const toml::table* t = Section(r, root, "camera")) {
    ReadDistributions(r, *t, "camera", {}, &config);
  }
  if (const toml::table* t = Section(r, root, "potentiometer")) {
    ReadDistributions(r, *t, "potentiometer", {}, &config);
  }
  if (const toml::table* t = Section(r, root, "servo")) ReadServo(r, *t, &config);
  if (const toml::table* t = Section(r, root, "clutter")) ReadClutter(r, *t, &config);
  if (const toml::table* t = Section(r, root, "noise")) {
    ReadDistributions(r, *t, "noise", {}, &config);
  }
  if (const toml::table* t = Section(r, root, "sweep")) {
    ReadSweep(r, *t, LineOf(*t), &config);
  }
  CheckInjections(r, config);
  if (config.name.empty()) config.name = Stem(path);
  if (r.reported() == 0) return config;
  r.SortByPosition();
  return std::nullopt;
}

std::optional<CampaignConfig> LoadCampaignConfig(const std::string& path,
                                                 std::vector<ConfigError>* errors) {
  core::Parsed<std::string> text = core::ReadTextFile(path, core::kMaxConfigFileBytes);
  if (!text.ok()) {
    if (errors != nullptr) errors->push_back({path, 0, "", text.diagnostics.front().message});
    return std::nullopt;
  }
  return ParseCampaignConfig(*text.value, path, errors);
}

}  // namespace mend::campaign
