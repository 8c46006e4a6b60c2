#include "tools/campaign/report/record_digest.h"

#include <optional>

#include "tools/campaign/report/report_html.h"
#include "tools/campaign/report/report_json.h"

namespace mend::campaign {

using nlohmann::json;

void RecordDigest::Add(const json& r) {
  ++records_;
  if (const std::optional<double> info = Num(r, "info_actions")) {
    Mean& mean = info_actions_[Str(r, "policy")];
    mean.sum += *info;
    mean.count += 1;
  }
  for (const json& f : Get(r, "failures")) {
    const json& e = Get(f, "explanation");
    const std::string kind = Str(e, "kind");
    if (captions_.count(kind)) continue;
    std::string text = "trial " + Count(Num(r, "trial")) + ", policy " + Str(r, "policy");
    if (!Str(f, "action").empty()) text += ", " + Str(f, "action");
    captions_[kind] = Str(e, "reason").empty() ? text : text + ": " + Str(e, "reason");
  }
}

RecordDigest::Mean RecordDigest::InfoActions(const std::string& policy) const {
  const auto it = info_actions_.find(policy);
  return it == info_actions_.end() ? Mean{} : it->second;
}

std::string RecordDigest::Caption(const std::string& kind) const {
  const auto it = captions_.find(kind);
  return it == captions_.end() ? "" : it->second;
}

}  // namespace mend::campaign
