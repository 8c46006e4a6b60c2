#include "tools/campaign/report/report_html.h"

#include "tools/campaign/report/report_json.h"
#include "tools/campaign/report/svg_chart.h"

namespace mend::campaign {

using nlohmann::json;

//---------------------------------------------------------------------------------------------
// Numbers

std::string Fmt(const std::optional<double>& v, int digits, bool percent) {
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

//---------------------------------------------------------------------------------------------
// HTML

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

}  // namespace mend::campaign
