#include "tools/campaign/report/falsify_report.h"

#include <filesystem>
#include <set>

#include "core/text_file.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/report/report.h"
#include "tools/campaign/report/report_html.h"
#include "tools/campaign/report/svg_chart.h"

namespace mend::campaign {
namespace {

using nlohmann::json;

std::string Num(const json& v, int digits = 3) {
  if (!v.is_number()) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v.get<double>());
  return text;
}

std::string Interval(const json& e) {
  if (!e.is_object()) return "n/a";
  std::string text = Num(e.value("p", json())) + " [" + Num(e.value("lo", json())) + ", " +
                     Num(e.value("hi", json())) + "]";
  if (e.value("ess", json()).is_number()) text += ", ESS " + Num(e["ess"], 3);
  return text;
}

std::string Warning(const json& e) {
  const std::string w = e.is_object() ? e.value("warning", "") : "";
  return w.empty() ? "" : "<p class=\"warning\">" + Esc(w) + "</p>";
}

std::string Joined(const json& list) {
  std::string text;
  for (const json& v : list) text += (text.empty() ? "" : ", ") + v.get<std::string>();
  return text.empty() ? "-" : text;
}

std::string SignatureText(const json& s) {
  return s.value("action", "-") + " " + s.value("trigger", "-") + "; causes " +
         Joined(s.value("true_causes", json::array())) + "; outcome " +
         s.value("true_outcome", "-");
}

std::string RegionText(const json& mode) {
  std::string text;
  for (const json& r : mode.value("region", json::array())) {
    text += (text.empty() ? "" : "; ") + r.value("key", "") + " in [" + Num(r["lo"], 4) + ", " +
            Num(r["hi"], 4) + "]";
  }
  const json branches = mode.value("branches", json::object());
  for (const auto& [key, branch] : branches.items()) {
    text += (text.empty() ? "" : "; ") + key + ": " + branch.get<std::string>();
  }
  return text.empty() ? "anywhere (no key stands out)" : text;
}

std::string EstimateSection(const json& m) {
  const json& e = m.value("estimate", json());
  const json& mc = m.value("nominal_iteration_estimate", json());
  std::string body = Para(
      std::to_string(m.value("trials", 0)) + " trials under " + m.value("policy", "?") + " by " +
      m.value("method", "?") + " (budget " + std::to_string(m.value("budget", 0)) + ", seed " +
      std::to_string(m.value("seed", 0)) + ", " + std::to_string(m.value("searched_keys", 0)) +
      " searched keys): " + std::to_string(m.value("failures", 0)) + " failures, of which " +
      std::to_string(m.value("constraint_failures_excluded", 0)) +
      " were excluded as constraints (only a person can clear them), " +
      std::to_string(m.value("counterexamples", 0)) + " counterexamples.");
  body += Table(
      {"estimate of P(counterexample) under the nominal distribution", "p [95% interval]", "how"},
      {{m.value("method", "?"), Interval(e), e.value("how", "")},
       {"plain MC", Interval(mc), mc.value("how", "")}});
  return Section("estimate", "Failure probability", body + Warning(e));
}

std::string ProgressSection(const std::vector<json>& iterations) {
  if (iterations.empty()) return Section("progress", "Search progress", Absent("no iterations"));
  LineSeries lowest{"lowest objective", {}}, level{"level", {}}, found{"counterexamples", {}};
  std::vector<std::vector<std::string>> rows;
  for (const json& it : iterations) {
    const double x = it.value("iteration", 0);
    if (it.value("lowest", json()).is_number()) lowest.points.push_back({x, it["lowest"], {}, {}});
    if (it.value("level", json()).is_number()) level.points.push_back({x, it["level"], {}, {}});
    const json count = it.contains("counterexamples")
                           ? it["counterexamples"]
                           : it.value("particles_counterexamples", json());
    if (count.is_number()) found.points.push_back({x, count.get<double>(), {}, {}});
    rows.push_back({std::to_string(it.value("iteration", 0)), std::to_string(it.value("trials", 0)),
                    Num(it.value("level", json())), Num(it.value("lowest", json())),
                    Num(count, 4)});
  }
  LineChart chart;
  chart.id = "falsify_progress";
  chart.title = "Objective per iteration (below 0: a counterexample)";
  chart.x_axis = "iteration";
  chart.y_axis = "objective";
  chart.series = {lowest, level};
  LineChart counts;
  counts.id = "falsify_counterexamples";
  counts.title = "Counterexamples per iteration (ams: among the particles)";
  counts.x_axis = "iteration";
  counts.y_axis = "counterexamples";
  counts.series = {found};
  counts.style.digits = 0;
  return Section("progress", "Search progress",
                 LineChartSvg(chart) + LineChartSvg(counts) +
                     Table({"iteration", "trials", "level", "lowest", "counterexamples"}, rows));
}

// A picture beside the report, by its path relative to the directory (linked, not embedded:
// a search's report stays small whatever its modes).
std::string Picture(const std::set<std::string>& pictures, const std::string& name) {
  if (!pictures.count(name)) return "";
  return "<a href=\"" + Esc(name) + "\"><img alt=\"" + Esc(name) + "\" src=\"" + Esc(name) +
         "\"></a>";
}

std::string ModesSection(const json& m, const std::set<std::string>& pictures) {
  const json& modes = m.value("modes", json::array());
  if (modes.empty()) return Section("modes", "Failure modes", Absent("no counterexample found"));
  std::vector<std::vector<std::string>> rows;
  std::string figures;
  for (const json& mode : modes) {
    std::vector<std::string> row = {mode.value("id", ""),
                                    SignatureText(mode.value("signature", json())),
                                    std::to_string(mode.value("size", 0)), RegionText(mode),
                                    Interval(mode.value("probability", json()))};
    if (mode.contains("compare")) {
      row.push_back(std::to_string(mode["compare"].value("succeeds", 0)) + " of " +
                    std::to_string(mode.value("size", 0)));
    }
    rows.push_back(row);
    const json& rep = mode.value("representative", json());
    std::string images;
    for (const json& file : rep.value("pictures", json::array())) {
      if (!file.get<std::string>().ends_with(".dot")) images += Picture(pictures, file);
    }
    figures += "<figure><figcaption><b>" + Esc(mode.value("id", "")) + "</b>: trial " +
               std::to_string(rep.value("trial", -1)) + " (" + Esc(rep.value("status", "")) +
               "); replay: <code>" + Esc(rep.value("replay", "")) + "</code></figcaption>" +
               "<div class=\"pair\">" + images + "</div></figure>";
  }
  std::vector<std::string> head = {"mode", "signature (first failure)", "trials", "region",
                                   "P under nominal [95%]"};
  if (!modes.empty() && modes[0].contains("compare")) {
    head.push_back(m["compare"].value("policy", "?") + " succeeds");
  }
  return Section("modes", "Failure modes", Table(head, rows) + figures);
}

std::string CompareSection(const json& m) {
  if (!m.contains("compare")) return "";
  const json& c = m["compare"];
  const std::string first = m.value("policy", "?"), second = c.value("policy", "?");
  std::string body = Para(
      "Every searched world replayed under " + second + ": both fail on " +
      std::to_string(c.value("both_fail", 0)) + ", only " + first + " fails on " +
      std::to_string(c.value("only_" + first + "_fails", 0)) + ", only " + second + " fails on " +
      std::to_string(c.value("only_" + second + "_fails", 0)) + ". " + c.value("note", ""));
  std::vector<std::vector<std::string>> rows;
  for (const json& mode : c.value("reverse_modes", json::array())) {
    rows.push_back({mode.value("id", ""), SignatureText(mode.value("signature", json())),
                    std::to_string(mode.value("size", 0)), RegionText(mode),
                    Interval(mode.value("probability", json()))});
  }
  if (!rows.empty()) {
    body += Para("Where " + second + " fails and " + first + " succeeds:") +
            Table({"mode", "signature", "trials", "region", "P under nominal [95%]"}, rows);
  }
  return Section("compare", first + " against " + second, body);
}

bool ReadAll(const std::string& path, std::string* text) {
  const core::Parsed<std::string> file =
      core::ReadTextFile(path, core::kMaxRecordFileBytes, core::TextMode::kBytes);
  if (!file.ok()) return false;
  *text = *file.value;
  return true;
}

}  // namespace

std::string BuildFalsifyReportHtml(const json& modes, const std::vector<json>& iterations,
                                   const std::set<std::string>& pictures) {
  const std::string title = "MEND falsification report: " + modes.value("config", "?") + " under " +
                            modes.value("policy", "?");
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         Esc(title) + "</title>\n<style>" + ReportStyle() + "</style>\n</head>\n<body>\n<h1>" +
         Esc(title) +
         "</h1>\n<nav><a href=\"#estimate\">estimate</a><a href=\"#progress\">progress</a><a "
         "href=\"#modes\">modes</a><a href=\"#compare\">compare</a></nav>\n" +
         EstimateSection(modes) + ProgressSection(iterations) + ModesSection(modes, pictures) +
         CompareSection(modes) + "</body>\n</html>\n";
}

bool WriteFalsifyReport(const std::string& dir, std::string* error) {
  std::string text;
  if (!ReadAll(dir + "/modes.json", &text)) {
    *error = dir + "/modes.json: error: cannot read it";
    return false;
  }
  const json modes = JsonNestsAtMost(text) ? json::parse(text, nullptr, false) : json();
  if (!modes.is_object()) {
    *error = dir + "/modes.json: error: not a JSON object";
    return false;
  }
  std::vector<json> iterations;
  try {
    iterations = ReadJsonLines(dir + "/iterations.jsonl", true);
  } catch (const UsageError& e) {
    *error = e.what();
    return false;
  }
  std::set<std::string> pictures;
  for (const json& mode : modes.value("modes", json::array())) {
    for (const json& file : mode.value("representative", json()).value("pictures", json::array())) {
      if (file.is_string() &&
          std::filesystem::is_regular_file(dir + "/" + file.get<std::string>())) {
        pictures.insert(file.get<std::string>());
      }
    }
  }
  try {
    WriteFileAtomically(dir + "/report.html", BuildFalsifyReportHtml(modes, iterations, pictures));
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}

}  // namespace mend::campaign
