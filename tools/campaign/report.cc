#include "tools/campaign/report.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "tools/campaign/svg_chart.h"

namespace mend::campaign {
namespace {

using nlohmann::json;

//---------------------------------------------------------------------------------------------
// Tolerant reads: a missing key or a wrong type reads as absent

const json& Get(const json& j, const std::string& key) {
  static const json kNull;
  if (!j.is_object()) return kNull;
  auto it = j.find(key);
  return it == j.end() ? kNull : *it;
}

// `j` when it is an object, else an empty one (iterating a number would yield the number)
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

// [lo, hi] of a two-number array
bool ReadInterval(const json& j, const std::string& key, std::optional<double>* lo,
                  std::optional<double>* hi) {
  const json& v = Get(j, key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) return false;
  *lo = v[0].get<double>();
  *hi = v[1].get<double>();
  return true;
}

std::string Fmt(const std::optional<double>& v, int digits = 2, bool percent = false) {
  return v ? FormatNumber(*v, {digits, percent}) : "n/a";
}

std::string Pct(const std::optional<double>& v) {
  return Fmt(v, 1, true);
}
std::string Count(const std::optional<double>& v) {
  return Fmt(v, 0);
}

std::string CiText(const json& j, const std::string& key, bool percent) {
  std::optional<double> lo, hi;
  if (!ReadInterval(j, key, &lo, &hi)) return "n/a";
  return "[" + Fmt(lo, 1, percent) + ", " + Fmt(hi, 1, percent) + "]";
}

std::string PValue(const std::optional<double>& p) {
  if (!p) return "p = n/a";
  return *p < 0.001 ? "p < 0.001" : "p = " + FormatNumber(*p, {3, false});
}

// Wilson 95% interval of k successes in n
std::pair<double, double> Wilson(double k, double n) {
  if (n <= 0) return {0, 1};
  const double z = 1.959963984540054, p = k / n, z2n = z * z / n;
  const double center = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  return {std::max(0.0, center - half), std::min(1.0, center + half)};
}

// summary.policies, or the per_policy keys when it has none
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

//---------------------------------------------------------------------------------------------
// HTML pieces

std::string Esc(const std::string& text) {
  return EscapeXml(text);
}

std::string Section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + Esc(id) + "\">\n<h2>" + Esc(title) + "</h2>\n" + body + "</section>\n";
}

std::string Para(const std::string& text) {
  return "<p>" + Esc(text) + "</p>\n";
}
std::string Absent(const std::string& text) {
  return "<p class=\"absent\">" + Esc(text) + "</p>\n";
}

// the first column left-aligned, the others numbers
std::string Table(const std::vector<std::string>& head,
                  const std::vector<std::vector<std::string>>& rows) {
  std::string html = "<table>\n<thead><tr>";
  for (const std::string& h : head) html += "<th>" + Esc(h) + "</th>";
  html += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    html += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      html += (i == 0 ? "<td>" : "<td class=\"num\">") + Esc(row[i]) + "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</tbody>\n</table>\n";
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

//---------------------------------------------------------------------------------------------
// Sections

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
      {"records in results.jsonl", std::to_string(in.records.size())}};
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
    double sum = 0, n = 0;
    for (const json& r : in.records) {
      if (Str(r, "policy") == p && Num(r, "info_actions")) sum += *Num(r, "info_actions"), n += 1;
    }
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

// "trial 4, policy mend, MOVE-HAND-TO-GRASP: the rock slipped" for the first failure of `kind`
std::string TreeCaption(const std::vector<json>& records, const std::string& kind) {
  for (const json& r : records) {
    for (const json& f : Get(r, "failures")) {
      const json& e = Get(f, "explanation");
      if (Str(e, "kind") != kind) continue;
      std::string text = "trial " + Count(Num(r, "trial")) + ", policy " + Str(r, "policy");
      if (!Str(f, "action").empty()) text += ", " + Str(f, "action");
      return Str(e, "reason").empty() ? text : text + ": " + Str(e, "reason");
    }
  }
  return "no record in results.jsonl has an explanation of this kind";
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
      figure = "<div class=\"tree\">" + svg->second.substr(start) + "</div>\n";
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

std::string SnapshotImage(const std::string& png, const std::string& view,
                          const std::string& outcome) {
  if (png.empty()) return Absent("No " + view + " snapshot of " + outcome + ".");
  return "<img class=\"" + view + "\" alt=\"" + Esc(view + " of " + outcome) +
         "\" src=\"data:image/png;base64," + EncodeBase64(png) + "\">\n";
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

constexpr const char* kStyle = R"(
body{font-family:-apple-system,"Segoe UI",Helvetica,Arial,sans-serif;max-width:1100px;
margin:0 auto;padding:16px 24px;color:#222;background:#fff}
h1{font-size:1.6em;margin-bottom:4px}h2{border-bottom:1px solid #ccc;padding-bottom:4px}
nav a{margin-right:12px}section{margin:28px 0}
svg.chart{display:block;max-width:100%;height:auto;margin:8px 0}
table{border-collapse:collapse;margin:10px 0;font-size:0.92em}
th,td{border:1px solid #ddd;padding:3px 8px;text-align:left}td.num{text-align:right}
th{background:#f3f3f3}.absent{color:#777;font-style:italic}.warning{color:#a40}
figure{margin:12px 0}figcaption{font-size:0.92em;color:#333;margin-top:4px}
.tree svg{max-width:100%;height:auto}pre{background:#f7f7f7;padding:8px;overflow:auto}
.pair{display:flex;gap:12px}.pair img{width:calc(50% - 6px);height:auto;border:1px solid #ccc;
image-rendering:pixelated}
)";

}  // namespace

std::string BuildReportHtml(const ReportInputs& in) {
  const std::string name = Str(in.summary, "name").empty() ? "campaign" : Str(in.summary, "name");
  std::string nav;
  for (const auto& [id, title] :
       std::vector<std::pair<std::string, std::string>>{{"overview", "overview"},
                                                        {"success", "success"},
                                                        {"paired", "paired"},
                                                        {"human_aid", "human aid"},
                                                        {"vision_calls", "vision"},
                                                        {"actions", "actions"},
                                                        {"diagnosis", "diagnosis"},
                                                        {"sweep", "sweep"},
                                                        {"confusion", "confusion"},
                                                        {"outcomes", "outcomes"},
                                                        {"trees", "trees"},
                                                        {"snapshots", "snapshots"}}) {
    nav += "<a href=\"#" + id + "\">" + title + "</a>";
  }
  const json& s = in.summary;
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>MEND "
         "campaign report: " +
         Esc(name) + "</title>\n<style>" + kStyle +
         "</style>\n</head>\n<body>\n<h1>MEND campaign report: " + Esc(name) + "</h1>\n<nav>" +
         nav + "</nav>\n" + OverviewSection(in) + SuccessSection(s) + PairedSection(s) +
         RateSections(s) + ActionsSection(in) + DiagnosisSection(s) + SweepSection(s) +
         ConfusionSection(s) + OutcomesSection(s) + TreesSection(in) + SnapshotsSection(in) +
         "</body>\n</html>\n";
}

std::string EncodeBase64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    uint32_t word = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      word = (word << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    }
    for (std::size_t k = 0; k < 4; ++k) {
      out += k <= n ? kAlphabet[(word >> (18 - 6 * k)) & 0x3f] : '=';
    }
  }
  return out;
}

//---------------------------------------------------------------------------------------------
// Reading a campaign directory

namespace {

namespace fs = std::filesystem;

bool ReadFile(const fs::path& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  *text = buffer.str();
  return static_cast<bool>(in) || in.eof();
}

// "parse error at line 1, column 5: syntax error ..." without nlohmann's "[json.exception...] "
std::string ParseMessage(const json::parse_error& e) {
  const std::string what = e.what();
  const std::size_t start = what.find("] ");
  return start == std::string::npos ? what : what.substr(start + 2);
}

// "" when `s` has the keys and types the report relies on, or else what is wrong
std::string SummaryProblem(const json& s) {
  if (!s.is_object()) return "must hold a JSON object";
  if (!Get(s, "trials").is_number_integer()) return "\"trials\" must be an integer";
  if (!Get(s, "seed").is_number_unsigned()) return "\"seed\" must be an unsigned integer";
  const json& policies = Get(s, "policies");
  if (!policies.is_array() || policies.empty() ||
      !std::all_of(policies.begin(), policies.end(), [](const json& p) { return p.is_string(); })) {
    return "\"policies\" must be a non-empty array of strings";
  }
  const json& per_policy = Get(s, "per_policy");
  if (!per_policy.is_object()) return "\"per_policy\" must be an object";
  for (const json& p : policies) {
    if (!Get(per_policy, p.get<std::string>()).is_object()) {
      return "\"per_policy\" has no object for policy \"" + p.get<std::string>() + "\"";
    }
  }
  for (const char* key : {"paired", "moa_confusion", "outcome_frequencies", "sweep"}) {
    const json& v = Get(s, key);
    if (!v.is_null() && !v.is_object()) return std::string("\"") + key + "\" must be an object";
  }
  return "";
}

bool ReadSummary(const fs::path& path, json* summary, std::string* error) {
  std::string text;
  if (!ReadFile(path, &text)) {
    *error = path.string() + ": error: cannot read it (missing or unreadable)";
    return false;
  }
  try {
    *summary = json::parse(text);
  } catch (const json::parse_error& e) {
    *error = path.string() + ": error: not valid JSON: " + ParseMessage(e);
    return false;
  }
  const std::string problem = SummaryProblem(*summary);
  if (!problem.empty()) *error = path.string() + ": error: " + problem;
  return problem.empty();
}

bool ReadRecords(const fs::path& path, std::vector<json>* records, std::string* error) {
  std::string text;
  if (!ReadFile(path, &text)) {
    *error = path.string() + ": error: cannot read it (missing or unreadable)";
    return false;
  }
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = path.string() + ":" + std::to_string(number) + ": error: ";
    json record;
    try {
      record = json::parse(line);
    } catch (const json::parse_error& e) {
      *error = where + "not valid JSON: column " + std::to_string(e.byte) + ": " +
               ParseMessage(e).substr(ParseMessage(e).find(": ") + 2);
      return false;
    }
    std::string problem;
    if (!record.is_object())
      problem = "a record must be a JSON object";
    else if (!Get(record, "trial").is_number_integer())
      problem = "\"trial\" must be an integer";
    else if (!Get(record, "policy").is_string())
      problem = "\"policy\" must be a string";
    if (!problem.empty()) {
      *error = where + problem;
      return false;
    }
    records->push_back(std::move(record));
  }
  return true;
}

// the files of `dir` (sorted by name; directory order is not deterministic)
std::vector<fs::path> SortedFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void ReadTrees(const fs::path& dir, ReportInputs* in) {
  for (const fs::path& file : SortedFiles(dir)) {
    const std::string ext = file.extension().string(), kind = file.stem().string();
    if (ext != ".svg" && ext != ".dot") continue;
    std::string text;
    if (!ReadFile(file, &text)) {
      in->warnings.push_back("cannot read " + file.string());
      continue;
    }
    (ext == ".svg" ? in->failure_trees : in->failure_tree_dots)[kind] = text;
  }
}

// the index's outcomes in its order, then outcomes with PNGs but no entry, by name
void ReadSnapshots(const fs::path& dir, ReportInputs* in) {
  std::vector<std::string> outcomes;
  std::map<std::string, ReportSnapshot> by_outcome;
  std::string text;
  if (ReadFile(dir / "index.json", &text)) {
    const json index = json::parse(text, nullptr, false);
    if (!index.is_array())
      in->warnings.push_back((dir / "index.json").string() +
                             " is not a JSON array; captions lack trials");
    for (const json& e : index.is_array() ? index : json::array()) {
      const std::string outcome = Str(e, "outcome");
      if (outcome.empty() || by_outcome.count(outcome)) continue;
      outcomes.push_back(outcome);
      const json& trial = Get(e, "trial");
      by_outcome[outcome] = {outcome, trial.is_number_integer() ? trial.get<int>() : -1,
                             Str(e, "policy"), "", ""};
    }
  }
  std::vector<std::string> unindexed;
  for (const fs::path& file : SortedFiles(dir)) {
    const std::string name = file.filename().string();
    for (const std::string suffix : {"-overview.png", "-closeup.png"}) {
      if (name.size() <= suffix.size() || !name.ends_with(suffix)) continue;
      const std::string outcome = name.substr(0, name.size() - suffix.size());
      if (!by_outcome.count(outcome)) unindexed.push_back(outcome);
      ReportSnapshot& s = by_outcome[outcome];
      s.outcome = outcome;
      if (!ReadFile(file, suffix == "-overview.png" ? &s.overview_png : &s.closeup_png)) {
        in->warnings.push_back("cannot read " + file.string());
      }
    }
  }
  std::sort(unindexed.begin(), unindexed.end());
  unindexed.erase(std::unique(unindexed.begin(), unindexed.end()), unindexed.end());
  outcomes.insert(outcomes.end(), unindexed.begin(), unindexed.end());
  for (const std::string& outcome : outcomes) in->snapshots.push_back(by_outcome[outcome]);
}

}  // namespace

bool ReadReportInputs(const std::string& dir, ReportInputs* in, std::string* error) {
  const fs::path root(dir);
  if (!ReadSummary(root / "summary.json", &in->summary, error)) return false;
  if (!ReadRecords(root / "results.jsonl", &in->records, error)) return false;
  ReadTrees(root / "trees", in);
  ReadSnapshots(root / "snapshots", in);
  return true;
}

bool WriteReport(const std::string& dir, std::string* error) {
  ReportInputs in;
  if (!ReadReportInputs(dir, &in, error)) return false;
  const std::string html = BuildReportHtml(in);
  const fs::path target = fs::path(dir) / "report.html", temp = fs::path(dir) / "report.html.tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << html;
    out.flush();
    if (!out) {
      *error = temp.string() + ": error: cannot write it: " + std::strerror(errno);
      std::error_code ignored;
      fs::remove(temp, ignored);
      return false;
    }
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    *error =
        target.string() + ": error: cannot rename " + temp.string() + " to it: " + ec.message();
    fs::remove(temp, ec);
    return false;
  }
  return true;
}

}  // namespace mend::campaign
