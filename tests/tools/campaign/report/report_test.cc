// Tests for tools/campaign/report/report.cc (the chart builders: svg_chart_test.cc; the page in
// a browser: report_browser_test.cc): the HTML of a synthetic campaign, the errors for bad
// inputs, the record digest, and the same bytes for the same directory.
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

#include "tests/tools/campaign/report/report_fixture.h"

namespace mend::campaign {
namespace {

TEST(ReportTest, Base64FollowsRfc4648) {
  EXPECT_EQ(EncodeBase64(""), "");
  EXPECT_EQ(EncodeBase64("f"), "Zg==");
  EXPECT_EQ(EncodeBase64("fo"), "Zm8=");
  EXPECT_EQ(EncodeBase64("foo"), "Zm9v");
  EXPECT_EQ(EncodeBase64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(EncodeBase64(std::string("\xff\xfe\x00", 3)), "//4A");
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

}  // namespace
}  // namespace mend::campaign
