// Tests for tools/campaign/report/svg_chart.cc: every chart is one <svg> whose marks carry their
// labels and values.
#include "tools/campaign/report/svg_chart.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace mend::campaign {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// how often `what` occurs in `text`
int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

//---------------------------------------------------------------------------------------------
// Chart builders

TEST(SvgChartTest, EscapesTextForXml) {
  EXPECT_EQ(EscapeXml("a<b & \"c\" > 'd'"), "a&lt;b &amp; &quot;c&quot; &gt; &#39;d&#39;");
}

TEST(SvgChartTest, NumbersRoundTripAndFormat) {
  EXPECT_EQ(RoundTripNumber(0.1), "0.1");
  EXPECT_EQ(RoundTripNumber(2), "2");
  EXPECT_EQ(std::stod(RoundTripNumber(2.0 / 3)), 2.0 / 3);
  EXPECT_EQ(FormatNumber(0.25, {1, true}), "25.0%");
  EXPECT_EQ(FormatNumber(-0.0001, {2, false}), "0.00");
  EXPECT_EQ(FormatNumber(-0.5, {1, false}), "-0.5");
}

TEST(SvgChartTest, HorizontalBarsCarryLabelsValuesAndWhiskers) {
  BarChart chart{"rates", "Rates <by> policy", "rate", "policy", {}, 0.0, 1.0, {1, true}};
  chart.bars = {{"a<b", 0.25, 0.1, 0.4, "p = 0.5", 0}, {"mend", 0.75, {}, {}, "", 1}};
  const std::string svg = HorizontalBarChartSvg(chart);
  EXPECT_THAT(svg, HasSubstr("class=\"chart\" data-chart=\"rates\""));
  EXPECT_THAT(svg, HasSubstr("Rates &lt;by&gt; policy"));
  EXPECT_THAT(svg, Not(HasSubstr("<by>")));
  EXPECT_EQ(Count(svg, "data-value="), 2);
  EXPECT_THAT(svg, HasSubstr("data-label=\"a&lt;b\" data-value=\"0.25\" data-lo=\"0.1\" "
                             "data-hi=\"0.4\""));
  EXPECT_THAT(svg, HasSubstr("data-label=\"mend\" data-value=\"0.75\">"));
  EXPECT_THAT(svg, HasSubstr("25.0% [10.0%, 40.0%]   p = 0.5"));
  EXPECT_THAT(svg, HasSubstr(">rate</text>"));    // value axis
  EXPECT_THAT(svg, HasSubstr(">policy</text>"));  // category axis
  EXPECT_EQ(Count(svg, "<svg"), 1);
  EXPECT_EQ(Count(svg, "</svg>"), 1);
}

TEST(SvgChartTest, NegativeBarsGrowLeftOfZero) {
  BarChart chart{"d", "t", "x", "y", {{"neg", -0.5, -0.8, -0.2, "", 0}}, {}, {}, {}};
  const std::string svg = HorizontalBarChartSvg(chart);
  EXPECT_THAT(svg, HasSubstr("data-value=\"-0.5\""));
  EXPECT_THAT(svg, HasSubstr(">-0.50 [-0.80, -0.20]</text>"));
}

TEST(SvgChartTest, GroupedBarsSkipAbsentValues) {
  GroupedBarChart chart{"g", "Accuracy", "accuracy", "policy", {"diag", "moa"}, {}, 1.0, {}};
  chart.groups = {{"none", {{{}, {}, {}}, {{}, {}, {}}}},
                  {"mend", {{0.5, 0.3, 0.7}, {1.0, {}, {}}}}};
  const std::string svg = GroupedBarChartSvg(chart);
  EXPECT_EQ(Count(svg, "data-value="), 2);
  EXPECT_EQ(Count(svg, ">n/a</text>"), 2);
  EXPECT_THAT(svg, HasSubstr("data-label=\"mend\" data-series=\"moa\" data-value=\"1\""));
  EXPECT_THAT(svg, HasSubstr(">diag</text>"));  // legend
}

TEST(SvgChartTest, LinePointsNameTheirSeriesAndX) {
  LineChart chart{"s", "Sweep", "offset", "success", {}, {0, 0.5}, 0.0, 1.0, {}};
  chart.series = {{"mend", {{0, 0.9, 0.8, 0.95}, {0.5, 0.6, 0.5, 0.7}}},
                  {"none", {{0, 0.4, {}, {}}}}};
  const std::string svg = LineChartSvg(chart);
  EXPECT_EQ(Count(svg, "<circle class=\"mark\""), 3);
  EXPECT_EQ(Count(svg, "<polyline"), 2);
  EXPECT_THAT(svg, HasSubstr("data-label=\"mend @ 0.5\" data-series=\"mend\" data-x=\"0.5\" "
                             "data-value=\"0.6\" data-lo=\"0.5\" data-hi=\"0.7\""));
  EXPECT_THAT(svg, HasSubstr(">offset</text>"));
}

TEST(SvgChartTest, HeatMapHasOneCellPerPairAndOutlinesTheDiagonal) {
  HeatMap map{
      "c", "Confusion", "true", "identified", {"A", "B"}, {"A", "B", "C"}, {{3, 1}, {0, 4, 2}}};
  const std::string svg = HeatMapSvg(map);
  EXPECT_EQ(Count(svg, "class=\"mark\""), 6);
  EXPECT_EQ(Count(svg, "stroke=\"#111\""), 2);  // A|A and B|B
  EXPECT_THAT(svg, HasSubstr("data-label=\"A | C\" data-row=\"A\" data-column=\"C\" "
                             "data-value=\"0\""));  // a missing entry reads as 0
  EXPECT_THAT(svg, HasSubstr("data-label=\"B | C\" data-row=\"B\" data-column=\"C\" "
                             "data-value=\"2\""));
}

}  // namespace
}  // namespace mend::campaign
