#include "tools/campaign/report/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tools/campaign/report/svg_axes.h"

namespace mend::campaign {

//---------------------------------------------------------------------------------------------
// Horizontal bar chart with interval whiskers

namespace {

// the value domain of a bar chart: the data, 0, and the chart's bounds
Scale BarScale(const BarChart& chart, double p0, double p1) {
  double lo = 0, hi = 0;
  for (const BarDatum& bar : chart.bars) {
    lo = std::min({lo, bar.value, bar.lo.value_or(bar.value)});
    hi = std::max({hi, bar.value, bar.hi.value_or(bar.value)});
  }
  const bool fixed = chart.domain_min && chart.domain_max;
  if (chart.domain_min) lo = std::min(lo, *chart.domain_min);
  if (chart.domain_max) hi = std::max(hi, *chart.domain_max);
  return NiceScale(lo, hi, p0, p1, !fixed);
}

std::string BarRow(const BarChart& chart, const BarDatum& bar, const Scale& s, double y,
                   double text_x) {
  const double bar_h = 16, zero = s.Map(s.Clamp(0)), end = s.Map(s.Clamp(bar.value));
  std::string svg = Text(s.p0 - 8, y + 4, bar.label, "end");
  svg += "<rect class=\"mark\" x=\"" + Px(std::min(zero, end)) + "\" y=\"" + Px(y - bar_h / 2) +
         "\" width=\"" + Px(std::abs(end - zero)) + "\" height=\"" + Px(bar_h) + "\" fill=\"" +
         SeriesColor(bar.color) + "\"" + Attr("data-label", bar.label) +
         Attr("data-value", RoundTripNumber(bar.value)) + IntervalAttrs(bar.lo, bar.hi) +
         "><title>" +
         EscapeXml(bar.label + ": " + ValueText(bar.value, bar.lo, bar.hi, chart.style)) +
         "</title></rect>\n";
  if (bar.lo && bar.hi) {
    svg += Whisker(s.Map(s.Clamp(*bar.lo)), s.Map(s.Clamp(*bar.hi)), y, false);
  }
  std::string text = ValueText(bar.value, bar.lo, bar.hi, chart.style);
  if (!bar.note.empty()) text += "   " + bar.note;
  return svg + Text(text_x, y + 4, text);
}

}  // namespace

std::string HorizontalBarChartSvg(const BarChart& chart) {
  std::vector<std::string> labels, texts;
  for (const BarDatum& bar : chart.bars) {
    labels.push_back(bar.label);
    texts.push_back(ValueText(bar.value, bar.lo, bar.hi, chart.style) + "   " + bar.note);
  }
  const double row_h = 26, top = 44;
  const double left = 28 + std::min(WidestText(labels) + 12, 240.0);
  const double right = kWidth - std::min(WidestText(texts) + 20, 300.0);
  const double rows = std::max<double>(1, static_cast<double>(chart.bars.size()));
  const double axis_y = top + rows * row_h, height = axis_y + 48;
  const Scale s = BarScale(chart, left, right);
  std::string svg = SvgOpen(chart.id, chart.title, kWidth, height);
  svg += HorizontalAxis(s, top, axis_y, chart.style);
  for (std::size_t i = 0; i < chart.bars.size(); ++i) {
    svg +=
        BarRow(chart, chart.bars[i], s, top + (static_cast<double>(i) + 0.5) * row_h, right + 10);
  }
  if (chart.bars.empty()) svg += NoData((left + right) / 2, top + row_h / 2 + 4);
  svg += Text((left + right) / 2, axis_y + 36, chart.value_axis, "middle");
  svg += RotatedText(12, (top + axis_y) / 2, chart.category_axis);
  return svg + "</svg>\n";
}

//---------------------------------------------------------------------------------------------
// Grouped (vertical) bar chart

namespace {

Scale GroupedScale(const GroupedBarChart& chart, double p0, double p1) {
  double hi = chart.domain_max.value_or(0);
  for (const BarGroup& group : chart.groups) {
    for (const GroupedValue& v : group.values) {
      if (v.value) hi = std::max({hi, *v.value, v.hi.value_or(*v.value)});
    }
  }
  return NiceScale(0, hi, p0, p1, !chart.domain_max);
}

std::string GroupedBar(const GroupedBarChart& chart, const BarGroup& group, std::size_t series,
                       const Scale& s, double x, double width) {
  const GroupedValue& v = group.values[series];
  const double base = s.Map(0), cx = x + width / 2;
  if (!v.value) return Text(cx, base - 4, "n/a", "middle", " font-size=\"10\" fill=\"#888\"");
  const double top = s.Map(s.Clamp(*v.value));
  const std::string name = series < chart.series.size() ? chart.series[series] : "";
  std::string svg =
      "<rect class=\"mark\" x=\"" + Px(x) + "\" y=\"" + Px(std::min(top, base)) + "\" width=\"" +
      Px(width) + "\" height=\"" + Px(std::abs(base - top)) + "\" fill=\"" +
      SeriesColor(static_cast<int>(series)) + "\"" + Attr("data-label", group.label) +
      Attr("data-series", name) + Attr("data-value", RoundTripNumber(*v.value)) +
      IntervalAttrs(v.lo, v.hi) + "><title>" +
      EscapeXml(group.label + ", " + name + ": " + ValueText(*v.value, v.lo, v.hi, chart.style)) +
      "</title></rect>\n";
  double label_y = top - 4;
  if (v.lo && v.hi) {
    svg += Whisker(s.Map(s.Clamp(*v.lo)), s.Map(s.Clamp(*v.hi)), cx, true);
    label_y = std::min(label_y, s.Map(s.Clamp(*v.hi)) - 4);
  }
  return svg +
         Text(cx, label_y, FormatNumber(*v.value, chart.style), "middle", " font-size=\"10\"");
}

}  // namespace

std::string GroupedBarChartSvg(const GroupedBarChart& chart) {
  const double left = 70, right = kWidth - 20, top = 76, bottom = 316;
  const Scale s = GroupedScale(chart, bottom, top);
  std::string svg = SvgOpen(chart.id, chart.title, kWidth, bottom + 52);
  svg += Legend(chart.series, left, 46);
  svg += VerticalAxis(s, left, right, chart.style);
  const double n = std::max<double>(1, static_cast<double>(chart.groups.size()));
  const double group_w = (right - left) / n;
  const double m = std::max<double>(1, static_cast<double>(chart.series.size()));
  const double bar_w = std::min(40.0, group_w * 0.8 / m);
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const double x0 = left + group_w * (static_cast<double>(g) + 0.5) - bar_w * m / 2;
    const BarGroup& group = chart.groups[g];
    for (std::size_t k = 0; k < group.values.size() && k < chart.series.size(); ++k) {
      svg += GroupedBar(chart, group, k, s, x0 + bar_w * static_cast<double>(k), bar_w);
    }
    svg +=
        Text(left + group_w * (static_cast<double>(g) + 0.5), bottom + 16, group.label, "middle");
  }
  if (chart.groups.empty()) svg += NoData((left + right) / 2, (top + bottom) / 2);
  svg += Text((left + right) / 2, bottom + 40, chart.category_axis, "middle");
  svg += RotatedText(14, (top + bottom) / 2, chart.value_axis);
  return svg + "</svg>\n";
}

//---------------------------------------------------------------------------------------------
// y (with interval) against x

namespace {

Scale LineXScale(const LineChart& chart, double p0, double p1) {
  std::vector<double> xs = chart.x_ticks;
  for (const LineSeries& series : chart.series) {
    for (const LinePoint& p : series.points) xs.push_back(p.x);
  }
  if (xs.empty()) return NiceScale(0, 1, p0, p1);
  const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
  const double pad = *hi > *lo ? (*hi - *lo) * 0.06 : std::max(std::abs(*lo) * 0.1, 0.5);
  Scale s = NiceScale(*lo - pad, *hi + pad, p0, p1, false);
  return s;
}

Scale LineYScale(const LineChart& chart, double p0, double p1) {
  double lo = chart.y_min.value_or(0), hi = chart.y_max.value_or(0);
  for (const LineSeries& series : chart.series) {
    for (const LinePoint& p : series.points) {
      lo = std::min({lo, p.y, p.lo.value_or(p.y)});
      hi = std::max({hi, p.y, p.hi.value_or(p.y)});
    }
  }
  return NiceScale(lo, hi, p0, p1, !(chart.y_min && chart.y_max));
}

std::string XAxis(const LineChart& chart, const Scale& s, double top, double y) {
  std::vector<double> ticks = chart.x_ticks.empty() ? Ticks(s) : chart.x_ticks;
  std::string svg;
  for (double tick : ticks) {
    const double x = s.Map(tick);
    svg += Line(x, top, x, y, kGridColor);
    svg +=
        Text(x, y + 14, chart.x_ticks.empty() ? TickLabel(tick, s.step, {}) : RoundTripNumber(tick),
             "middle");
  }
  return svg + Line(s.p0, y, s.p1, y, kAxisColor);
}

std::string SeriesSvg(const LineChart& chart, std::size_t index, const Scale& xs, const Scale& ys,
                      double nudge) {
  const LineSeries& series = chart.series[index];
  const std::string color = SeriesColor(static_cast<int>(index));
  std::vector<LinePoint> sorted = series.points;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const LinePoint& a, const LinePoint& b) { return a.x < b.x; });
  std::string points;
  for (const LinePoint& p : sorted) {
    points += (points.empty() ? "" : " ") + Px(xs.Map(p.x) + nudge) + "," + Px(ys.Map(p.y));
  }
  std::string svg = "<polyline fill=\"none\" stroke=\"" + color +
                    "\" stroke-width=\"2\" points=\"" + points + "\"/>\n";
  for (const LinePoint& p : series.points) {
    const double cx = xs.Map(p.x) + nudge, cy = ys.Map(ys.Clamp(p.y));
    if (p.lo && p.hi) svg += Whisker(ys.Map(ys.Clamp(*p.lo)), ys.Map(ys.Clamp(*p.hi)), cx, true);
    const std::string label = series.name + " @ " + RoundTripNumber(p.x);
    svg += "<circle class=\"mark\" cx=\"" + Px(cx) + "\" cy=\"" + Px(cy) + "\" r=\"4\" fill=\"" +
           color + "\"" + Attr("data-label", label) + Attr("data-series", series.name) +
           Attr("data-x", RoundTripNumber(p.x)) + Attr("data-value", RoundTripNumber(p.y)) +
           IntervalAttrs(p.lo, p.hi) + "><title>" +
           EscapeXml(label + ": " + ValueText(p.y, p.lo, p.hi, chart.style)) +
           "</title></circle>\n";
  }
  return svg;
}

}  // namespace

std::string LineChartSvg(const LineChart& chart) {
  const double left = 70, right = kWidth - 20, top = 76, bottom = 316;
  const Scale xs = LineXScale(chart, left, right);
  const Scale ys = LineYScale(chart, bottom, top);
  std::vector<std::string> names;
  for (const LineSeries& series : chart.series) names.push_back(series.name);
  std::string svg = SvgOpen(chart.id, chart.title, kWidth, bottom + 52);
  svg += Legend(names, left, 46);
  svg += VerticalAxis(ys, left, right, chart.style);
  svg += XAxis(chart, xs, top, bottom);
  const double m = static_cast<double>(chart.series.size());
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    svg += SeriesSvg(chart, i, xs, ys, (static_cast<double>(i) - (m - 1) / 2) * 5);
  }
  if (chart.series.empty()) svg += NoData((left + right) / 2, (top + bottom) / 2);
  svg += Text((left + right) / 2, bottom + 40, chart.x_axis, "middle");
  svg += RotatedText(14, (top + bottom) / 2, chart.y_axis);
  return svg + "</svg>\n";
}

//---------------------------------------------------------------------------------------------
// Heat-map table

namespace {

double Cell(const HeatMap& map, std::size_t r, std::size_t c) {
  return r < map.cells.size() && c < map.cells[r].size() ? map.cells[r][c] : 0;
}

// white to dark blue by t in [0, 1]
std::string Shade(double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto mix = [t](int a, int b) { return static_cast<int>(std::lround(a + (b - a) * t)); };
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", mix(0xf7, 0x08), mix(0xfb, 0x30),
                mix(0xff, 0x6b));
  return text;
}

std::string HeatCell(const HeatMap& map, std::size_t r, std::size_t c, double x, double y,
                     double max) {
  const double w = 56, h = 30, v = Cell(map, r, c), t = max > 0 ? v / max : 0;
  const bool diagonal = map.rows[r] == map.columns[c];
  const std::string label = map.rows[r] + " | " + map.columns[c];
  std::string svg = "<rect class=\"mark\" x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" width=\"" +
                    Px(w) + "\" height=\"" + Px(h) + "\" fill=\"" + Shade(t) + "\" stroke=\"" +
                    (diagonal ? "#111" : "#ccc") + "\" stroke-width=\"" + (diagonal ? "2" : "1") +
                    "\"" + Attr("data-label", label) + Attr("data-row", map.rows[r]) +
                    Attr("data-column", map.columns[c]) + Attr("data-value", RoundTripNumber(v)) +
                    "><title>" + EscapeXml(label + ": " + RoundTripNumber(v)) + "</title></rect>\n";
  const NumberStyle style{v == std::floor(v) ? 0 : 2, false};
  return svg + Text(x + w / 2, y + h / 2 + 4, FormatNumber(v, style), "middle",
                    t > 0.55 ? " fill=\"#fff\"" : "");
}

}  // namespace

std::string HeatMapSvg(const HeatMap& map) {
  const double w = 56, h = 30, top = 44;
  const double col_drop = WidestText(map.columns) * 0.71 + 12;
  const double left = std::max(28 + WidestText(map.rows) + 12, col_drop - w / 2 + 8);
  const double grid_w = w * static_cast<double>(map.columns.size());
  const double grid_h = h * static_cast<double>(map.rows.size());
  const double width = std::max(left + grid_w + 30, 420.0), height = top + grid_h + col_drop + 40;
  double max = 0;
  for (std::size_t r = 0; r < map.rows.size(); ++r) {
    for (std::size_t c = 0; c < map.columns.size(); ++c) max = std::max(max, Cell(map, r, c));
  }
  std::string svg = SvgOpen(map.id, map.title, width, height);
  for (std::size_t r = 0; r < map.rows.size(); ++r) {
    const double y = top + h * static_cast<double>(r);
    svg += Text(left - 8, y + h / 2 + 4, map.rows[r], "end");
    for (std::size_t c = 0; c < map.columns.size(); ++c) {
      svg += HeatCell(map, r, c, left + w * static_cast<double>(c), y, max);
    }
  }
  for (std::size_t c = 0; c < map.columns.size(); ++c) {
    const double x = left + w * (static_cast<double>(c) + 0.5), y = top + grid_h + 12;
    svg +=
        Text(x, y, map.columns[c], "end", " transform=\"rotate(-45 " + Px(x) + " " + Px(y) + ")\"");
  }
  if (map.rows.empty() || map.columns.empty()) svg += NoData(width / 2, top + 20);
  svg += Text(left + grid_w / 2, height - 10, map.column_axis, "middle");
  svg += RotatedText(12, top + grid_h / 2, map.row_axis);
  return svg + "</svg>\n";
}

}  // namespace mend::campaign
