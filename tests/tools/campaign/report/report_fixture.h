// Helpers of the report tests: a synthetic campaign directory (summary.json, results.jsonl,
// a tree and two snapshots), WriteReport's error, and the SVG marks of a page. Test-only: an
// anonymous namespace, one copy per test file.
#ifndef MEND_TESTS_TOOLS_CAMPAIGN_REPORT_REPORT_FIXTURE_H_
#define MEND_TESTS_TOOLS_CAMPAIGN_REPORT_REPORT_FIXTURE_H_

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "tools/campaign/report/report.h"
#include "tools/campaign/report/svg_chart.h"

namespace mend::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kChromium = "/usr/bin/chromium";

//---------------------------------------------------------------------------------------------
// Helpers

// a fresh directory for one test, kept afterwards so that its report can be looked at
std::string TestDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mend_report_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteText(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

std::string Be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

uint32_t Crc32(const std::string& bytes) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string PngChunk(const std::string& type, const std::string& data) {
  return Be32(static_cast<uint32_t>(data.size())) + type + data + Be32(Crc32(type + data));
}

// a valid RGB PNG of w x h pixels (at most 16 KiB of pixels: one stored deflate block)
std::string TinyPng(int w, int h, int r, int g, int b) {
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw += '\0';  // filter: none
    for (int x = 0; x < w; ++x) {
      const bool check = (x / 2 + y / 2) % 2 == 0;
      raw += static_cast<char>(check ? r : 255);
      raw += static_cast<char>(check ? g : 255);
      raw += static_cast<char>(check ? b : 255);
    }
  }
  uint32_t a = 1, s = 0;
  for (unsigned char c : raw) a = (a + c) % 65521, s = (s + a) % 65521;
  const auto len = static_cast<uint16_t>(raw.size());
  std::string zlib = {'\x78',
                      '\x01',
                      '\x01',
                      static_cast<char>(len & 0xff),
                      static_cast<char>(len >> 8),
                      static_cast<char>(~len & 0xff),
                      static_cast<char>((~len >> 8) & 0xff)};
  zlib += raw + Be32((s << 16) | a);
  const std::string ihdr = Be32(w) + Be32(h) + std::string{'\x08', '\x02', '\0', '\0', '\0'};
  return std::string("\x89PNG\r\n\x1a\n", 8) + PngChunk("IHDR", ihdr) + PngChunk("IDAT", zlib) +
         PngChunk("IEND", "");
}

std::string DecodeBase64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  uint32_t word = 0;
  int bits = 0;
  for (char c : text) {
    const std::size_t v = alphabet.find(c);
    if (v == std::string::npos) break;  // '=' or the end
    word = (word << 6) | static_cast<uint32_t>(v);
    if ((bits += 6) >= 8) out += static_cast<char>((word >> (bits -= 8)) & 0xff);
  }
  return out;
}

std::string DecodeEntities(std::string text) {
  for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at)) {
      text.replace(at, entity.size(), c);
      at += c.size();
    }
  }
  return text;
}

// a data mark of a chart, as the DOM has it
struct Mark {
  std::map<std::string, std::string> attrs;
  double Value() const { return std::stod(attrs.at("data-value")); }
};

// the marks of the <svg data-chart="ID">...</svg> in `dom`; none when it is absent
std::vector<Mark> ChartMarks(const std::string& dom, const std::string& id) {
  const std::size_t at = dom.find("data-chart=\"" + id + "\"");
  if (at == std::string::npos) return {};
  const std::string svg = dom.substr(at, dom.find("</svg>", at) - at);
  std::vector<Mark> marks;
  const std::regex tag("<(rect|circle)\\b[^>]*\\bdata-value=[^>]*>");
  const std::regex attr("([a-z-]+)=\"([^\"]*)\"");
  for (std::sregex_iterator t(svg.begin(), svg.end(), tag), end; t != end; ++t) {
    Mark mark;
    const std::string text = t->str();
    for (std::sregex_iterator a(text.begin(), text.end(), attr); a != end; ++a) {
      mark.attrs[(*a)[1]] = DecodeEntities((*a)[2]);
    }
    marks.push_back(mark);
  }
  return marks;
}

//---------------------------------------------------------------------------------------------
// A synthetic campaign

json PolicyStats(int successes, double aid, std::optional<double> diag, std::optional<double> moa,
                 double actions, double vision) {
  const double rate = successes / 20.0;
  return {{"trials", 20},
          {"successes", successes},
          {"success_rate", rate},
          {"success_ci", {rate - 0.2 > 0 ? rate - 0.2 : 0.0, rate + 0.15 < 1 ? rate + 0.15 : 1.0}},
          {"human_aid_rate", aid},
          {"false_success_rate", 0.05},
          {"diagnosis_accuracy", diag ? json(*diag) : json(nullptr)},
          {"diagnoses", diag ? 10 : 0},
          {"moa_accuracy", moa ? json(*moa) : json(nullptr)},
          {"moa_runs", moa ? 8 : 0},
          {"mean_actions", actions},
          {"mean_vision_calls", vision},
          {"mean_sim_time_s", 41.5},
          {"failed_trials", 20 - successes},
          {"status_counts", {{"success", successes}, {"human_aid", 20 - successes}}}};
}

json SweepPoints(double base) {
  json points = json::array();
  for (double v : {0.0, 0.01, 0.02}) {
    const double rate = base - v * 10;
    points.push_back({{"value", v},
                      {"trials", 7},
                      {"successes", 3},
                      {"success_rate", rate},
                      {"success_ci", {rate - 0.1, rate + 0.1}}});
  }
  return points;
}

json Paired(const std::string& a, const std::string& b, double d, double p) {
  return {{"a", a},         {"b", b},    {"difference", d}, {"difference_ci", {d - 0.1, d + 0.1}},
          {"mcnemar_p", p}, {"both", 5}, {"a_only", 4},     {"b_only", 1},
          {"neither", 10}};
}

json Summary() {
  return {
      {"config", "bench/campaigns/smoke.toml"},
      {"name", "smoke <test>"},
      {"trials", 20},
      {"seed", 7u},
      {"policies", {"none", "moa", "mend"}},
      {"per_policy",
       {{"none", PolicyStats(6, 0.7, std::nullopt, std::nullopt, 9.5, 2.0)},
        {"moa", PolicyStats(11, 0.4, 0.6, 0.75, 14.25, 5.5)},
        {"mend", PolicyStats(15, 0.2, 0.8, 0.875, 17.0, 6.0)}}},
      {"paired",
       {{"mend_vs_none", Paired("mend", "none", 0.45, 0.0021)},
        {"mend_vs_moa", Paired("mend", "moa", 0.2, 0.18)},
        {"moa_vs_none", Paired("moa", "none", 0.25, 0.07)}}},
      {"moa_confusion",
       {{"labels", {"NORMAL", "LEFT-TOUCH", "MISSED"}},
        {"counts",
         {{"NORMAL", {{"NORMAL", 6}, {"MISSED", 1}}},
          {"LEFT-TOUCH", {{"LEFT-TOUCH", 5}}},
          {"MISSED", {{"MISSED", 3}, {"NORMAL", 1}}}}}}},
      {"outcome_frequencies", {{"NORMAL", 30}, {"LEFT-TOUCH", 12}, {"MISSED", 9}, {"DROPPED", 3}}},
      {"sweep",
       {{"key", "camera.offset_x"},
        {"values", {0.0, 0.01, 0.02}},
        {"per_policy",
         {{"none", SweepPoints(0.4)}, {"moa", SweepPoints(0.6)}, {"mend", SweepPoints(0.9)}}}}}};
}

std::string Records() {
  std::string text;
  for (int trial = 0; trial < 2; ++trial) {
    for (const char* policy : {"none", "moa", "mend"}) {
      json failure = {
          {"node", 3},
          {"label", "grasp"},
          {"action", "MOVE-HAND-TO-GRASP"},
          {"trigger", "finger-gap"},
          {"explanation",
           {{"kind", "rock-slipped"}, {"reason", "the rock slid"}, {"chain", {"a", "b"}}}},
          {"true_causes", {"servo"}},
          {"diagnosis_correct", true},
          {"identified_outcome", "MISSED"},
          {"true_outcome", "MISSED"}};
      json record = {
          {"trial", trial},
          {"seed", 100 + trial},
          {"policy", policy},
          {"world", json::object()},
          {"status", "success"},
          {"success", true},
          {"believed_success", true},
          {"false_success", false},
          {"actions", 12},
          {"info_actions", 3 + trial},
          {"vision_calls", 4},
          {"sim_time_s", 40.0},
          {"failures", std::string(policy) == "none" ? json::array() : json::array({failure})}};
      text += record.dump() + "\n";
    }
  }
  return text;
}

// graphviz's output has an XML prolog and a DOCTYPE, which the report must drop
constexpr const char* kTreeSvg =
    "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
    "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\"\n"
    " \"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n"
    "<svg width=\"200pt\" height=\"80pt\" viewBox=\"0 0 200 80\" "
    "xmlns=\"http://www.w3.org/2000/svg\">\n<g id=\"graph0\" class=\"graph\">\n"
    "<ellipse fill=\"none\" stroke=\"black\" cx=\"100\" cy=\"40\" rx=\"90\" ry=\"30\"/>\n"
    "<text text-anchor=\"middle\" x=\"100\" y=\"44\">grasp failed</text>\n"
    "</g>\n</svg>\n";

struct Campaign {
  std::string dir, overview_png, closeup_png;
};

Campaign WriteCampaign(const std::string& dir) {
  Campaign c{dir, TinyPng(16, 12, 30, 120, 200), TinyPng(8, 8, 220, 90, 20)};
  WriteText(dir + "/summary.json", Summary().dump(2));
  WriteText(dir + "/results.jsonl", Records());
  WriteText(dir + "/trees/rock-slipped.svg", kTreeSvg);
  WriteText(dir + "/snapshots/LEFT-TOUCH-overview.png", c.overview_png);
  WriteText(dir + "/snapshots/LEFT-TOUCH-closeup.png", c.closeup_png);
  WriteText(dir + "/snapshots/index.json",
            R"([{"outcome":"LEFT-TOUCH","trial":1,"policy":"mend"}])");
  return c;
}

//---------------------------------------------------------------------------------------------
// WriteReport: errors, absent parts, determinism

std::string WriteReportError(const std::string& dir) {
  std::string error;
  EXPECT_FALSE(WriteReport(dir, &error));
  EXPECT_FALSE(fs::exists(dir + "/report.html.tmp"));
  return error;
}

}  // namespace
}  // namespace mend::campaign

#endif  // MEND_TESTS_TOOLS_CAMPAIGN_REPORT_REPORT_FIXTURE_H_
