// What every chart of tools/campaign/report/svg_chart.h is drawn with: pixel numbers, escaped
// attributes and text, lines, the `<svg>` opening with its title, value scales with ticks at
// 1, 2 or 5 times a power of ten, the two axes, whiskers, legends and the "no data" note.
// Internal to svg_chart.cc and svg_axes.cc; the report reaches the charts through svg_chart.h.
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_SVG_AXES_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_SVG_AXES_H_

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/report/svg_chart.h"

namespace mend::campaign {

//---------------------------------------------------------------------------------------------
// Sizes and colours

inline constexpr double kWidth = 760;  // of every chart but the heat map
inline constexpr const char* kAxisColor = "#444";
inline constexpr const char* kGridColor = "#e3e3e3";

//---------------------------------------------------------------------------------------------
// Text and marks

// `value` with one digit after the point, as every coordinate is written ("12.0").
std::string Px(double value);

// ` NAME="VALUE"` with the value escaped.
std::string Attr(const char* name, const std::string& value);

// The estimated width of `text` in a 12px sans-serif font, for layout.
double TextWidth(const std::string& text);

// The widest TextWidth of `texts` (0 when empty).
double WidestText(const std::vector<std::string>& texts);

// A `<text>`; `extra` holds further raw attributes (already escaped).
std::string Text(double x, double y, const std::string& text, const char* anchor = "start",
                 const std::string& extra = "");

// A `<line>` from (x1, y1) to (x2, y2).
std::string Line(double x1, double y1, double x2, double y2, const char* color, double width = 1);

// The `<svg>` opening, its tooltip title and the visible title.
std::string SvgOpen(const std::string& id, const std::string& title, double width, double height);

// `text` centred on (x, y), turned to read upwards (a vertical axis label).
std::string RotatedText(double x, double y, const std::string& text);

// "0.62 [0.55, 0.69]": the value, and its interval when both ends are known.
std::string ValueText(double value, const std::optional<double>& lo,
                      const std::optional<double>& hi, const NumberStyle& style);

// ` data-lo="LO" data-hi="HI"` when both ends are known, else "".
std::string IntervalAttrs(const std::optional<double>& lo, const std::optional<double>& hi);

// Whisker from a to b (pixels) across the line at `at`; vertical when `vertical`.
std::string Whisker(double a, double b, double at, bool vertical);

// A row of coloured swatches and names starting at (x, y).
std::string Legend(const std::vector<std::string>& names, double x, double y);

// "no data", greyed, centred on (x, y).
std::string NoData(double x, double y);

//---------------------------------------------------------------------------------------------
// Scales and axes

// A value axis: [lo, hi] onto pixels [p0, p1], with ticks at multiples of `step`.
struct Scale {
  double lo = 0, hi = 1, p0 = 0, p1 = 1, step = 0.2;
  double Map(double v) const { return p0 + (v - lo) / (hi - lo) * (p1 - p0); }
  double Clamp(double v) const { return std::clamp(v, lo, hi); }
};

// Ticks at 1, 2 or 5 times a power of ten, about five over [lo, hi]; the range widened to them
// when `widen`.
Scale NiceScale(double lo, double hi, double p0, double p1, bool widen = true);

// The multiples of s.step within [s.lo, s.hi] (an exact 0 for the one nearest zero).
std::vector<double> Ticks(const Scale& s);

// `value` with as many digits as `step` needs.
std::string TickLabel(double value, double step, const NumberStyle& style);

// Vertical grid lines and tick labels of a horizontal value axis at `y`.
std::string HorizontalAxis(const Scale& s, double top, double y, const NumberStyle& style);

// Horizontal grid lines and tick labels of a vertical value axis at `x`.
std::string VerticalAxis(const Scale& s, double x, double right, const NumberStyle& style);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_SVG_AXES_H_
