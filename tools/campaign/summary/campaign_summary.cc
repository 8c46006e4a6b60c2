#include "tools/campaign/summary/campaign_summary.h"

#include <algorithm>
#include <cstdio>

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

// Whether a record's first failure has a true cause only a person can clear: a rock not
// GRASPABLE or not MOVABLE, or one the grip cannot hold (tools/campaign/trial/true_causes.h).
bool NeedsAPerson(const json& record) {
  if (record.at("failures").empty()) return false;
  for (const json& cause : record.at("failures")[0].at("true_causes")) {
    const std::string c = cause;
    // SLIDE-OUT@LIFT and @TRANSPORT come only from the grip rule (5)
    if (c.rfind("GRASPABLE@", 0) == 0 || c.rfind("MOVABLE@", 0) == 0 || c == "SLIDE-OUT@GRASP" ||
        c == "SLIDE-OUT@LIFT" || c == "SLIDE-OUT@TRANSPORT") {
      return true;
    }
  }
  return false;
}

json Paired(const PairedComparison& c, const std::string& a, const std::string& b) {
  return {{"difference", c.difference},
          {"difference_ci", Ci(c.difference_ci)},
          {"mcnemar_p", c.mcnemar_p},
          {"both", c.both},
          {"a_only", c.a_only},
          {"b_only", c.b_only},
          {"neither", c.neither},
          {"a", a},
          {"b", b}};
}

}  // namespace

SummaryAccumulator::SummaryAccumulator(const CampaignConfig& config) : config_(config) {
  const std::size_t sweep_values = config_.sweep ? config_.sweep->values.size() : 0;
  for (const std::string& policy : config_.policies) {
    per_policy_[policy].sweep.assign(sweep_values, {0, 0});
  }
  const std::size_t n = config_.policies.size();
  pairs_.resize(n * (n - (n > 0)) / 2);
  if (!config_.policies.empty()) moa_policy_ = config_.policies.front();
  for (const std::string& p : config_.policies) {
    if (p == "mend" || (p == "moa" && moa_policy_ != "mend")) moa_policy_ = p;
  }
}

void SummaryAccumulator::Add(const json& record) {
  ++records_;
  const int trial = record.at("trial").get<int>();
  if (trial_ != trial) {
    PairCurrentTrial(&pairs_);
    trial_success_.clear();
    trial_ = trial;
    ++trials_;
  }
  const auto policy = record.find("policy");
  if (policy == record.end() || !policy->is_string()) return;
  const std::string& name = policy->get_ref<const std::string&>();
  const auto totals = per_policy_.find(name);
  if (totals == per_policy_.end()) return;  // not a policy of the config
  AddToPolicy(record, &totals->second);
  trial_success_.emplace(name, record.at("success").get<bool>());
  if (name == moa_policy_) AddToConfusion(record);
  if (name == config_.policies.front()) AddFirstFailure(record);
}

void SummaryAccumulator::AddToPolicy(const json& r, PolicyTotals* t) const {
  ++t->records;
  t->successes += r.at("success").get<bool>();
  t->false_success += r.at("false_success").get<bool>();
  ++t->statuses[r.at("status").get<std::string>()];
  t->human_aid += r.at("status") == "human_aid";
  t->actions += r.at("actions").get<double>();
  t->vision += r.at("vision_calls").get<double>();
  t->info += r.at("info_actions").get<double>();
  t->sim_time += r.at("sim_time_s").get<double>();
  t->failed += !r.at("failures").empty();
  if (!NeedsAPerson(r)) {
    ++t->recoverable;
    t->recoverable_successes += r.at("success").get<bool>();
  }
  for (const json& f : r.at("failures")) {
    ++t->failures;
    if (f.at("diagnosis_correct").is_boolean()) {
      ++t->diagnoses;
      t->correct += f.at("diagnosis_correct").get<bool>();
      t->unknown_cause += f.at("true_causes").empty();
    }
    if (f.at("identified_outcome").is_string()) {
      if (f.at("true_outcome").is_string()) {
        ++t->moa_runs;
        t->moa_right += f.at("identified_outcome") == f.at("true_outcome");
      } else {
        ++t->moa_unscored;
      }
    }
  }
  if (!t->sweep.empty()) {
    std::pair<int, int>& point = t->sweep[r.at("trial").get<std::size_t>() % t->sweep.size()];
    ++point.first;
    point.second += r.at("success").get<bool>();
  }
}

// The confusion of MOA's identified outcome against the labeller's.
void SummaryAccumulator::AddToConfusion(const json& r) {
  for (const json& f : r.at("failures")) {
    if (!f.at("identified_outcome").is_string() || !f.at("true_outcome").is_string()) continue;
    const std::string truth = f.at("true_outcome"), identified = f.at("identified_outcome");
    labels_.insert(truth);
    labels_.insert(identified);
    ++confusion_[truth][identified];
  }
}

// The trial's first failure: its true outcome and causes (the same under every policy: the
// policies are paired up to it).
void SummaryAccumulator::AddFirstFailure(const json& r) {
  if (r.at("failures").empty()) {
    ++without_failure_;
    return;
  }
  const json& first = r.at("failures")[0];
  if (first.at("true_outcome").is_string())
    ++outcomes_[first.at("true_outcome").get<std::string>()];
  ++triggers_[first.at("action").get<std::string>() + ": " +
              first.at("trigger").get<std::string>()];
  if (first.at("true_causes").empty()) ++causes_["(none known)"];
  for (const json& c : first.at("true_causes")) ++causes_[c.get<std::string>()];
}

void SummaryAccumulator::PairCurrentTrial(std::vector<PairTable>* tables) const {
  std::size_t k = 0;
  for (std::size_t j = 0; j < config_.policies.size(); ++j) {
    const auto a = trial_success_.find(config_.policies[j]);
    for (std::size_t i = 0; i < j; ++i, ++k) {
      const auto b = trial_success_.find(config_.policies[i]);
      if (a == trial_success_.end() || b == trial_success_.end()) continue;
      PairTable& t = (*tables)[k];
      ++(a->second ? (b->second ? t.both : t.a_only) : (b->second ? t.b_only : t.neither));
    }
  }
}

json SummaryAccumulator::Finish() const {
  json summary;
  summary["config"] = "config.toml";  // the effective config, beside the summary
  summary["name"] = config_.name;
  summary["seed"] = config_.seed;
  summary["policies"] = config_.policies;
  summary["records"] = records_;
  summary["trials"] = trials_;
  json per_policy = json::object();
  for (const std::string& policy : config_.policies) {
    const PolicyTotals& t = per_policy_.at(policy);
    const int n = t.records;
    const double denominator = n == 0 ? 1 : n;
    per_policy[policy] = {
        {"trials", n},
        {"successes", t.successes},
        {"success_rate", Rate(t.successes, n)},
        {"success_ci", Ci(WilsonInterval(t.successes, n))},
        {"human_aid_rate", Rate(t.human_aid, n)},
        {"trials_without_constraint", t.recoverable},
        {"success_rate_without_constraint", Rate(t.recoverable_successes, t.recoverable)},
        {"success_ci_without_constraint",
         Ci(WilsonInterval(t.recoverable_successes, t.recoverable))},
        {"false_success_rate", Rate(t.false_success, n)},
        {"false_successes", t.false_success},
        {"failed_trials", t.failed},
        {"failures", t.failures},
        {"diagnoses", t.diagnoses},
        {"diagnoses_correct", t.correct},
        {"diagnoses_without_known_cause", t.unknown_cause},
        {"diagnosis_accuracy", RateOrNull(t.correct, t.diagnoses)},
        {"moa_runs", t.moa_runs},
        {"moa_correct", t.moa_right},
        {"moa_runs_unlabelled", t.moa_unscored},
        {"moa_accuracy", RateOrNull(t.moa_right, t.moa_runs)},
        {"mean_actions", t.actions / denominator},
        {"mean_vision_calls", t.vision / denominator},
        {"mean_info_actions", t.info / denominator},
        {"mean_sim_time_s", t.sim_time / denominator},
        {"status_counts", t.statuses}};
  }
  summary["per_policy"] = per_policy;
  std::vector<PairTable> tables = pairs_;
  PairCurrentTrial(&tables);
  json paired = json::object();
  std::size_t k = 0;
  for (std::size_t j = 0; j < config_.policies.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i, ++k) {
      const std::string& a = config_.policies[j];
      const std::string& b = config_.policies[i];
      const PairTable& t = tables[k];
      paired[a + "_vs_" + b] = Paired(ComparePaired(t.both, t.a_only, t.b_only, t.neither), a, b);
    }
  }
  summary["paired"] = paired;
  summary["moa_confusion"] = {{"policy", moa_policy_}, {"labels", labels_}, {"counts", confusion_}};
  summary["outcome_frequencies"] = outcomes_;
  summary["first_failure_causes"] = causes_;
  summary["first_failure_triggers"] = triggers_;
  summary["trials_without_failure"] = without_failure_;
  if (config_.sweep) {
    const Sweep& sweep = *config_.sweep;
    json sweep_per_policy = json::object();
    for (const std::string& policy : config_.policies) {
      json points = json::array();
      const PolicyTotals& t = per_policy_.at(policy);
      for (std::size_t v = 0; v < sweep.values.size(); ++v) {
        const auto [n, s] = t.sweep[v];
        points.push_back({{"value", sweep.values[v]},
                          {"trials", n},
                          {"successes", s},
                          {"success_rate", Rate(s, n)},
                          {"success_ci", Ci(WilsonInterval(s, n))}});
      }
      sweep_per_policy[policy] = points;
    }
    summary["sweep"] = {
        {"key", sweep.key}, {"values", sweep.values}, {"per_policy", sweep_per_policy}};
  }
  return summary;
}

json Summarise(const CampaignConfig& config, const std::vector<json>& records) {
  SummaryAccumulator summary(config);
  for (const json& record : records) summary.Add(record);
  return summary.Finish();
}

std::string SummaryTable(const json& summary) {
  std::string text =
      "success: ground truth over every trial; recoverable: over the trials whose first failure "
      "only a person can clear (a rock not GRASPABLE, not MOVABLE or too slippery to hold) left "
      "out\n";
  char line[512];
  // the names' column: 7 wide, wider for a longer name (a policy of one's own, say)
  int width = 7, pair_width = 16;
  for (const json& policy : summary["policies"]) {
    width = std::max(width, static_cast<int>(policy.get_ref<const std::string&>().size()));
  }
  // against the floor, and mend against the rest and the rest against mend (a policy of
  // one's own listed after mend, an external one say, is read against it)
  const auto shown = [](const json& pair) {
    return pair["b"] == "none" || pair["a"] == "mend" || pair["b"] == "mend";
  };
  for (const auto& [name, pair] : summary["paired"].items()) {
    if (shown(pair)) pair_width = std::max(pair_width, static_cast<int>(name.size()));
  }
  std::snprintf(line, sizeof line, "%-*s %7s %17s %11s %9s %9s %10s %10s %8s %7s\n", width,
                "policy", "success", "95% interval", "recoverable", "human-aid", "false-suc",
                "diagnosis", "moa", "actions", "vision");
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
                  "%-*s %7s  [%5.1f%%, %5.1f%%] %11s %9s %9s %10s %10s %8.1f %7.1f\n", width,
                  policy.get<std::string>().c_str(), percent(p["success_rate"]).c_str(),
                  100 * p["success_ci"][0].get<double>(), 100 * p["success_ci"][1].get<double>(),
                  percent(p["success_rate_without_constraint"]).c_str(),
                  percent(p["human_aid_rate"]).c_str(), percent(p["false_success_rate"]).c_str(),
                  percent(p["diagnosis_accuracy"]).c_str(), percent(p["moa_accuracy"]).c_str(),
                  p["mean_actions"].get<double>(), p["mean_vision_calls"].get<double>());
    text += line;
  }
  for (const auto& [name, pair] : summary["paired"].items()) {
    if (!shown(pair)) continue;
    std::snprintf(line, sizeof line,
                  "%-*s difference %+6.1f%% [%+6.1f%%, %+6.1f%%], McNemar p %.3g\n", pair_width,
                  name.c_str(), 100 * pair["difference"].get<double>(),
                  100 * pair["difference_ci"][0].get<double>(),
                  100 * pair["difference_ci"][1].get<double>(), pair["mcnemar_p"].get<double>());
    text += line;
  }
  return text;
}

}  // namespace mend::campaign
