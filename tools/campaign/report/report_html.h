// The HTML pieces of the campaign report (sections, paragraphs, tables) and how it prints the
// numbers it reads ("62.0%", "[55.1, 68.9]", "p < 0.001", "n/a" for an absent one). Internal
// to tools/campaign/report/report*.cc.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_REPORT_HTML_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_REPORT_HTML_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mend::campaign {

//---------------------------------------------------------------------------------------------
// Numbers

// `v` with `digits` after the point (as a percentage when `percent`), or "n/a".
std::string Fmt(const std::optional<double>& v, int digits = 2, bool percent = false);

// `v` as a percentage with one digit after the point ("62.0%"), or "n/a".
std::string Pct(const std::optional<double>& v);

// `v` as a whole number, or "n/a".
std::string Count(const std::optional<double>& v);

// "[lo, hi]" of the interval j[key] with one digit after the point, or "n/a".
std::string CiText(const nlohmann::json& j, const std::string& key, bool percent);

// "p = 0.031", "p < 0.001" or "p = n/a".
std::string PValue(const std::optional<double>& p);

//---------------------------------------------------------------------------------------------
// HTML

// `text` escaped for HTML text and quoted attributes.
std::string Esc(const std::string& text);

// `<section id="ID">` with an `<h2>` title around `body` (raw HTML).
std::string Section(const std::string& id, const std::string& title, const std::string& body);

// A paragraph of `text`.
std::string Para(const std::string& text);

// A paragraph of `text` saying that a part of the report is absent (greyed, in italics).
std::string Absent(const std::string& text);

// A table of `head` and `rows`: the first column left-aligned, the others numbers.
std::string Table(const std::vector<std::string>& head,
                  const std::vector<std::vector<std::string>>& rows);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_REPORT_HTML_H_
