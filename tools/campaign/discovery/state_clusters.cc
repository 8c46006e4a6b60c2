#include "tools/campaign/discovery/state_clusters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace mend::campaign {
namespace {

using nlohmann::json;

// Trials listed per cluster in summary.md, at most.
constexpr std::size_t kListedTrials = 8;

bool Failed(const DiscoveryRecord& r) {
  return r.kind == "action-failed" && r.observation.labelled;
}

// Every test of the model as read in `r`: "1", "0" or "-".
std::string Readings(const DiscoveryRecord& r, const recovery::OutcomeModel& model) {
  std::string readings;
  for (const recovery::OutcomeTest& test : model.tests) {
    char c = '-';
    for (const TestValue& v : r.observation.tests) {
      if (v.test == test.name && v.read()) c = v.value ? '1' : '0';
    }
    readings += c;
  }
  return readings;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// An uncatalogued state of kind `kind` that MEND's analysis took for `outcome`.
bool TakenFor(const DiscoveryRecord& r, const std::string& kind, const std::string& outcome) {
  const sim::OutcomeLabel& label = r.observation.label;
  return Failed(r) && label.outcome == kUncatalogued &&
         UncataloguedKind(label.description) == kind && r.observation.moa &&
         IdentifiedName(*r.observation.moa) == outcome;
}

PairSeparation Separate(const std::vector<DiscoveryRecord>& records,
                        const recovery::OutcomeModel& model, const std::string& kind,
                        const std::string& outcome) {
  PairSeparation pair{kind, outcome, 0, 0, {}};
  std::vector<std::string> tests;
  std::vector<bool> is_probe;
  for (const recovery::OutcomeTest& test : model.tests) {
    tests.push_back(test.name);
    is_probe.push_back(false);
  }
  for (const DiscoveryRecord& r : records) {
    for (const TestValue& v : r.observation.probes) {
      if (std::find(tests.begin(), tests.end(), v.test) == tests.end()) {
        tests.push_back(v.test);
        is_probe.push_back(true);
      }
    }
  }
  for (std::size_t i = 0; i < tests.size(); ++i) {
    ProbeSeparation s;
    s.test = tests[i];
    s.probe = is_probe[i];
    double seconds = 0;
    int timed = 0;
    for (const DiscoveryRecord& r : records) {
      if (!Failed(r)) continue;
      const sim::OutcomeLabel& label = r.observation.label;
      const bool on_kind = TakenFor(r, kind, outcome);
      if (!on_kind && label.outcome != outcome) continue;
      const TestValue* v = FindReading(r.observation, s.test);
      if (v == nullptr || !v->read()) continue;
      EmpiricalCell& cell = on_kind ? s.on_kind : s.on_outcome;
      ++cell.n;
      if (v->value) ++cell.true_count;
      seconds += v->seconds;
      ++timed;
    }
    s.mean_seconds = timed == 0 ? 0 : seconds / timed;
    pair.tests.push_back(s);
  }
  for (const DiscoveryRecord& r : records) {
    if (!Failed(r)) continue;
    const sim::OutcomeLabel& label = r.observation.label;
    if (label.outcome == outcome) ++pair.outcome_states;
    if (TakenFor(r, kind, outcome)) ++pair.kind_states;
  }
  std::stable_sort(pair.tests.begin(), pair.tests.end(),
                   [](const ProbeSeparation& a, const ProbeSeparation& b) {
                     if (a.separation() != b.separation()) return a.separation() > b.separation();
                     if (a.mean_seconds != b.mean_seconds) return a.mean_seconds < b.mean_seconds;
                     return a.test < b.test;
                   });
  return pair;
}

std::string Mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f", metres * 1000);
  return text;
}

std::string Fraction(const EmpiricalCell& cell) {
  if (cell.n == 0) return "no reading";
  char text[48];
  std::snprintf(text, sizeof text, "%d/%d = %.2f", cell.true_count, cell.n, cell.fraction());
  return text;
}

std::string Counts(const std::map<std::string, int>& counts) {
  std::vector<std::pair<int, std::string>> sorted;
  for (const auto& [name, n] : counts) sorted.push_back({-n, name});
  std::sort(sorted.begin(), sorted.end());
  std::string text;
  for (const auto& [n, name] : sorted) {
    text += (text.empty() ? "" : ", ") + name + " " + std::to_string(-n);
  }
  return text.empty() ? "none" : text;
}

}  // namespace

StateClusters ClusterUncatalogued(const std::vector<DiscoveryRecord>& records,
                                  const recovery::OutcomeModel& model) {
  StateClusters result;
  for (const recovery::OutcomeTest& test : model.tests) result.readings_order.push_back(test.name);
  // catalogued failures by their readings
  std::map<std::string, std::map<std::string, int>> catalogued;
  for (const DiscoveryRecord& r : records) {
    if (Failed(r) && r.observation.label.outcome != kUncatalogued) {
      ++catalogued[Readings(r, model)][r.observation.label.outcome];
    }
  }
  std::map<std::tuple<std::string, std::string, std::string>, StateCluster> by_key;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<double>> reaches;
  for (const DiscoveryRecord& r : records) {
    if (!Failed(r) || r.observation.label.outcome != kUncatalogued) continue;
    const sim::OutcomeLabel& label = r.observation.label;
    const auto key =
        std::make_tuple(UncataloguedKind(label.description), label.pads, Readings(r, model));
    StateCluster& c = by_key[key];
    std::tie(c.kind, c.pads, c.readings) = key;
    c.trials.push_back(r.sample.index);
    if (r.observation.moa) ++c.mistaken_for[IdentifiedName(*r.observation.moa)];
    reaches[key].push_back(label.reach_past_pads);
  }
  for (auto& [key, c] : by_key) {
    std::vector<double>& values = reaches[key];
    c.reach_min = *std::min_element(values.begin(), values.end());
    c.reach_max = *std::max_element(values.begin(), values.end());
    c.reach_median = Median(values);
    if (auto it = catalogued.find(c.readings); it != catalogued.end())
      c.same_readings_as = it->second;
    result.clusters.push_back(std::move(c));
  }
  std::stable_sort(result.clusters.begin(), result.clusters.end(),
                   [](const StateCluster& a, const StateCluster& b) {
                     return a.trials.size() > b.trials.size();
                   });
  // each kind against every catalogued outcome MEND took some of its states for, the most
  // often first
  std::map<std::string, std::map<std::string, int>> mistaken;
  for (const StateCluster& c : result.clusters) {
    for (const auto& [name, n] : c.mistaken_for) mistaken[c.kind][name] += n;
  }
  for (const auto& [kind, counts] : mistaken) {
    std::vector<std::pair<int, std::string>> outcomes;
    for (const std::string& outcome : model.outcomes) {
      if (auto it = counts.find(outcome); it != counts.end())
        outcomes.push_back({-it->second, outcome});
    }
    std::stable_sort(outcomes.begin(), outcomes.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [n, outcome] : outcomes) {
      result.pairs.push_back(Separate(records, model, kind, outcome));
    }
  }
  return result;
}

json StateClustersJson(const StateClusters& s,
                       const std::map<std::string, std::string>& snapshots) {
  json clusters = json::array();
  for (const StateCluster& c : s.clusters) {
    auto snapshot = snapshots.find(c.kind);
    clusters.push_back(
        {{"kind", c.kind},
         {"pads", c.pads},
         {"readings", c.readings},
         {"count", c.trials.size()},
         {"trials", c.trials},
         {"mistaken_for", c.mistaken_for},
         {"same_readings_as", c.same_readings_as},
         {"reach_past_pads_mm",
          {{"min", c.reach_min * 1000},
           {"median", c.reach_median * 1000},
           {"max", c.reach_max * 1000}}},
         {"snapshot", snapshot == snapshots.end() ? json(nullptr) : json(snapshot->second)}});
  }
  json pairs = json::array();
  for (const PairSeparation& p : s.pairs) {
    json tests = json::array();
    for (const ProbeSeparation& t : p.tests) {
      tests.push_back({{"test", t.test},
                       {"probe", t.probe},
                       {"on_kind", {{"true", t.on_kind.true_count}, {"n", t.on_kind.n}}},
                       {"on_outcome", {{"true", t.on_outcome.true_count}, {"n", t.on_outcome.n}}},
                       {"separation", t.separation()},
                       {"mean_seconds", t.mean_seconds}});
    }
    pairs.push_back({{"kind", p.kind},
                     {"outcome", p.outcome},
                     {"kind_states", p.kind_states},
                     {"outcome_states", p.outcome_states},
                     {"tests", tests}});
  }
  return {{"readings_order", s.readings_order}, {"clusters", clusters}, {"separations", pairs}};
}

void StateClustersMarkdown(const StateClusters& s,
                           const std::map<std::string, std::string>& snapshots,
                           std::ostringstream& md) {
  md << "## Clusters of uncatalogued states\n\n";
  if (s.clusters.empty()) {
    md << "None.\n\n";
    return;
  }
  md << "Clustered by the kind of state, the pads resting on the rock and the readings of every "
        "test (";
  for (std::size_t i = 0; i < s.readings_order.size(); ++i) {
    md << (i == 0 ? "" : ", ") << s.readings_order[i];
  }
  md << "; 1 true, 0 false, - no reading). Reach: how far the rock reaches past the centre of "
        "the pad it reaches least, along the sliding vector (mm; negative: short of it).\n\n"
     << "| kind | pads | readings | states | MEND answered | catalogued failures with these "
        "readings | reach min / median / max | snapshot |\n|---|---|---|---|---|---|---|---|\n";
  for (const StateCluster& c : s.clusters) {
    auto snapshot = snapshots.find(c.kind);
    md << "| " << c.kind << " | " << c.pads << " | `" << c.readings << "` | " << c.trials.size()
       << " | " << Counts(c.mistaken_for) << " | " << Counts(c.same_readings_as) << " | "
       << Mm(c.reach_min) << " / " << Mm(c.reach_median) << " / " << Mm(c.reach_max) << " | "
       << (snapshot == snapshots.end() ? std::string("-") : "[image](" + snapshot->second + ")")
       << " |\n";
  }
  md << "\nTrials of the largest clusters:\n\n";
  for (std::size_t i = 0; i < s.clusters.size() && i < 5; ++i) {
    const StateCluster& c = s.clusters[i];
    md << "- " << c.kind << ", " << c.pads << ", `" << c.readings << "`: trials";
    for (std::size_t k = 0; k < c.trials.size() && k < kListedTrials; ++k) md << " " << c.trials[k];
    if (c.trials.size() > kListedTrials) md << " ...";
    md << "\n";
  }
  md << "\n## What separates them\n\n";
  for (const PairSeparation& p : s.pairs) {
    md << "### " << p.kind << " taken for " << p.outcome << " (" << p.kind_states << ") against "
       << p.outcome << " (" << p.outcome_states << ")\n\n"
       << "Each test of the model and each probe read from the failure state: how often it read "
          "true on each; separation |difference| (1: it tells them apart every time).\n\n"
       << "| test | kind | on " << p.kind << " | on " << p.outcome
       << " | separation | simulated s per reading |\n|---|---|---|---|---|---|\n";
    for (const ProbeSeparation& t : p.tests) {
      char numbers[64];
      std::snprintf(numbers, sizeof numbers, "%.2f | %.1f", t.separation(), t.mean_seconds);
      md << "| " << t.test << " | " << (t.probe ? "probe" : "model") << " | " << Fraction(t.on_kind)
         << " | " << Fraction(t.on_outcome) << " | " << numbers << " |\n";
    }
    md << "\n";
  }
}

}  // namespace mend::campaign
