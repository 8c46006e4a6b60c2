// The end-to-end test of tools/campaign/report/report.cc: writes a synthetic campaign directory,
// renders report.html, opens it in headless Chromium (/usr/bin/chromium) and reads every chart's
// numbers back from the dumped DOM; it skips only when Chromium is not installed.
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

#include "tests/tools/campaign/report/report_fixture.h"
#include "tools/campaign/report/report.h"

namespace mend::campaign {
namespace {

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
