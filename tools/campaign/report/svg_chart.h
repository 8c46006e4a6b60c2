// Small inline-SVG charts for the campaign report (tools/campaign/report/report.h): horizontal bars
// with 95% interval whiskers, grouped bars, y (with interval) against x, and a heat-map table.
// Every chart is one `<svg class="chart" data-chart="ID">` with a title and axis labels, and
// every data mark carries `data-label` and `data-value` (the value in shortest round-trip form),
// so a test can read the numbers back from the DOM. Output depends only on the input.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_SVG_CHART_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_SVG_CHART_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::campaign {

//---------------------------------------------------------------------------------------------
// Text and numbers

// `text` with & < > " ' replaced by entities: safe in XML/HTML text and in quoted attributes.
std::string EscapeXml(std::string_view text);

// The shortest decimal that reads back as exactly `value` ("0.1", "2", "1e-07"); "nan" or
// "inf" for non-finite values. Used for data-value attributes.
std::string RoundTripNumber(double value);

// How a chart prints a value beside its mark.
struct NumberStyle {
  int digits = 2;        // after the decimal point
  bool percent = false;  // value 0.25 prints "25.0%" (digits then count after the point)
};

// `value` printed in `style` ("0.25", "25.0%").
std::string FormatNumber(double value, const NumberStyle& style);

// The colour of series (or policy) `index` in every chart: a fixed, colour-blind-safe cycle.
std::string SeriesColor(int index);

//---------------------------------------------------------------------------------------------
// Horizontal bar chart with interval whiskers

struct BarDatum {
  std::string label;
  double value = 0;
  std::optional<double> lo, hi;  // the 95% interval, when known
  std::string note;              // printed at the right of the row, e.g. "p = 0.031"
  int color = 0;                 // SeriesColor index
};

struct BarChart {
  std::string id;             // data-chart
  std::string title;          // above the chart
  std::string value_axis;     // label of the (horizontal) value axis
  std::string category_axis;  // label of the (vertical) category axis
  std::vector<BarDatum> bars;
  std::optional<double> domain_min, domain_max;  // default: the data and 0
  NumberStyle style;
};

// One bar per datum, drawn from 0 to its value (negative values to the left of a zero line),
// whiskers from lo to hi, the value (and interval) printed at the right.
std::string HorizontalBarChartSvg(const BarChart& chart);

//---------------------------------------------------------------------------------------------
// Grouped (vertical) bar chart

struct GroupedValue {
  std::optional<double> value;  // absent: no mark, "n/a" printed
  std::optional<double> lo, hi;
};

struct BarGroup {
  std::string label;                 // data-label of its marks
  std::vector<GroupedValue> values;  // one per series, in series order
};

struct GroupedBarChart {
  std::string id, title, value_axis, category_axis;
  std::vector<std::string> series;  // legend, data-series of the marks
  std::vector<BarGroup> groups;
  std::optional<double> domain_max;  // default: the data
  NumberStyle style;
};

// Groups along the horizontal axis, one bar per series within each group, with a legend.
std::string GroupedBarChartSvg(const GroupedBarChart& chart);

//---------------------------------------------------------------------------------------------
// y (with interval) against x

struct LinePoint {
  double x = 0, y = 0;
  std::optional<double> lo, hi;
};

struct LineSeries {
  std::string name;  // legend, data-series; a point's data-label is "NAME @ X"
  std::vector<LinePoint> points;
};

struct LineChart {
  std::string id, title, x_axis, y_axis;
  std::vector<LineSeries> series;
  std::vector<double> x_ticks;  // default: evenly spaced
  std::optional<double> y_min, y_max;
  NumberStyle style;
};

// One polyline of points per series, vertical whiskers for the intervals (series nudged
// apart so that their whiskers do not overlap), a legend.
std::string LineChartSvg(const LineChart& chart);

//---------------------------------------------------------------------------------------------
// Heat-map table

struct HeatMap {
  std::string id, title;
  std::string row_axis, column_axis;  // e.g. "true outcome", "identified outcome"
  std::vector<std::string> rows, columns;
  std::vector<std::vector<double>> cells;  // [row][column]; missing entries read as 0
};

// A grid of cells shaded by value (the diagonal outlined), each printing its value. A cell's
// data-label is "ROW | COLUMN"; it also carries data-row and data-column.
std::string HeatMapSvg(const HeatMap& map);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_SVG_CHART_H_
