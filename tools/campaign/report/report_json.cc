#include "tools/campaign/report/report_json.h"

namespace mend::campaign {

using nlohmann::json;

const json& Get(const json& j, const std::string& key) {
  static const json kNull;
  if (!j.is_object()) return kNull;
  auto it = j.find(key);
  return it == j.end() ? kNull : *it;
}

const json& Obj(const json& j) {
  static const json kEmpty = json::object();
  return j.is_object() ? j : kEmpty;
}

std::optional<double> Num(const json& j, const std::string& key) {
  const json& v = Get(j, key);
  return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}

std::string Str(const json& j, const std::string& key) {
  const json& v = Get(j, key);
  return v.is_string() ? v.get<std::string>() : "";
}

bool ReadInterval(const json& j, const std::string& key, std::optional<double>* lo,
                  std::optional<double>* hi) {
  const json& v = Get(j, key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) return false;
  *lo = v[0].get<double>();
  *hi = v[1].get<double>();
  return true;
}

std::vector<std::string> Policies(const json& summary) {
  std::vector<std::string> policies;
  for (const json& p : Get(summary, "policies")) {
    if (p.is_string()) policies.push_back(p.get<std::string>());
  }
  if (policies.empty() && Get(summary, "per_policy").is_object()) {
    for (const auto& [p, stats] : Get(summary, "per_policy").items()) policies.push_back(p);
  }
  return policies;
}

const json& Stats(const json& summary, const std::string& policy) {
  return Get(Get(summary, "per_policy"), policy);
}

}  // namespace mend::campaign
