#include "tools/campaign/config/servo_reader.h"

#include <algorithm>

#include "core/suggest.h"
#include "tools/campaign/config/config_schema.h"

namespace mend::campaign {
namespace {

// Sections whose keys an override may also write nested: { rock = { half_x = ... } }.
const std::vector<std::string> kOverrideSections = {"rock", "camera", "potentiometer", "clutter"};

std::vector<std::string> InjectionKeys() {
  std::vector<std::string> keys = {"name", "action", "motion", "probability", "group"};
  keys.insert(keys.end(), ArmJointNames().begin(), ArmJointNames().end());
  keys.insert(keys.end(), {"scale", "direction", "overrides"});
  return keys;
}

// A string the injection needs, not empty.
void RequiredString(ConfigReader& r, const toml::table& t, const std::string& prefix,
                    const std::string& name, const std::string& purpose, std::string* out) {
  if (!t.contains(name)) {
    r.Error(t, prefix + "." + name, "missing: " + purpose);
    return;
  }
  const std::optional<std::string> value = r.String(t, prefix, name);
  if (!value) return;
  if (value->empty()) {
    r.Error(LineOf(*t.get(name)), prefix + "." + name, "must not be empty");
    return;
  }
  *out = *value;
}

void Override(ConfigReader& r, toml::source_position line, const std::string& key,
              const std::string& prefix, const toml::node& node, ServoInjection* injection) {
  const std::string entry_key = prefix + "." + key;
  r.Record(entry_key, node);
  const DistributionField* field = FindDistributionField(key);
  if (field == nullptr) {
    std::string hint = core::DidYouMean(key, DistributionKeys());
    if (hint.empty()) hint = "; expected a key such as \"rock.half_x\" or \"camera.offset_x\"";
    r.Error(line, entry_key, "unknown distribution key '" + key + "'" + hint);
    return;
  }
  if (injection->overrides.count(key) > 0) {
    r.Error(line, entry_key, "overridden twice");
    return;
  }
  const std::optional<Distribution> d = r.DistributionOf(node, entry_key, field->range);
  if (d) injection->overrides[key] = *d;
}

void ReadOverrides(ConfigReader& r, const toml::node& node, const std::string& prefix,
                   ServoInjection* injection) {
  const std::string key = prefix + ".overrides";
  r.Record(key, node);
  const toml::table* table = node.as_table();
  if (table == nullptr) {
    r.Error(node, key,
            "expected a table such as { \"rock.half_x\" = { uniform = [0.07, 0.09] } }, got " +
                TypeName(node));
    return;
  }
  for (auto&& [k, v] : *table) {
    const std::string name(k.str());
    const bool nested =
        v.is_table() && std::find(kOverrideSections.begin(), kOverrideSections.end(), name) !=
                            kOverrideSections.end();
    if (!nested) {
      Override(r, k.source().begin, name, key, v, injection);
      continue;
    }
    for (auto&& [sub_key, sub_value] : *v.as_table()) {
      Override(r, sub_key.source().begin, name + "." + std::string(sub_key.str()), key, sub_value,
               injection);
    }
  }
}

// The offset's form: joint distributions, or a scale times a direction.
void ReadOffset(ConfigReader& r, const toml::table& t, const std::string& prefix,
                ServoInjection* injection) {
  bool any_joint = false;
  for (int j = 0; j < kConfigArmJoints; ++j) {
    injection->joints[j] = r.Dist(t, prefix, ArmJointNames()[j], {});
    any_joint = any_joint || t.contains(ArmJointNames()[j]);
  }
  injection->scale = r.Dist(t, prefix, "scale", {});
  const toml::node* scale = t.get("scale");
  const toml::node* direction = t.get("direction");
  if (direction != nullptr) {
    r.Record(prefix + ".direction", *direction);
    const auto numbers = r.NamedNumbers(*direction, prefix + ".direction", ArmJointNames(), {});
    if (numbers) std::copy(numbers->begin(), numbers->end(), injection->direction.begin());
  }
  if (scale != nullptr && any_joint) {
    r.Error(*scale, prefix + ".scale",
            "give either joint distributions (waist, shoulder, ...) or scale with direction, not "
            "both");
  } else if (scale != nullptr && direction == nullptr) {
    r.Error(*scale, prefix + ".scale",
            "a scale needs a direction, e.g. direction = { shoulder = 0.05, boom = 0.04 }");
  } else if (scale == nullptr && direction != nullptr) {
    r.Error(*direction, prefix + ".direction",
            "a direction needs a scale, e.g. scale = { uniform = [0.5, 1.5] }");
  }
}

ServoInjection ReadInjection(ConfigReader& r, const toml::table& t, const std::string& prefix) {
  ServoInjection injection;
  injection.line = LineOf(t);
  r.Record(prefix, t);
  r.CheckKeys(t, prefix, InjectionKeys(), "[[servo.injection]]");
  RequiredString(r, t, prefix, "name", "every injection needs a name (for records and reports)",
                 &injection.name);
  // without an offset and an action, a world variant: only its overrides
  const bool offset = t.contains("scale") || t.contains("direction") ||
                      std::any_of(ArmJointNames().begin(), ArmJointNames().end(),
                                  [&](const std::string& joint) { return t.contains(joint); });
  if (offset || t.contains("action")) {
    RequiredString(r, t, prefix, "action",
                   "the action whose motion the error hits, e.g. \"MOVE-HAND-TO-GRASP\"",
                   &injection.action);
  } else if (!t.contains("overrides")) {
    r.Error(t, prefix,
            "injects nothing: give joint distributions (waist, ...), scale with direction, or "
            "overrides");
  }
  if (auto motion = r.Integer(t, prefix, "motion", 0, 1000)) injection.motion = *motion;
  if (auto p = r.Number(t, prefix, "probability", ProbabilityRange())) injection.probability = *p;
  if (auto group = r.String(t, prefix, "group")) injection.group = *group;
  ReadOffset(r, t, prefix, &injection);
  if (const toml::node* overrides = t.get("overrides")) {
    ReadOverrides(r, *overrides, prefix, &injection);
  }
  return injection;
}

}  // namespace

void ReadServo(ConfigReader& r, const toml::table& t, CampaignConfig* c) {
  r.CheckKeys(t, "servo", {"probability", "sigma", "injection"}, "[servo]");
  if (auto p = r.Number(t, "servo", "probability", ProbabilityRange())) c->servo_probability = *p;
  if (const toml::node* sigma = t.get("sigma")) {
    r.Record("servo.sigma", *sigma);
    const auto numbers = r.NamedNumbers(*sigma, "servo.sigma", ArmJointNames(),
                                        {0, HUGE_VAL, false, "a servo sigma", ""});
    if (numbers) std::copy(numbers->begin(), numbers->end(), c->servo_sigma.begin());
  }
  const toml::node* injections = t.get("injection");
  if (injections == nullptr) return;
  r.Record("servo.injection", *injections);
  const toml::array* array = injections->as_array();
  if (array == nullptr || (!array->empty() && !array->is_array_of_tables())) {
    r.Error(*injections, "servo.injection",
            "expected [[servo.injection]] tables, got " + TypeName(*injections));
    return;
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    const std::string prefix = "servo.injection[" + std::to_string(i) + "]";
    c->injections.push_back(ReadInjection(r, *array->get(i)->as_table(), prefix));
  }
}

}  // namespace mend::campaign
