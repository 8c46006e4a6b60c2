#include "tools/campaign/summary/campaign_summary.h"

#include <cstdio>
#include <map>
#include <set>

#include "tools/campaign/summary/statistics.h"

namespace mend::campaign {
namespace {

using nlohmann::json;

json Ci(const Interval& interval) {
  return json::array({interval.lo, interval.hi});
}

double Rate(int count, int total) {
  return total == 0 ? 0.0 : double(count) / total;
}

json RateOrNull(int count, int total) {
  return total == 0 ? json(nullptr) : json(Rate(count, total));
}

// The records of one policy, in trial order.
std::vector<const json*> OfPolicy(const std::vector<json>& records, const std::string& policy) {
  std::vector<const json*> out;
  for (const json& r : records) {
    if (r["policy"] == policy) out.push_back(&r);
  }
  return out;
}

// Whether a record's first failure has a true cause only a person can clear: a rock not
// GRASPABLE or not MOVABLE, or one the grip cannot hold (tools/campaign/records/true_causes.h).
bool NeedsAPerson(const json& record) {
  if (record["failures"].empty()) return false;
  for (const json& cause : record["failures"][0]["true_causes"]) {
    const std::string c = cause;
    if (c.rfind("GRASPABLE@", 0) == 0 || c.rfind("MOVABLE@", 0) == 0 || c == "SLIDE-OUT@GRASP") {
      return true;
    }
  }
  return false;
}

json PolicySummary(const std::vector<const json*>& records) {
  int recoverable = 0, recoverable_successes = 0;
  int successes = 0, human_aid = 0, false_success = 0, failed = 0;
  int diagnoses = 0, correct = 0, unknown_cause = 0, failures = 0, moa_runs = 0, moa_right = 0,
      moa_unscored = 0;
  double actions = 0, vision = 0, info = 0, sim_time = 0;
  std::map<std::string, int> statuses;
  for (const json* r : records) {
    successes += (*r)["success"].get<bool>();
    false_success += (*r)["false_success"].get<bool>();
    ++statuses[(*r)["status"].get<std::string>()];
    human_aid += (*r)["status"] == "human_aid";
    actions += (*r)["actions"].get<double>();
    vision += (*r)["vision_calls"].get<double>();
    info += (*r)["info_actions"].get<double>();
    sim_time += (*r)["sim_time_s"].get<double>();
    failed += !(*r)["failures"].empty();
    if (!NeedsAPerson(*r)) {
      ++recoverable;
      recoverable_successes += (*r)["success"].get<bool>();
    }
    for (const json& f : (*r)["failures"]) {
      ++failures;
      if (f["diagnosis_correct"].is_boolean()) {
        ++diagnoses;
        correct += f["diagnosis_correct"].get<bool>();
        unknown_cause += f["true_causes"].empty();
      }
      if (f["identified_outcome"].is_string()) {
        if (f["true_outcome"].is_string()) {
          ++moa_runs;
          moa_right += f["identified_outcome"] == f["true_outcome"];
        } else {
          ++moa_unscored;
        }
      }
    }
  }
  const int n = static_cast<int>(records.size());
  const double denominator = n == 0 ? 1 : n;
  return {{"trials", n},
          {"successes", successes},
          {"success_rate", Rate(successes, n)},
          {"success_ci", Ci(WilsonInterval(successes, n))},
          {"human_aid_rate", Rate(human_aid, n)},
          {"trials_without_constraint", recoverable},
          {"success_rate_without_constraint", Rate(recoverable_successes, recoverable)},
          {"success_ci_without_constraint", Ci(WilsonInterval(recoverable_successes, recoverable))},
          {"false_success_rate", Rate(false_success, n)},
          {"false_successes", false_success},
          {"failed_trials", failed},
          {"failures", failures},
          {"diagnoses", diagnoses},
          {"diagnoses_correct", correct},
          {"diagnoses_without_known_cause", unknown_cause},
          {"diagnosis_accuracy", RateOrNull(correct, diagnoses)},
          {"moa_runs", moa_runs},
          {"moa_correct", moa_right},
          {"moa_runs_unlabelled", moa_unscored},
          {"moa_accuracy", RateOrNull(moa_right, moa_runs)},
          {"mean_actions", actions / denominator},
          {"mean_vision_calls", vision / denominator},
          {"mean_info_actions", info / denominator},
          {"mean_sim_time_s", sim_time / denominator},
          {"status_counts", statuses}};
}

json Paired(const std::vector<const json*>& a, const std::vector<const json*>& b) {
  std::vector<bool> sa, sb;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    sa.push_back((*a[i])["success"].get<bool>());
    sb.push_back((*b[i])["success"].get<bool>());
  }
  const PairedComparison c = ComparePairedOutcomes(sa, sb);
  return {{"difference", c.difference}, {"difference_ci", Ci(c.difference_ci)},
          {"mcnemar_p", c.mcnemar_p},   {"both", c.both},
          {"a_only", c.a_only},         {"b_only", c.b_only},
          {"neither", c.neither}};
}

// The confusion of MOA's identified outcome against the labeller's, over `records`.
json Confusion(const std::vector<const json*>& records, const std::string& policy) {
  std::set<std::string> labels;
  std::map<std::string, std::map<std::string, int>> counts;
  for (const json* r : records) {
    for (const json& f : (*r)["failures"]) {
      if (!f["identified_outcome"].is_string() || !f["true_outcome"].is_string()) continue;
      const std::string truth = f["true_outcome"], identified = f["identified_outcome"];
      labels.insert(truth);
      labels.insert(identified);
      ++counts[truth][identified];
    }
  }
  return {{"policy", policy}, {"labels", labels}, {"counts", counts}};
}

// Per trial, the first failure's true outcome and causes (the same under every policy: the
// policies are paired up to it), from the records of `policy`.
void FirstFailures(const std::vector<const json*>& records, json* summary) {
  std::map<std::string, int> outcomes, causes, triggers;
  int none = 0;
  for (const json* r : records) {
    if ((*r)["failures"].empty()) {
      ++none;
      continue;
    }
    const json& first = (*r)["failures"][0];
    if (first["true_outcome"].is_string()) ++outcomes[first["true_outcome"].get<std::string>()];
    ++triggers[first["action"].get<std::string>() + ": " + first["trigger"].get<std::string>()];
    if (first["true_causes"].empty()) ++causes["(none known)"];
    for (const json& c : first["true_causes"]) ++causes[c.get<std::string>()];
  }
  (*summary)["outcome_frequencies"] = outcomes;
  (*summary)["first_failure_causes"] = causes;
  (*summary)["first_failure_triggers"] = triggers;
  (*summary)["trials_without_failure"] = none;
}

json SweepSummary(const CampaignConfig& config, const std::vector<json>& records) {
  const Sweep& sweep = *config.sweep;
  json per_policy = json::object();
  for (const std::string& policy : config.policies) {
    json points = json::array();
    for (size_t v = 0; v < sweep.values.size(); ++v) {
      int n = 0, s = 0;
      for (const json* r : OfPolicy(records, policy)) {
        if ((*r)["trial"].get<size_t>() % sweep.values.size() != v) continue;
        ++n;
        s += (*r)["success"].get<bool>();
      }
      points.push_back({{"value", sweep.values[v]},
                        {"trials", n},
                        {"successes", s},
                        {"success_rate", Rate(s, n)},
                        {"success_ci", Ci(WilsonInterval(s, n))}});
    }
    per_policy[policy] = points;
  }
  return {{"key", sweep.key}, {"values", sweep.values}, {"per_policy", per_policy}};
}

}  // namespace

json Summarise(const CampaignConfig& config, const std::vector<json>& records) {
  json summary;
  summary["config"] = "config.toml";  // the effective config, beside the summary
  summary["name"] = config.name;
  summary["seed"] = config.seed;
  summary["policies"] = config.policies;
  summary["records"] = records.size();
  std::set<int> trials;
  for (const json& r : records) trials.insert(r["trial"].get<int>());
  summary["trials"] = trials.size();
  json per_policy = json::object();
  for (const std::string& policy : config.policies) {
    per_policy[policy] = PolicySummary(OfPolicy(records, policy));
  }
  summary["per_policy"] = per_policy;
  json paired = json::object();
  for (size_t j = 0; j < config.policies.size(); ++j) {
    for (size_t i = 0; i < j; ++i) {
      const std::string& a = config.policies[j];
      const std::string& b = config.policies[i];
      json pair = Paired(OfPolicy(records, a), OfPolicy(records, b));
      pair["a"] = a;
      pair["b"] = b;
      paired[a + "_vs_" + b] = pair;
    }
  }
  summary["paired"] = paired;
  std::string moa_policy = config.policies.front();
  for (const std::string& p : config.policies) {
    if (p == "mend" || (p == "moa" && moa_policy != "mend")) moa_policy = p;
  }
  summary["moa_confusion"] = Confusion(OfPolicy(records, moa_policy), moa_policy);
  FirstFailures(OfPolicy(records, config.policies.front()), &summary);
  if (config.sweep) summary["sweep"] = SweepSummary(config, records);
  return summary;
}

std::string SummaryTable(const json& summary) {
  std::string text =
      "success: ground truth over every trial; recoverable: over the trials whose first failure "
      "only a person can clear (a rock not GRASPABLE, not MOVABLE or too slippery to hold) left "
      "out\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-7s %7s %17s %11s %9s %9s %10s %10s %8s %7s\n", "policy",
                "success", "95% interval", "recoverable", "human-aid", "false-suc", "diagnosis",
                "moa", "actions", "vision");
  text += line;
  const auto percent = [](const json& v) {
    char b[32];
    if (v.is_null()) return std::string("-");
    std::snprintf(b, sizeof b, "%.1f%%", 100 * v.get<double>());
    return std::string(b);
  };
  for (const json& policy : summary["policies"]) {
    const json& p = summary["per_policy"][policy.get<std::string>()];
    std::snprintf(line, sizeof line,
                  "%-7s %7s  [%5.1f%%, %5.1f%%] %11s %9s %9s %10s %10s %8.1f %7.1f\n",
                  policy.get<std::string>().c_str(), percent(p["success_rate"]).c_str(),
                  100 * p["success_ci"][0].get<double>(), 100 * p["success_ci"][1].get<double>(),
                  percent(p["success_rate_without_constraint"]).c_str(),
                  percent(p["human_aid_rate"]).c_str(), percent(p["false_success_rate"]).c_str(),
                  percent(p["diagnosis_accuracy"]).c_str(), percent(p["moa_accuracy"]).c_str(),
                  p["mean_actions"].get<double>(), p["mean_vision_calls"].get<double>());
    text += line;
  }
  for (const auto& [name, pair] : summary["paired"].items()) {
    if (pair["b"] != "none" && !(pair["a"] == "mend")) continue;
    std::snprintf(line, sizeof line,
                  "%-16s difference %+6.1f%% [%+6.1f%%, %+6.1f%%], McNemar p %.3g\n", name.c_str(),
                  100 * pair["difference"].get<double>(),
                  100 * pair["difference_ci"][0].get<double>(),
                  100 * pair["difference_ci"][1].get<double>(), pair["mcnemar_p"].get<double>());
    text += line;
  }
  return text;
}

}  // namespace mend::campaign
