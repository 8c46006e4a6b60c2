#include "tools/campaign/config/external_policies.h"

#include <algorithm>
#include <filesystem>

#include "tools/campaign/config/config_reader.h"

namespace mend::campaign {
namespace {

bool ValidName(const std::string& name) {
  if (name.empty() || name.front() == '-' || name.back() == '-') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

// The command of `table` (a non-empty array of non-empty strings), or empty (reported).
std::vector<std::string> ReadCommand(ConfigReader& r, const toml::table& table,
                                     const std::string& prefix) {
  const std::string key = prefix + ".command";
  const toml::node* node = table.get("command");
  if (node == nullptr) {
    r.Error(table, prefix, "needs a command, e.g. command = [\"python3\", \"my_policy.py\"]");
    return {};
  }
  r.Record(key, *node);
  const toml::array* array = node->as_array();
  if (array == nullptr || array->empty()) {
    r.Error(*node, key,
            array == nullptr ? "expected an array of strings (the program and its arguments), "
                               "got " +
                                   TypeName(*node)
                             : std::string("needs at least the program"));
    return {};
  }
  std::vector<std::string> command;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::optional<std::string> text = element.value<std::string>();
    if (!element.is_string() || text->empty()) {
      r.Error(element, key + "[" + std::to_string(i) + "]",
              element.is_string() ? "must not be empty"
                                  : "expected a string, got " + TypeName(element));
      return {};
    }
    command.push_back(*text);
  }
  return command;
}

void ReadOne(ConfigReader& r, const std::string& name, const toml::node& node,
             const std::filesystem::path& config_dir, CampaignConfig* c) {
  const std::string prefix = "policies." + name;
  r.Record(prefix, node);
  const toml::table* table = node.as_table();
  if (table == nullptr) {
    r.Error(node, prefix, "expected a table ([" + prefix + "]), got " + TypeName(node));
    return;
  }
  if (!ValidName(name)) {
    r.Error(node, prefix, "a policy name is lower-case letters, digits and '-' (e.g. my-policy)");
    return;
  }
  r.CheckKeys(*table, prefix, {"command", "dir", "decision_timeout_s", "images"},
              "[" + prefix + "]");
  const int before = r.reported();
  ExternalPolicySpec spec;
  spec.name = name;
  spec.line = LineOf(node);
  spec.command = ReadCommand(r, *table, prefix);
  std::filesystem::path dir = config_dir;
  if (const std::optional<std::string> given = r.String(*table, prefix, "dir")) {
    dir = std::filesystem::path(*given).is_absolute() ? std::filesystem::path(*given)
                                                      : config_dir / *given;
  }
  std::error_code error;
  const std::filesystem::path full = std::filesystem::absolute(dir, error);
  spec.dir = (error ? dir : full).lexically_normal().string();
  if (spec.dir.size() > 1 && spec.dir.back() == '/') spec.dir.pop_back();
  const ValueRange timeout{0, 3600, /*open_lo=*/true, "a decision timeout", "s"};
  if (const std::optional<double> s = r.Number(*table, prefix, "decision_timeout_s", timeout)) {
    spec.decision_timeout_s = *s;
  }
  if (const toml::node* images = table->get("images")) {
    r.Record(prefix + ".images", *images);
    if (!images->is_boolean()) {
      r.Error(*images, prefix + ".images", "expected true or false, got " + TypeName(*images));
    } else if (images->as_boolean()->get()) {
      r.Error(*images, prefix + ".images",
              "images = true is not implemented yet: the failure message carries no stereo "
              "pair or overview render (leave it out, or false)");
    }
  }
  if (r.reported() == before) c->external_policies.push_back(std::move(spec));
}

}  // namespace

void ReadExternalPolicies(ConfigReader& r, const toml::table& root, CampaignConfig* c) {
  const toml::node* node = root.get("policies");
  if (node == nullptr) return;
  r.Record("policies", *node);
  const toml::table* table = node->as_table();
  if (table == nullptr) {
    r.Error(*node, "policies",
            "expected tables [policies.NAME] (the policy list is [campaign] policies), got " +
                TypeName(*node));
    return;
  }
  const std::filesystem::path config_dir = std::filesystem::path(c->path).parent_path();
  for (const auto& [key, value] : *table) ReadOne(r, std::string(key.str()), value, config_dir, c);
  std::sort(
      c->external_policies.begin(), c->external_policies.end(),
      [](const ExternalPolicySpec& a, const ExternalPolicySpec& b) { return a.line < b.line; });
}

const ExternalPolicySpec* FindExternalPolicy(const CampaignConfig& c, const std::string& name) {
  for (const ExternalPolicySpec& spec : c.external_policies) {
    if (spec.name == name) return &spec;
  }
  return nullptr;
}

}  // namespace mend::campaign
