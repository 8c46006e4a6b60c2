#include "tools/campaign/discovery/discovery_report.h"

#include <cctype>
#include <cstdio>
#include <set>
#include <sstream>

namespace mend::campaign {
namespace {

using nlohmann::json;

std::string Fixed(double value, int digits = 2) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string Entry(const std::optional<int>& entry) {
  return entry ? std::to_string(*entry) : "-";
}

json SampleJson(const DiscoverySample& s) {
  return {{"world", WorldToJson(s.world)}, {"servo_kind", s.servo_kind}};
}

json MoaJson(const MoaValue& moa) {
  json runs = json::array();
  for (const MoaTestValue& run : moa.tests_run) {
    json value = run.status == "read" ? json(run.value) : json(nullptr);
    runs.push_back({{"test", run.test},
                    {"status", run.status},
                    {"value", value},
                    {"eliminated", run.eliminated}});
  }
  return runs;
}

json MinimumTestsJson(const MinimumTests& m) {
  json pairs = json::array();
  for (const auto& [a, b] : m.unseparated) pairs.push_back({a, b});
  return {{"tests", m.tests},
          {"size", m.tests.size()},
          {"sufficient", m.sufficient},
          {"optimal", m.optimal},
          {"unseparated", pairs}};
}

json MatricesJson(const DiscoveryTables& t, json* derived, json* shipped) {
  json empirical = json::object();
  for (std::size_t i = 0; i < t.tests.size(); ++i) {
    for (std::size_t o = 0; o < t.outcomes.size(); ++o) {
      const EmpiricalCell& cell = t.empirical[i][o];
      empirical[t.tests[i]][t.outcomes[o]] = {
          {"true", cell.true_count},
          {"n", cell.n},
          {"fraction", cell.n == 0 ? json(nullptr) : json(cell.fraction())}};
      const std::optional<int>& d = t.derived[i][o];
      (*derived)[t.tests[i]][t.outcomes[o]] = d ? json(*d) : json(nullptr);
      (*shipped)[t.tests[i]][t.outcomes[o]] = t.shipped[i][o];
    }
  }
  return empirical;
}

json ContradictionsJson(const DiscoveryTables& t) {
  json list = json::array();
  for (const Contradiction& c : t.contradictions) {
    list.push_back({{"test", c.test},
                    {"outcome", c.outcome},
                    {"model", c.model},
                    {"empirical_fraction", c.empirical_fraction},
                    {"n", c.n},
                    {"trials", c.trials}});
  }
  return list;
}

}  // namespace

std::string SnapshotPath(const std::string& kind) {
  std::string slug;
  for (char c : kind) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!slug.empty() && slug.back() != '-') {
      slug += '-';
    }
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return "snapshots/" + (slug.empty() ? std::string("uncatalogued") : slug) + ".png";
}

std::string DerivedRuleText() {
  return "derived entry = 1 if the test read true in at least 95% of the trials of that "
         "outcome where it was read, -1 if in at most 5%, 0 in between, null (no data) if it "
         "was never read there";
}

nlohmann::json DiscoveryRecordJson(const DiscoveryRecord& r) {
  const DiscoveryObservation& o = r.observation;
  json tests = json::object(), details = json::array(), probes = json::array();
  for (const TestValue& v : o.tests) {
    tests[v.test] = v.read() ? json(v.value) : json(nullptr);
    details.push_back({{"test", v.test}, {"status", v.status}, {"detail", v.detail}});
    if (v.acquire) details.back()["seconds"] = v.seconds;
  }
  for (const TestValue& v : o.probes) {
    probes.push_back({{"test", v.test},
                      {"value", v.read() ? json(v.value) : json(nullptr)},
                      {"status", v.status},
                      {"detail", v.detail},
                      {"seconds", v.seconds}});
  }
  json record = {{"index", r.sample.index},
                 {"seed", r.sample.trial_seed},
                 {"sampled", SampleJson(r.sample)},
                 {"kind", r.kind},
                 {"failed_action", o.failed_action},
                 {"failure", o.failure},
                 {"label", o.labelled ? json(o.label.outcome) : json(nullptr)},
                 {"description", o.label.description},
                 {"tests", tests},
                 {"test_details", details},
                 {"identified", o.moa ? json(IdentifiedName(*o.moa)) : json(nullptr)},
                 {"moa_result", o.moa ? json(o.moa->result) : json(nullptr)},
                 {"moa_why", o.moa ? json(o.moa->why) : json(nullptr)},
                 {"tests_run", o.moa ? MoaJson(*o.moa) : json::array()},
                 {"fault", r.fault}};
  if (o.labelled && !o.label.pads.empty()) {
    record["signature"] = {{"pads", o.label.pads},
                           {"reach_past_pads_mm", o.label.reach_past_pads * 1000}};
  }
  if (!o.probes.empty()) record["probes"] = probes;
  if (o.chain) {
    record["chain"] = {
        {"explanation", o.chain->explanation},
        {"decider", o.chain->decider},
        {"identified", o.chain->moa ? json(IdentifiedName(*o.chain->moa)) : json(nullptr)},
        {"moa_result", o.chain->moa ? json(o.chain->moa->result) : json(nullptr)},
        {"decision", o.chain->decision},
        {"why", o.chain->why},
        {"follow_up", o.chain->follow_up},
        {"recovery_asked_for_aid", o.chain->recovery_asked_for_aid},
        {"lifted", o.chain->lifted}};
  }
  return record;
}

nlohmann::json DiscoveryJson(const DiscoveryReportInfo& info, const DiscoveryCampaign& campaign,
                             const DiscoveryTables& t) {
  json derived = json::object(), shipped = json::object();
  json j;
  j["action"] = info.action;
  j["model"] = info.model;
  j["trials"] = info.trials;
  j["seed"] = info.seed;
  j["distributions"] = info.distributions;
  if (!info.provenance.is_null()) j["provenance"] = info.provenance;
  j["derived_rule"] = DerivedRuleText();
  j["frequencies"] = t.frequencies;
  j["no_failure_truth"] = t.no_failure_truth;
  j["empirical_matrix"] = MatricesJson(t, &derived, &shipped);
  j["derived_matrix"] = derived;
  j["shipped_matrix"] = shipped;
  j["contradictions"] = ContradictionsJson(t);
  j["uncatalogued"] = json::array();
  for (const UncataloguedState& u : t.uncatalogued) {
    auto snapshot = info.snapshots.find(u.kind);
    j["uncatalogued"].push_back(
        {{"trial", u.trial},
         {"kind", u.kind},
         {"description", u.description},
         {"snapshot", snapshot == info.snapshots.end() ? json(nullptr) : json(snapshot->second)}});
  }
  j["confusion"] = t.confusion;
  j["moa_accuracy"] = t.moa_cases == 0 ? json(nullptr) : json(t.moa_accuracy());
  j["moa_cases"] = t.moa_cases;
  j["moa_correct"] = t.moa_correct;
  j["moa_recovery_accuracy"] = t.moa_cases == 0 ? json(nullptr) : json(t.moa_recovery_accuracy());
  j["moa_accuracy_all"] = t.all_cases == 0 ? json(nullptr) : json(t.moa_accuracy_all());
  j["all_failures"] = t.all_cases;
  j["all_correct"] = t.all_correct;
  j["anomaly_recall"] = t.uncatalogued_cases == 0 ? json(nullptr) : json(t.anomaly_recall());
  j["uncatalogued_failures"] = t.uncatalogued_cases;
  j["anomalies_reported"] = t.anomaly_reported;
  j["anomalies_reported_by_moa"] = t.anomaly_reported_by_moa;
  j["anomalies_reported_by_recovery"] = t.anomaly_reported_by_recovery;
  j["chain_accuracy"] = t.chain_cases == 0 ? json(nullptr) : json(t.chain_accuracy());
  j["chain_cases"] = t.chain_cases;
  j["chain_correct"] = t.chain_correct;
  j["chain_reached_moa"] = t.chain_reached_moa;
  j["chain_anomalies_reported"] = t.chain_anomalies_reported;
  j["min_tests"] = MinimumTestsJson(t.min_tests);
  j["shipped_min_tests"] = MinimumTestsJson(t.shipped_min_tests);
  const json clusters = StateClustersJson(info.clusters, info.snapshots);
  j["clusters"] = clusters["clusters"];
  j["separations"] = clusters["separations"];
  j["readings_order"] = clusters["readings_order"];
  j["records"] = json::array();
  for (const DiscoveryRecord& r : campaign.records) {
    j["records"].push_back(DiscoveryRecordJson(r));
  }
  return j;
}

//----------------------------------------------------------------------------------------------
// summary.md

namespace {

std::string Row(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const std::string& cell : cells) row += " " + cell + " |";
  return row + "\n";
}

std::string Header(const std::string& corner, const std::vector<std::string>& columns) {
  std::vector<std::string> cells{corner};
  cells.insert(cells.end(), columns.begin(), columns.end());
  std::string rule = "|";
  for (std::size_t i = 0; i < cells.size(); ++i) rule += i == 0 ? "---|" : "---:|";
  return Row(cells) + rule + "\n";
}

void Frequencies(const DiscoveryTables& t, int trials, std::ostringstream& md) {
  md << "## Outcome frequencies\n\nWhat really happened (the ground-truth labeller at the "
        "failure of the action). `no-failure`: the action completed, MOA did not run; "
        "`not-executed`: the action failed before it moved (e.g. constraint GRASPABLE false); "
        "`other-failure`: an earlier action failed.\n\n"
     << Header("label", {"trials", "share"});
  for (const auto& [label, count] : t.frequencies) {
    md << Row({label, std::to_string(count), Fixed(trials ? double(count) / trials : 0, 3)});
  }
  if (!t.no_failure_truth.empty()) {
    md << "\nThe no-failure trials by what really happened as the action completed (an "
          "OUTSIDE-GRASP there went untriggered, thesis 4.6.4):";
    for (const auto& [label, count] : t.no_failure_truth) md << " " << label << " " << count << ";";
    md << "\n";
  }
  md << "\n";
}

void Accuracy(const DiscoveryTables& t, std::ostringstream& md) {
  md << "## MOA accuracy\n\nIdentified outcome == label, over the trials where MOA ran and "
        "the label is catalogued: **"
     << t.moa_correct << " / " << t.moa_cases << " = "
     << (t.moa_cases ? Fixed(t.moa_accuracy(), 3) : std::string("n/a"))
     << "** (target 0.95). Identified an outcome whose recovery (Fig 5.7) is the label's (the "
        "right recovery chosen, e.g. PALM-TOUCH for IN-GRASP: both NULL-PLAN): "
     << t.moa_same_recovery << " / " << t.moa_cases << " = "
     << (t.moa_cases ? Fixed(t.moa_recovery_accuracy(), 3) : std::string("n/a")) << "."
     << "\n\nOver every failure of the action, uncatalogued states included (right: the label "
        "identified; for an uncatalogued state, `anomaly`, or with `--policy mend` an outcome "
        "whose recovery then asked for human aid): **"
     << t.all_correct << " / " << t.all_cases << " = "
     << (t.all_cases ? Fixed(t.moa_accuracy_all(), 3) : std::string("n/a"))
     << "** (target 0.90). Anomaly recall, the uncatalogued states reported as anomalies: **"
     << t.anomaly_reported << " / " << t.uncatalogued_cases << " = "
     << (t.uncatalogued_cases ? Fixed(t.anomaly_recall(), 3) : std::string("n/a"))
     << "** (target 0.5): " << t.anomaly_reported_by_moa << " by MOA, "
     << t.anomaly_reported_by_recovery << " by the recovery that followed.";
  if (t.chain_cases > 0) {
    md << " MEND's whole chain (FRA, DECIDER, then MOA; `--policy mend`), right as above: **"
       << t.chain_correct << " / " << t.chain_cases << " = " << Fixed(t.chain_accuracy(), 3)
       << "** (target 0.90); it reached MOA in " << t.chain_reached_moa << ", and reported "
       << t.chain_anomalies_reported
       << " uncatalogued states as anomalies (its MOA, or human aid asked for then or after "
          "its recovery).";
  }
  md << "\n\n### Confusion matrix\n\nRows: the label; columns: what MOA identified "
        "(`anomaly`: every outcome eliminated; `ambiguous`: no test separates the rest).\n\n";
  std::set<std::string> identified;
  for (const auto& [label, row] : t.confusion)
    for (const auto& [name, count] : row) identified.insert(name);
  const std::vector<std::string> columns(identified.begin(), identified.end());
  md << Header("label \\ identified", columns);
  for (const auto& [label, row] : t.confusion) {
    std::vector<std::string> cells{label};
    for (const std::string& c : columns) {
      auto it = row.find(c);
      cells.push_back(it == row.end() ? "" : std::to_string(it->second));
    }
    md << Row(cells);
  }
  md << "\n";
}

void Matrices(const DiscoveryTables& t, std::ostringstream& md) {
  md << "## Empirical test matrix\n\nFraction of the trials of each outcome (column) in "
        "which the test (row) read true, with true/read counts; `-`: never read.\n\n"
     << Header("test \\ outcome", t.outcomes);
  for (std::size_t i = 0; i < t.tests.size(); ++i) {
    std::vector<std::string> cells{t.tests[i]};
    for (const EmpiricalCell& c : t.empirical[i]) {
      cells.push_back(c.n == 0 ? "-"
                               : Fixed(c.fraction()) + " (" + std::to_string(c.true_count) + "/" +
                                     std::to_string(c.n) + ")");
    }
    md << Row(cells);
  }
  md << "\n## Derived matrix next to the shipped one\n\nEach cell: derived (shipped); "
        "**bold** where they differ. Rule: "
     << DerivedRuleText() << ".\n\n"
     << Header("test \\ outcome", t.outcomes);
  for (std::size_t i = 0; i < t.tests.size(); ++i) {
    std::vector<std::string> cells{t.tests[i]};
    for (std::size_t o = 0; o < t.outcomes.size(); ++o) {
      const std::optional<int>& d = t.derived[i][o];
      const std::string text = Entry(d) + " (" + std::to_string(t.shipped[i][o]) + ")";
      cells.push_back(d && *d != t.shipped[i][o] ? "**" + text + "**" : text);
    }
    md << Row(cells);
  }
  md << "\n";
}

void Contradictions(const DiscoveryTables& t, std::ostringstream& md) {
  md << "## Contradictions\n\nShipped entries that physics read against: 1 but some trial "
        "read false, or -1 but some read true.\n\n";
  if (t.contradictions.empty()) {
    md << "None.\n\n";
    return;
  }
  md << Header("test", {"outcome", "model", "fraction true", "n", "trials (first 10)"});
  for (const Contradiction& c : t.contradictions) {
    std::string trials;
    for (int trial : c.trials) trials += (trials.empty() ? "" : ", ") + std::to_string(trial);
    md << Row({c.test, c.outcome, std::to_string(c.model), Fixed(c.empirical_fraction, 3),
               std::to_string(c.n), trials});
  }
  md << "\n";
}

void MinTests(const std::string& what, const MinimumTests& m, std::ostringstream& md) {
  std::string tests;
  for (const std::string& test : m.tests) tests += (tests.empty() ? "" : ", ") + test;
  md << "- " << what << ": " << m.tests.size() << " test(s) (" << (tests.empty() ? "none" : tests)
     << ")" << (m.optimal ? ", proven optimal" : "") << "; the matrix is "
     << (m.sufficient ? "sufficient" : "not sufficient");
  if (!m.unseparated.empty()) {
    md << " (no test separates";
    for (const auto& [a, b] : m.unseparated) md << " " << a << "/" << b;
    md << ")";
  }
  md << "\n";
}

void Uncatalogued(const DiscoveryReportInfo& info, const DiscoveryTables& t,
                  std::ostringstream& md) {
  md << "## Uncatalogued states\n\n";
  if (t.uncatalogued.empty()) {
    md << "None.\n\n";
    return;
  }
  std::map<std::string, std::vector<const UncataloguedState*>> kinds;
  for (const UncataloguedState& u : t.uncatalogued) kinds[u.kind].push_back(&u);
  for (const auto& [kind, states] : kinds) {
    md << "### " << kind << " (" << states.size() << " trial(s))\n\n";
    if (auto s = info.snapshots.find(kind); s != info.snapshots.end()) {
      md << "![" << kind << "](" << s->second << ") (trial " << states.front()->trial << ")\n\n";
    }
    for (std::size_t i = 0; i < states.size() && i < 5; ++i) {
      md << "- trial " << states[i]->trial << ": " << states[i]->description << "\n";
    }
    if (states.size() > 5) md << "- ... and " << states.size() - 5 << " more\n";
    md << "\n";
  }
}

}  // namespace

std::string DiscoverySummaryMarkdown(const DiscoveryReportInfo& info, const DiscoveryTables& t) {
  std::ostringstream md;
  md << "# Outcome discovery: " << info.action << " (model " << info.model << ")\n\n"
     << "Command: `" << info.command_line << "`\n\n"
     << info.trials << " trials, seed " << info.seed << ".\n\n"
     << "## Sampled errors\n\n"
     << info.distributions << "\n\n";
  Frequencies(t, info.trials, md);
  Accuracy(t, md);
  Matrices(t, md);
  Contradictions(t, md);
  md << "## Minimum test set\n\nExact minimum test collection (recovery/test_selection.h), "
        "every test costing 1.\n\n";
  MinTests("derived matrix (no-data entries as 0)", t.min_tests, md);
  MinTests("shipped matrix", t.shipped_min_tests, md);
  md << "\n";
  Uncatalogued(info, t, md);
  StateClustersMarkdown(info.clusters, info.snapshots, md);
  return md.str();
}

}  // namespace mend::campaign
