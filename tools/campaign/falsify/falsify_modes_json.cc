#include "tools/campaign/falsify/falsify_modes_json.h"

#include <filesystem>
#include <map>

namespace mend::campaign {
namespace {

using nlohmann::json;

std::vector<bool> InSet(size_t n, const std::vector<int>& members) {
  std::vector<bool> in(n, false);
  for (int m : members) in[m] = true;
  return in;
}

json Pictures(const std::string& dir, const std::string& id) {
  json files = json::array();
  for (const char* suffix : {"-overview.png", "-closeup.png", "-tree.dot", "-tree.svg"}) {
    const std::string name = "modes/" + id + suffix;
    if (std::filesystem::exists(dir + "/" + name)) files.push_back(name);
  }
  return files;
}

json ModeJson(const ModesInput& in, const FailureMode& mode, size_t index,
              const std::vector<SearchedTrial>& trials, const std::vector<bool>* compare_fails,
              bool pictures) {
  std::map<std::string, int> statuses;
  for (int m : mode.members) ++statuses[trials[m].record.at("status").get<std::string>()];
  json region = json::array();
  for (const RegionKey& r : mode.region) {
    region.push_back(
        {{"key", r.key}, {"lo", r.lo}, {"hi", r.hi}, {"z_lo", r.z_lo}, {"z_hi", r.z_hi}});
  }
  const SearchedTrial& representative = trials[mode.representative];
  json rep = {{"trial", representative.index},
              {"replay", in.replay_command + " --replay " + std::to_string(representative.index)},
              {"status", representative.record.at("status")}};
  json out = {{"id", mode.id},
              {"signature", mode.signature},
              {"size", mode.members.size()},
              {"statuses", statuses},
              {"region", region},
              {"branches", mode.branches},
              {"representative", rep}};
  if (pictures) {
    out["representative"]["replay_matches"] =
        index < in.replay_matches.size() ? json(bool(in.replay_matches[index])) : json(nullptr);
    out["representative"]["pictures"] = Pictures(in.out_dir, mode.id);
  }
  if (compare_fails) {
    int fails = 0;
    for (int m : mode.members) fails += (*compare_fails)[m];
    out["compare"] = {{"policy", in.settings.compare},
                      {"fails", fails},
                      {"succeeds", static_cast<int>(mode.members.size()) - fails}};
  }
  return out;
}

}  // namespace

json EstimateJson(const ProbabilityEstimate& e) {
  return {{"p", e.p},
          {"lo", e.lo},
          {"hi", e.hi},
          {"ess", e.ess ? json(*e.ess) : json(nullptr)},
          {"trusted", e.trusted},
          {"warning", e.warning},
          {"how", e.how}};
}

json ModesJson(const ModesInput& in) {
  const size_t n = in.trials.size();
  int failures = 0, constraints = 0, counterexamples = 0, nominal = 0, nominal_hits = 0;
  std::vector<bool> cx(n, false);
  for (size_t i = 0; i < n; ++i) {
    const json& line = in.lines[i];
    failures += line.at("score").get<double>() < 0;
    constraints += line.at("constraint").get<bool>() && !line.at("counterexample").get<bool>();
    cx[i] = in.trials[i].counterexample;
    counterexamples += cx[i];
    if (line.at("iteration").get<int>() == 0) {
      ++nominal;
      nominal_hits += cx[i];
    }
  }
  json out = {{"config", in.config.name},
              {"method", in.settings.search.method},
              {"policy", in.settings.policy},
              {"budget", in.settings.search.budget},
              {"seed", in.settings.search.seed},
              {"include_constraints", in.settings.include_constraints},
              {"trials", n},
              {"failures", failures},
              {"constraint_failures_excluded", constraints},
              {"counterexamples", counterexamples},
              {"searched_keys", in.space.dims()},
              {"estimate", EstimateJson(in.search.EstimateFor(cx))}};
  ProbabilityEstimate first = WilsonEstimate(nominal_hits, nominal);
  first.how = "plain Monte Carlo on the search's first iteration: its " + std::to_string(nominal) +
              " worlds drawn from the nominal distribution";
  out["nominal_iteration_estimate"] = EstimateJson(first);

  std::vector<bool> compare_fails;
  if (!in.compare.empty()) {
    for (const json& line : in.compare) compare_fails.push_back(line.at("score").get<double>() < 0);
  }
  const bool pictures = !in.replay_matches.empty() || in.modes.empty();
  json modes = json::array();
  for (size_t m = 0; m < in.modes.size(); ++m) {
    json mode = ModeJson(in, in.modes[m], m, in.trials,
                         compare_fails.empty() ? nullptr : &compare_fails, pictures);
    mode["probability"] = EstimateJson(in.search.EstimateFor(InSet(n, in.modes[m].members)));
    modes.push_back(std::move(mode));
  }
  out["modes"] = std::move(modes);
  if (in.compare.empty()) return out;

  // the reverse: the second policy's counterexamples on worlds where the first succeeded
  std::vector<SearchedTrial> reverse = in.trials;
  int both = 0, only_first = 0, only_second = 0;
  for (size_t i = 0; i < n; ++i) {
    reverse[i].record = in.compare[i].at("record");
    const bool second = in.compare[i].at("counterexample").get<bool>();
    const bool first_failed = in.lines[i].at("score").get<double>() < 0;
    reverse[i].counterexample = second && !first_failed;
    both += cx[i] && second;
    only_first += cx[i] && !compare_fails[i];
    only_second += reverse[i].counterexample;
  }
  const std::vector<FailureMode> reverse_modes = ClusterFailureModes(in.config, in.space, reverse);
  json listed = json::array();
  const bool weighted = in.settings.search.method != "ams";
  for (const FailureMode& mode : reverse_modes) {
    json m = ModeJson(in, mode, 0, reverse, nullptr, false);
    m.erase("representative");
    m["trial"] = reverse[mode.representative].index;
    m["probability"] =
        weighted ? EstimateJson(in.search.EstimateFor(InSet(n, mode.members))) : json(nullptr);
    listed.push_back(std::move(m));
  }
  out["compare"] = {
      {"policy", in.settings.compare},
      {"trials", n},
      {"both_fail", both},
      {"only_" + in.settings.policy + "_fails", only_first},
      {"only_" + in.settings.compare + "_fails", only_second},
      {"reverse_modes", listed},
      {"note", weighted ? "every trial of the search replayed under " + in.settings.compare +
                              " on the same world and seed; the reverse modes' probabilities "
                              "use the search's importance weights, which hold for any policy"
                        : "every trial of the search replayed under " + in.settings.compare +
                              "; ams particles follow the first policy's levels, so the reverse "
                              "modes get no probability"}};
  return out;
}

}  // namespace mend::campaign
