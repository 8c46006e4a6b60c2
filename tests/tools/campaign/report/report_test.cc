// Tests for tools/campaign/report/report.cc (the chart builders: svg_chart_test.cc). The end-to-end
// test writes a synthetic campaign directory, renders report.html, opens it in headless Chromium
// (/usr/bin/chromium) and reads every chart's numbers back from the dumped DOM; it skips only when
// Chromium is not installed.
#include "tools/campaign/report/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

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

TEST(ReportTest, Base64FollowsRfc4648) {
  EXPECT_EQ(EncodeBase64(""), "");
  EXPECT_EQ(EncodeBase64("f"), "Zg==");
  EXPECT_EQ(EncodeBase64("fo"), "Zm8=");
  EXPECT_EQ(EncodeBase64("foo"), "Zm9v");
  EXPECT_EQ(EncodeBase64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(EncodeBase64(std::string("\xff\xfe\x00", 3)), "//4A");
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

TEST(ReportTest, MalformedJsonlLineNamesTheFileAndTheLine) {
  const std::string dir = TestDir("bad_jsonl");
  WriteText(dir + "/summary.json", Summary().dump());
  WriteText(dir + "/report.html", "earlier");
  const std::string lines = R"({"trial":0,"policy":"none"})"
                            "\n\n"
                            R"({"trial":1,"policy":)"
                            "\n";
  WriteText(dir + "/results.jsonl", lines);
  EXPECT_THAT(WriteReportError(dir),
              HasSubstr(dir + "/results.jsonl:3: error: not valid JSON: column "));
  EXPECT_EQ(ReadText(dir + "/report.html"), "earlier");  // left as it was

  WriteText(dir + "/results.jsonl", "{\"trial\":0,\"policy\":\"none\"}\n[1, 2]\n");
  EXPECT_THAT(WriteReportError(dir),
              HasSubstr("results.jsonl:2: error: a record must be a JSON object"));
  WriteText(dir + "/results.jsonl", "{\"trial\":\"zero\",\"policy\":\"none\"}\n");
  EXPECT_THAT(WriteReportError(dir),
              HasSubstr("results.jsonl:1: error: \"trial\" must be an integer"));
}

TEST(ReportTest, MissingOrMalformedSummaryNamesTheFile) {
  const std::string dir = TestDir("bad_summary");
  WriteText(dir + "/results.jsonl", "");
  EXPECT_THAT(WriteReportError(dir), HasSubstr(dir + "/summary.json: error: cannot read it"));
  WriteText(dir + "/summary.json", "{\"trials\": 3,");
  EXPECT_THAT(WriteReportError(dir), HasSubstr("summary.json: error: not valid JSON: parse error"));
  json summary = Summary();
  summary.erase("policies");
  WriteText(dir + "/summary.json", summary.dump());
  EXPECT_THAT(WriteReportError(dir), HasSubstr("summary.json: error: \"policies\" must be"));
  summary = Summary();
  summary["per_policy"].erase("moa");
  WriteText(dir + "/summary.json", summary.dump());
  EXPECT_THAT(WriteReportError(dir), HasSubstr("has no object for policy \"moa\""));
  fs::remove(dir + "/results.jsonl");
  WriteText(dir + "/summary.json", Summary().dump());
  EXPECT_THAT(WriteReportError(dir), HasSubstr(dir + "/results.jsonl: error: cannot read it"));
}

TEST(ReportTest, AbsentOptionalPartsAreSentences) {
  const std::string dir = TestDir("minimal");
  json summary = Summary();
  for (const char* key : {"sweep", "paired", "moa_confusion", "outcome_frequencies"}) {
    summary.erase(key);
  }
  WriteText(dir + "/summary.json", summary.dump());
  WriteText(dir + "/results.jsonl", "");
  std::string error;
  ASSERT_TRUE(WriteReport(dir, &error)) << error;
  const std::string html = ReadText(dir + "/report.html");
  EXPECT_THAT(html, HasSubstr("This campaign sweeps no parameter."));
  EXPECT_THAT(html, HasSubstr("The summary has no paired comparisons."));
  EXPECT_THAT(html, HasSubstr("The summary has no MOA confusion matrix"));
  EXPECT_THAT(html, HasSubstr("The summary has no outcome frequencies."));
  EXPECT_THAT(html, HasSubstr("No failure trees were written"));
  EXPECT_THAT(html, HasSubstr("No outcome snapshots were written"));
  EXPECT_THAT(html, HasSubstr("data-chart=\"success\""));
}

TEST(ReportTest, DotTreeIsShownWhenThereIsNoSvgAndABadIndexIsAWarning) {
  const std::string dir = TestDir("dot_tree");
  WriteText(dir + "/summary.json", Summary().dump());
  WriteText(dir + "/results.jsonl", Records());
  WriteText(dir + "/trees/rock-slipped.dot", "digraph { a -> b }\n");
  WriteText(dir + "/snapshots/index.json", "{not json");
  WriteText(dir + "/snapshots/MISSED-overview.png", TinyPng(2, 2, 0, 0, 0));
  std::string error;
  ASSERT_TRUE(WriteReport(dir, &error)) << error;
  const std::string html = ReadText(dir + "/report.html");
  EXPECT_THAT(html, HasSubstr("<pre>digraph { a -&gt; b }\n</pre>"));
  EXPECT_THAT(html, HasSubstr("trial 0, policy moa, MOVE-HAND-TO-GRASP: the rock slid"));
  EXPECT_THAT(html, HasSubstr("index.json is not a JSON array"));
  EXPECT_THAT(html, HasSubstr("No closeup snapshot of MISSED."));
  EXPECT_THAT(html, HasSubstr("<figcaption>MISSED (overview, close-up)</figcaption>"));
}

TEST(ReportTest, OddShapesReadAsNotAvailable) {
  ReportInputs in;
  in.summary = {{"policies", {1, "mend"}},
                {"per_policy", {{"mend", {{"success_rate", "high"}, {"status_counts", 3}}}}},
                {"moa_confusion", {{"labels", 4}, {"counts", {{"A", 2}}}}},
                {"sweep", {{"per_policy", {{"mend", 5}}}}}};
  in.records.Add(json(3));
  in.records.Add(json{{"failures", 7}});
  in.failure_trees["kind"] = "no svg here";
  std::string html;
  ASSERT_NO_THROW(html = BuildReportHtml(in));
  EXPECT_THAT(html, HasSubstr("<td>mend</td><td class=\"num\">n/a</td>"));
  EXPECT_THAT(html, HasSubstr("The SVG of this tree holds no &lt;svg&gt; element."));
  ASSERT_NO_THROW(BuildReportHtml(ReportInputs{}));
}

TEST(ReportTest, RecordsAreDigestedOneAtATime) {
  RecordDigest digest;
  const json failure = {{"action", "GRASP"},
                        {"explanation", {{"kind", "SLIDE-OUT@GRASP"}, {"reason", "it slid"}}}};
  digest.Add({{"trial", 2}, {"policy", "mend"}, {"info_actions", 3}, {"failures", {failure}}});
  digest.Add({{"trial", 3}, {"policy", "mend"}, {"info_actions", 1}, {"failures", {failure}}});
  digest.Add({{"trial", 3}, {"policy", "none"}, {"failures", json::array()}});
  EXPECT_EQ(digest.records(), 3u);
  EXPECT_EQ(digest.InfoActions("mend").sum, 4);
  EXPECT_EQ(digest.InfoActions("mend").count, 2);
  EXPECT_EQ(digest.InfoActions("none").count, 0);  // no number there
  EXPECT_EQ(digest.Caption("SLIDE-OUT@GRASP"),
            "trial 2, policy mend, GRASP: it slid");  // the first
  EXPECT_EQ(digest.Caption("COLLISION@LIFT"), "");
}

TEST(ReportTest, ALastLineWithoutItsNewlineIsARecordAndBlankLinesAreSkipped) {
  const std::string dir = TestDir("no_newline");
  WriteText(dir + "/summary.json", Summary().dump());
  WriteText(
      dir + "/results.jsonl",
      "\xef\xbb\xbf{\"trial\":0,\"policy\":\"none\"}\r\n \t\n{\"trial\":1,\"policy\":\"none\"}");
  ReportInputs in;
  std::string error;
  ASSERT_TRUE(ReadReportInputs(dir, &in, &error)) << error;
  EXPECT_EQ(in.records.records(), 2u);
  WriteText(dir + "/results.jsonl", "{\"trial\":0,\"policy\":\"none\"}\n{\"trial\":1,");
  EXPECT_THAT(WriteReportError(dir),
              HasSubstr(dir + "/results.jsonl:2: error: not valid JSON: column "));
}

TEST(ReportTest, SameDirectoryGivesTheSameBytes) {
  const std::string dir = TestDir("deterministic");
  WriteCampaign(dir);
  std::string error;
  ASSERT_TRUE(WriteReport(dir, &error)) << error;
  const std::string first = ReadText(dir + "/report.html");
  ASSERT_TRUE(WriteReport(dir, &error)) << error;
  EXPECT_EQ(ReadText(dir + "/report.html"), first);
  EXPECT_FALSE(fs::exists(dir + "/report.html.tmp"));
  ReportInputs in;
  ASSERT_TRUE(ReadReportInputs(dir, &in, &error)) << error;
  EXPECT_EQ(BuildReportHtml(in), first);
  EXPECT_THAT(first, Not(HasSubstr("<script")));
  EXPECT_THAT(first, Not(HasSubstr("<?xml")));  // the tree's prolog is dropped
}

//---------------------------------------------------------------------------------------------
// The page in a browser

// runs Chromium headless on `html`; returns its exit status, stdout in `out`
int RunChromium(const std::string& dir, const std::string& args, const std::string& out) {
  const std::string command = std::string("timeout 120 ") + kChromium +
                              " --headless=new --no-sandbox --disable-gpu --user-data-dir='" + dir +
                              "/chromium-profile' " + args + " > '" + out + "' 2> '" + dir +
                              "/chromium.log'";
  return std::system(command.c_str());
}

void ExpectPolicyChart(const std::string& dom, const std::string& id, const std::string& key) {
  const json summary = Summary();
  const std::vector<Mark> marks = ChartMarks(dom, id);
  ASSERT_EQ(marks.size(), 3u) << id;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const std::string policy = summary["policies"][i];
    EXPECT_EQ(marks[i].attrs.at("data-label"), policy) << id;
    EXPECT_EQ(marks[i].Value(), summary["per_policy"][policy][key].get<double>()) << id;
  }
}

void ExpectChartsMatchTheSummary(const std::string& dom) {
  const json summary = Summary();
  ExpectPolicyChart(dom, "success", "success_rate");
  ExpectPolicyChart(dom, "human_aid", "human_aid_rate");
  ExpectPolicyChart(dom, "vision_calls", "mean_vision_calls");
  ExpectPolicyChart(dom, "actions", "mean_actions");
  const std::vector<Mark> success = ChartMarks(dom, "success");
  ASSERT_EQ(success.size(), 3u);
  EXPECT_EQ(std::stod(success[2].attrs.at("data-lo")),
            summary["per_policy"]["mend"]["success_ci"][0]);
  const std::vector<Mark> paired = ChartMarks(dom, "paired");
  ASSERT_EQ(paired.size(), 3u);
  for (const Mark& m : paired) {
    const std::string a = m.attrs.at("data-label").substr(0, m.attrs.at("data-label").find(' '));
    const std::string b = m.attrs.at("data-label").substr(m.attrs.at("data-label").rfind(' ') + 1);
    EXPECT_EQ(m.Value(), summary["paired"][a + "_vs_" + b]["difference"].get<double>());
  }
  EXPECT_EQ(ChartMarks(dom, "diagnosis").size(), 4u);  // none has neither accuracy
  const std::vector<Mark> sweep = ChartMarks(dom, "sweep");
  ASSERT_EQ(sweep.size(), 9u);
  for (const Mark& m : sweep) {
    const json& points = summary["sweep"]["per_policy"][m.attrs.at("data-series")];
    const double x = std::stod(m.attrs.at("data-x"));
    for (const json& p : points) {
      if (p["value"].get<double>() == x) {
        EXPECT_EQ(m.Value(), p["success_rate"].get<double>()) << m.attrs.at("data-label");
      }
    }
  }
  const std::vector<Mark> confusion = ChartMarks(dom, "confusion");
  ASSERT_EQ(confusion.size(), 9u);
  for (const Mark& m : confusion) {
    const json& row = summary["moa_confusion"]["counts"][m.attrs.at("data-row")];
    EXPECT_EQ(m.Value(), row.value(m.attrs.at("data-column"), 0)) << m.attrs.at("data-label");
  }
  const std::vector<Mark> outcomes = ChartMarks(dom, "outcomes");
  ASSERT_EQ(outcomes.size(), 4u);
  EXPECT_EQ(outcomes[0].attrs.at("data-label"), "NORMAL");  // most frequent first
  EXPECT_EQ(outcomes[0].Value(), 30);
}

void ExpectSectionsTreesAndSnapshots(const std::string& dom, const Campaign& c) {
  for (const char* id : {"overview", "success", "paired", "human_aid", "vision_calls", "actions",
                         "diagnosis", "sweep", "confusion", "outcomes", "trees", "snapshots"}) {
    EXPECT_THAT(dom, HasSubstr("<section id=\"" + std::string(id) + "\">\n<h2>")) << id;
  }
  EXPECT_EQ(Count(dom, "class=\"chart\""), 9);
  EXPECT_THAT(dom, HasSubstr("smoke &lt;test&gt;"));
  EXPECT_THAT(dom, HasSubstr("bench/campaigns/smoke.toml"));
  EXPECT_THAT(dom, HasSubstr("<g id=\"graph0\" class=\"graph\">"));  // the tree, inline
  EXPECT_THAT(dom, HasSubstr("LEFT-TOUCH, trial 1, policy mend"));
  const std::regex img(
      "<img class=\"(overview|closeup)\"[^>]*src=\"data:image/png;base64,([^\"]*)\"");
  std::map<std::string, std::string> pngs;
  for (std::sregex_iterator i(dom.begin(), dom.end(), img), end; i != end; ++i) {
    pngs[(*i)[1]] = DecodeBase64((*i)[2]);
  }
  EXPECT_EQ(pngs["overview"], c.overview_png);
  EXPECT_EQ(pngs["closeup"], c.closeup_png);
  EXPECT_THAT(dom, Not(HasSubstr("src=\"http")));
  EXPECT_THAT(dom, Not(HasSubstr("href=\"http")));
}

TEST(ReportBrowserTest, ChromiumShowsEveryChartWithTheSummaryNumbers) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is not installed";
  const std::string dir = TestDir("browser");
  const Campaign campaign = WriteCampaign(dir);
  std::string error;
  ASSERT_TRUE(WriteReport(dir, &error)) << error;
  const std::string url = "file://" + dir + "/report.html";
  ASSERT_EQ(RunChromium(dir, "--dump-dom '" + url + "'", dir + "/dom.html"), 0)
      << ReadText(dir + "/chromium.log");
  const std::string dom = ReadText(dir + "/dom.html");
  ASSERT_THAT(dom, HasSubstr("</html>")) << ReadText(dir + "/chromium.log");
  ExpectChartsMatchTheSummary(dom);
  ExpectSectionsTreesAndSnapshots(dom, campaign);

  const std::string png = dir + "/report.png";
  ASSERT_EQ(RunChromium(dir, "--screenshot='" + png + "' --window-size=1280,4000 '" + url + "'",
                        dir + "/screenshot.out"),
            0)
      << ReadText(dir + "/chromium.log");
  const std::string shot = ReadText(png);
  ASSERT_GT(shot.size(), 20000u) << png;
  EXPECT_EQ(shot.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(shot.substr(16, 8), Be32(1280) + Be32(4000));  // IHDR width, height
  std::cout << "report: " << dir << "/report.html\nscreenshot: " << png << "\n";
}

// A payload that, run as HTML, changes the page: the title, and an attribute of <body>.
const std::string kPayload =
    "<script>document.title='PWNED'</script><img src=x "
    "onerror=\"document.body.setAttribute('data-pwned','1')\">";

TEST(ReportBrowserTest, StringsFromFilesShowAsTextAndNeverRun) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is not installed";
  const std::string dir = TestDir("hostile");
  WriteCampaign(dir);
  // every string the report takes from the campaign's files: the config's name and path (from
  // --config), a failure's label, action, explanation and outcomes (results.jsonl), the
  // outcomes of the summary and of the snapshot index, and a tree's file name
  json summary = Summary();
  summary["name"] = "name " + kPayload;
  summary["config"] = "config " + kPayload + ".toml";
  summary["outcome_frequencies"][kPayload] = 2;
  summary["moa_confusion"]["labels"].push_back(kPayload);
  summary["moa_confusion"]["counts"][kPayload] = {{kPayload, 1}};
  WriteText(dir + "/summary.json", summary.dump(2));
  const std::string records = Records();
  json record = json::parse(records.substr(0, records.find('\n')));
  record["policy"] = "mend";
  record["failures"] = {{{"node", 1},
                         {"label", kPayload},
                         {"action", kPayload},
                         {"trigger", kPayload},
                         {"explanation", {{"kind", kPayload}, {"reason", kPayload}}},
                         {"true_causes", {kPayload}},
                         {"diagnosis_correct", false},
                         {"identified_outcome", kPayload},
                         {"true_outcome", kPayload}}};
  WriteText(dir + "/results.jsonl", records + record.dump() + "\n");
  WriteText(dir + "/trees/" + std::string("<b onmouseover=x>kind") + ".svg", kTreeSvg);
  WriteText(dir + "/snapshots/index.json",
            json::array({{{"outcome", kPayload}, {"trial", 1}, {"policy", kPayload}}}).dump());
  // a tree whose SVG carries a script and an event handler
  WriteText(dir + "/trees/scripted.svg",
            "<svg xmlns=\"http://www.w3.org/2000/svg\" onload=\"document.body.setAttribute("
            "'data-pwned','svg')\"><script>document.title='PWNED'</script>"
            "<text x=\"1\" y=\"9\">tree</text></svg>\n");
  std::string error;
  ASSERT_TRUE(WriteReport(dir, &error)) << error;
  const std::string html = ReadText(dir + "/report.html");
  EXPECT_THAT(html, Not(HasSubstr("<script")));
  EXPECT_THAT(html, Not(HasSubstr("<img src=x")));
  EXPECT_THAT(html, Not(HasSubstr("onload=")));
  EXPECT_THAT(html, Not(HasSubstr("<b onmouseover")));
  EXPECT_THAT(html, HasSubstr("src=\"data:image/svg+xml;base64,"));   // the scripted tree
  EXPECT_THAT(html, HasSubstr("<g id=\"graph0\" class=\"graph\">"));  // graphviz's, inline
  const std::string url = "file://" + dir + "/report.html";
  ASSERT_EQ(RunChromium(dir, "--dump-dom '" + url + "'", dir + "/dom.html"), 0)
      << ReadText(dir + "/chromium.log");
  const std::string dom = ReadText(dir + "/dom.html");
  ASSERT_THAT(dom, HasSubstr("</html>")) << ReadText(dir + "/chromium.log");
  // the payloads' effects: an attribute of <body>, the title
  EXPECT_FALSE(std::regex_search(dom, std::regex("<body[^>]*data-pwned")));
  EXPECT_THAT(dom, HasSubstr("<title>MEND campaign report: name &lt;script&gt;"));
  EXPECT_THAT(dom, Not(HasSubstr("<img src=\"x\"")));
  // the browser shows the payload as text: its serialised DOM escapes it again
  EXPECT_THAT(dom, HasSubstr("name &lt;script&gt;document.title='PWNED'&lt;/script&gt;"));
  EXPECT_THAT(dom, HasSubstr("config &lt;script&gt;"));
  EXPECT_GE(Count(dom, "&lt;script&gt;document.title"), 5);
}

}  // namespace
}  // namespace mend::campaign
