#include "tools/campaign/report/report.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "tools/campaign/report/report_html.h"
#include "tools/campaign/report/report_json.h"
#include "tools/campaign/report/report_reader.h"
#include "tools/campaign/report/report_sections.h"

namespace mend::campaign {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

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

std::string ReportStyle() {
  return kStyle;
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
