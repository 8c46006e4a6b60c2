#include "tools/campaign/report/report_sections.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <regex>
#include <set>
#include <tuple>
#include <vector>

#include "tools/campaign/report/report_html.h"
#include "tools/campaign/report/report_json.h"
#include "tools/campaign/report/svg_chart.h"
#include "tools/campaign/summary/statistics.h"

namespace mend::campaign {
namespace {

using nlohmann::json;

// Wilson 95% interval of k successes in n (tools/campaign/summary/statistics.h)
std::pair<double, double> Wilson(double k, double n) {
  // a summary of odd shape is shown as far as it goes, never an error
  if (!(n > 0) || !(k >= 0) || k > n || n > 2e9) return {0, 1};
  const Interval ci = WilsonInterval(static_cast<int>(k), static_cast<int>(n));
  return {ci.lo, ci.hi};
}

// one horizontal bar per policy of per_policy.<p>.<key>; whiskers from `ci_key` when given, or
// a Wilson interval on `trials` when `wilson`
std::string PolicyBars(const json& summary, BarChart chart, const std::string& key,
                       const std::string& ci_key, bool wilson) {
  const std::vector<std::string> policies = Policies(summary);
  for (std::size_t i = 0; i < policies.size(); ++i) {
    const json& stats = Stats(summary, policies[i]);
    const std::optional<double> value = Num(stats, key);
    if (!value) continue;
    BarDatum bar{policies[i], *value, {}, {}, "", static_cast<int>(i)};
    if (!ci_key.empty()) ReadInterval(stats, ci_key, &bar.lo, &bar.hi);
    const std::optional<double> n = Num(stats, "trials");
    if (wilson && n) std::tie(bar.lo, bar.hi) = Wilson(std::round(*value * *n), *n);
    chart.bars.push_back(bar);
  }
  return HorizontalBarChartSvg(chart);
}

// "trial 4, policy mend, MOVE-HAND-TO-GRASP: the rock slipped" for the first failure of `kind`
std::string TreeCaption(const RecordDigest& records, const std::string& kind) {
  const std::string caption = records.Caption(kind);
  return caption.empty() ? "no record in results.jsonl has an explanation of this kind" : caption;
}

// Whether `svg` may be put in the page as it is: no script, event handler, javascript: link or
// embedded document (graphviz writes none). Anything else is shown as an image, where a
// browser runs no script.
bool InlineSafe(std::string svg) {
  std::transform(svg.begin(), svg.end(), svg.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* token : {"<script", "javascript:", "<foreignobject", "<iframe", "<object",
                            "<embed", "<use", "<a ", "<animate", "<set"}) {
    if (svg.find(token) != std::string::npos) return false;
  }
  static const std::regex handler("[\\s\"'/]on[a-z]+\\s*=");
  return !std::regex_search(svg, handler);
}

std::string TreeFigure(const std::string& svg) {
  if (InlineSafe(svg)) return "<div class=\"tree\">" + svg + "</div>\n";
  return "<div class=\"tree\"><img alt=\"failure tree (its SVG holds scripts or links, so it "
         "is shown as an image)\" src=\"data:image/svg+xml;base64," +
         EncodeBase64(svg) + "\"></div>\n";
}

std::string SnapshotImage(const std::string& png, const std::string& view,
                          const std::string& outcome) {
  if (png.empty()) return Absent("No " + view + " snapshot of " + outcome + ".");
  return "<img class=\"" + view + "\" alt=\"" + Esc(view + " of " + outcome) +
         "\" src=\"data:image/png;base64," + EncodeBase64(png) + "\">\n";
}

}  // namespace

std::string OverviewSection(const ReportInputs& in) {
  const json& s = in.summary;
  std::string policies;
  for (const std::string& p : Policies(s)) policies += (policies.empty() ? "" : ", ") + p;
  std::vector<std::vector<std::string>> rows = {
      {"campaign", Str(s, "name").empty() ? "n/a" : Str(s, "name")},
      {"config", Str(s, "config").empty() ? "n/a" : Str(s, "config")},
      {"trials", Count(Num(s, "trials"))},
      {"seed", Get(s, "seed").is_number() ? Get(s, "seed").dump() : "n/a"},
      {"policies", policies},
      {"records in results.jsonl", std::to_string(in.records.records())}};
  if (Get(s, "sweep").is_object()) rows.push_back({"swept parameter", Str(Get(s, "sweep"), "key")});
  std::string body = "<table class=\"keys\">\n";
  for (const auto& row : rows) {
    body += "<tr><th>" + Esc(row[0]) + "</th><td>" + Esc(row[1]) + "</td></tr>\n";
  }
  body += "</table>\n";
  for (const std::string& w : in.warnings) body += "<p class=\"warning\">" + Esc(w) + "</p>\n";
  return Section("overview", "Overview", body);
}

std::string SuccessSection(const json& s) {
  BarChart chart{"success",
                 "Success rate by policy (Wilson 95% interval)",
                 "success rate",
                 "policy",
                 {},
                 0.0,
                 1.0,
                 {1, true}};
  std::string body = PolicyBars(s, chart, "success_rate", "success_ci", false);
  std::vector<std::vector<std::string>> rows;
  std::set<std::string> statuses;
  for (const std::string& p : Policies(s)) {
    for (const auto& [status, n] : Obj(Get(Stats(s, p), "status_counts")).items())
      statuses.insert(status);
  }
  for (const std::string& p : Policies(s)) {
    const json& st = Stats(s, p);
    std::vector<std::string> row = {p,
                                    Count(Num(st, "trials")),
                                    Count(Num(st, "successes")),
                                    Pct(Num(st, "success_rate")),
                                    CiText(st, "success_ci", true),
                                    Pct(Num(st, "false_success_rate")),
                                    Count(Num(st, "failed_trials"))};
    for (const std::string& status : statuses)
      row.push_back(Count(Num(Get(st, "status_counts"), status)));
    rows.push_back(row);
  }
  std::vector<std::string> head = {"policy", "trials",        "successes",    "success",
                                   "95% CI", "false success", "failed trials"};
  head.insert(head.end(), statuses.begin(), statuses.end());
  return Section("success", "Success by policy", body + Table(head, rows));
}

std::string PairedSection(const json& s) {
  const json& paired = Get(s, "paired");
  if (!paired.is_object() || paired.empty()) {
    return Section("paired", "Paired differences",
                   Absent("The summary has no paired comparisons."));
  }
  BarChart chart{"paired",
                 "Difference in success rate, a minus b (95% interval)",
                 "difference in success rate",
                 "pair",
                 {},
                 {},
                 {},
                 {1, true}};
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, d] : paired.items()) {
    const std::string label = Str(d, "a") + " vs " + Str(d, "b");
    const std::optional<double> diff = Num(d, "difference"), p = Num(d, "mcnemar_p");
    if (diff) {
      BarDatum bar{label, *diff, {}, {}, PValue(p), 0};
      ReadInterval(d, "difference_ci", &bar.lo, &bar.hi);
      chart.bars.push_back(bar);
    }
    rows.push_back({label, Pct(diff), CiText(d, "difference_ci", true), p ? Fmt(p, 4) : "n/a",
                    Count(Num(d, "both")), Count(Num(d, "a_only")), Count(Num(d, "b_only")),
                    Count(Num(d, "neither"))});
  }
  const std::string table = Table(
      {"a vs b", "difference", "95% CI", "McNemar p", "both", "a only", "b only", "neither"}, rows);
  return Section("paired", "Paired differences", HorizontalBarChartSvg(chart) + table);
}

std::string RateSections(const json& s) {
  BarChart aid{"human_aid",
               "Human aid rate by policy (Wilson 95% interval)",
               "human aid rate",
               "policy",
               {},
               0.0,
               1.0,
               {1, true}};
  BarChart vision{
      "vision_calls", "Mean vision calls per trial", "vision calls", "policy", {}, {}, {},
      {2, false}};
  return Section("human_aid", "Human aid rate by policy",
                 PolicyBars(s, aid, "human_aid_rate", "", true)) +
         Section("vision_calls", "Vision calls by policy",
                 PolicyBars(s, vision, "mean_vision_calls", "", false));
}

std::string ActionsSection(const ReportInputs& in) {
  BarChart chart{"actions", "Mean actions per trial", "actions", "policy", {}, {}, {}, {2, false}};
  std::string body = PolicyBars(in.summary, chart, "mean_actions", "", false);
  std::vector<std::vector<std::string>> rows;
  for (const std::string& p : Policies(in.summary)) {
    const RecordDigest::Mean info = in.records.InfoActions(p);
    const double sum = info.sum, n = info.count;
    const json& st = Stats(in.summary, p);
    rows.push_back({p, Fmt(Num(st, "mean_actions")),
                    n > 0 ? Fmt(sum / n) + " (" + Count(n) + " records)" : "n/a",
                    Fmt(Num(st, "mean_sim_time_s"))});
  }
  body += Table({"policy", "mean actions", "mean info actions", "mean sim time (s)"}, rows);
  return Section("actions", "Mean actions", body);
}

std::string DiagnosisSection(const json& s) {
  GroupedBarChart chart{"diagnosis",
                        "Diagnosis and MOA accuracy by policy (Wilson 95% interval)",
                        "accuracy",
                        "policy",
                        {"diagnosis accuracy", "MOA accuracy"},
                        {},
                        1.0,
                        {1, true}};
  std::vector<std::vector<std::string>> rows;
  for (const std::string& p : Policies(s)) {
    const json& st = Stats(s, p);
    BarGroup group{p, {}};
    for (const auto& [key, n_key] :
         {std::pair{"diagnosis_accuracy", "diagnoses"}, std::pair{"moa_accuracy", "moa_runs"}}) {
      GroupedValue v{Num(st, key), {}, {}};
      const std::optional<double> n = Num(st, n_key);
      if (v.value && n && *n > 0) std::tie(v.lo, v.hi) = Wilson(std::round(*v.value * *n), *n);
      group.values.push_back(v);
    }
    rows.push_back({p, Pct(Num(st, "diagnosis_accuracy")), Count(Num(st, "diagnoses")),
                    Pct(Num(st, "moa_accuracy")), Count(Num(st, "moa_runs"))});
    chart.groups.push_back(group);
  }
  const std::string table =
      Table({"policy", "diagnosis accuracy", "diagnoses", "MOA accuracy", "MOA runs"}, rows);
  return Section("diagnosis", "Diagnosis accuracy by policy", GroupedBarChartSvg(chart) + table);
}

std::string SweepSection(const json& s) {
  const json& sweep = Get(s, "sweep");
  if (!sweep.is_object()) {
    return Section("sweep", "Success against the swept parameter",
                   Absent("This campaign sweeps no parameter."));
  }
  const std::string key = Str(sweep, "key");
  LineChart chart{"sweep",  "Success rate against " + key + " (Wilson 95% interval)",
                  key,      "success rate",
                  {},       {},
                  0.0,      1.0,
                  {1, true}};
  for (const json& v : Get(sweep, "values")) {
    if (v.is_number() && Get(sweep, "values").size() <= 12)
      chart.x_ticks.push_back(v.get<double>());
  }
  for (const std::string& p : Policies(s)) {
    LineSeries series{p, {}};
    for (const json& point : Get(Get(sweep, "per_policy"), p)) {
      const std::optional<double> x = Num(point, "value"), y = Num(point, "success_rate");
      if (!x || !y) continue;
      LinePoint lp{*x, *y, {}, {}};
      ReadInterval(point, "success_ci", &lp.lo, &lp.hi);
      series.points.push_back(lp);
    }
    chart.series.push_back(series);
  }
  return Section("sweep", "Success against the swept parameter", LineChartSvg(chart));
}

std::string ConfusionSection(const json& s) {
  const json& confusion = Get(s, "moa_confusion");
  const json& counts = Get(confusion, "counts");
  HeatMap map{
      "confusion", "MOA confusion matrix (trials)", "true outcome", "identified outcome", {}, {},
      {}};
  for (const json& label : Get(confusion, "labels")) {
    if (label.is_string()) map.rows.push_back(label.get<std::string>());
  }
  map.columns = map.rows;
  auto add = [](std::vector<std::string>* list, const std::string& name) {
    if (std::find(list->begin(), list->end(), name) == list->end()) list->push_back(name);
  };
  for (const auto& [truth, row] : Obj(counts).items()) {
    add(&map.rows, truth);
    for (const auto& [identified, n] : Obj(row).items()) add(&map.columns, identified);
  }
  if (map.rows.empty()) {
    return Section("confusion", "MOA confusion matrix",
                   Absent("The summary has no MOA confusion matrix (no MOA runs)."));
  }
  double diagonal = 0, total = 0;
  for (const std::string& r : map.rows) {
    map.cells.emplace_back();
    for (const std::string& c : map.columns) {
      const double n = Num(Get(counts, r), c).value_or(0);
      map.cells.back().push_back(n);
      total += n;
      if (r == c) diagonal += n;
    }
  }
  const std::string text = "Rows: the true outcome; columns: the outcome MOA identified. " +
                           Count(diagonal) + " of " + Count(total) + " identifications correct.";
  return Section("confusion", "MOA confusion matrix", HeatMapSvg(map) + Para(text));
}

std::string OutcomesSection(const json& s) {
  const json& freq = Get(s, "outcome_frequencies");
  if (!freq.is_object() || freq.empty()) {
    return Section("outcomes", "Outcome frequencies",
                   Absent("The summary has no outcome frequencies."));
  }
  std::vector<std::pair<double, std::string>> sorted;
  double total = 0;
  for (const auto& [outcome, n] : freq.items()) {
    if (n.is_number()) sorted.emplace_back(n.get<double>(), outcome), total += n.get<double>();
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  BarChart chart{
      "outcomes", "How often each outcome happened", "occurrences", "outcome", {}, {}, {},
      {0, false}};
  for (const auto& [n, outcome] : sorted) {
    chart.bars.push_back({outcome, n, {}, {}, total > 0 ? Pct(n / total) : "", 0});
  }
  return Section("outcomes", "Outcome frequencies", HorizontalBarChartSvg(chart));
}

std::string TreesSection(const ReportInputs& in) {
  std::set<std::string> kinds;
  for (const auto& [kind, svg] : in.failure_trees) {
    if (!svg.empty()) kinds.insert(kind);
  }
  for (const auto& [kind, dot] : in.failure_tree_dots) kinds.insert(kind);
  if (kinds.empty()) {
    return Section("trees", "Failure trees", Absent("No failure trees were written (no trees/)."));
  }
  std::string body = Para("The failure tree of one trial of each explanation kind.");
  for (const std::string& kind : kinds) {
    auto svg = in.failure_trees.find(kind);
    std::string figure;
    const std::size_t start =
        svg == in.failure_trees.end() ? std::string::npos : svg->second.find("<svg");
    if (start != std::string::npos) {
      figure = TreeFigure(svg->second.substr(start));
    } else if (in.failure_tree_dots.count(kind)) {
      figure = "<pre>" + Esc(in.failure_tree_dots.at(kind)) + "</pre>\n";
    } else {
      figure = Absent("The SVG of this tree holds no <svg> element.");
    }
    body += "<figure class=\"tree-figure\" data-kind=\"" + Esc(kind) + "\">\n" + figure +
            "<figcaption><b>" + Esc(kind) + "</b>: " + Esc(TreeCaption(in.records, kind)) +
            "</figcaption>\n</figure>\n";
  }
  return Section("trees", "Failure trees", body);
}

std::string SnapshotsSection(const ReportInputs& in) {
  if (in.snapshots.empty()) {
    return Section("snapshots", "Outcome snapshots",
                   Absent("No outcome snapshots were written (no snapshots/)."));
  }
  std::string body;
  for (const ReportSnapshot& s : in.snapshots) {
    std::string caption = s.outcome;
    if (s.trial >= 0) caption += ", trial " + std::to_string(s.trial);
    if (!s.policy.empty()) caption += ", policy " + s.policy;
    body += "<figure class=\"snapshot\" data-outcome=\"" + Esc(s.outcome) +
            "\">\n<div class=\"pair\">\n" + SnapshotImage(s.overview_png, "overview", s.outcome) +
            SnapshotImage(s.closeup_png, "closeup", s.outcome) + "</div>\n<figcaption>" +
            Esc(caption) + " (overview, close-up)</figcaption>\n</figure>\n";
  }
  return Section("snapshots", "Outcome snapshots", body);
}

}  // namespace mend::campaign
