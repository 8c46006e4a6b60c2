#include "tools/campaign/report/svg_axes.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace mend::campaign {
namespace {

constexpr double kCharWidth = 6.6;  // of a 12px sans-serif glyph, for layout estimates

}  // namespace

//---------------------------------------------------------------------------------------------
// Text and numbers (declared in svg_chart.h)

std::string EscapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string RoundTripNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 64> text{};
  auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

std::string FormatNumber(double value, const NumberStyle& style) {
  if (!std::isfinite(value)) return RoundTripNumber(value);
  char text[64];
  const double shown = style.percent ? value * 100 : value;
  std::snprintf(text, sizeof text, "%.*f", std::max(0, style.digits), shown);
  std::string out = text;
  if (out[0] == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
  return style.percent ? out + "%" : out;
}

std::string SeriesColor(int index) {
  // Okabe-Ito, without the yellow that disappears on white
  static constexpr std::array<const char*, 7> kColors = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                                         "#CC79A7", "#56B4E9", "#000000"};
  const int n = static_cast<int>(kColors.size());
  return kColors[((index % n) + n) % n];
}

//---------------------------------------------------------------------------------------------
// Text and marks

std::string Px(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

std::string Attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + EscapeXml(value) + "\"";
}

double TextWidth(const std::string& text) {
  return kCharWidth * static_cast<double>(text.size());
}

double WidestText(const std::vector<std::string>& texts) {
  double widest = 0;
  for (const std::string& text : texts) widest = std::max(widest, TextWidth(text));
  return widest;
}

std::string Text(double x, double y, const std::string& text, const char* anchor,
                 const std::string& extra) {
  return "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" text-anchor=\"" + anchor + "\"" + extra +
         ">" + EscapeXml(text) + "</text>\n";
}

std::string Line(double x1, double y1, double x2, double y2, const char* color, double width) {
  return "<line x1=\"" + Px(x1) + "\" y1=\"" + Px(y1) + "\" x2=\"" + Px(x2) + "\" y2=\"" + Px(y2) +
         "\" stroke=\"" + color + "\" stroke-width=\"" + Px(width) + "\"/>\n";
}

std::string SvgOpen(const std::string& id, const std::string& title, double width, double height) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\"" + Attr("data-chart", id) +
         " width=\"" + Px(width) + "\" height=\"" + Px(height) + "\" viewBox=\"0 0 " + Px(width) +
         " " + Px(height) + "\" role=\"img\"" + Attr("aria-label", title) +
         " font-family=\"sans-serif\" font-size=\"12\">\n<title>" + EscapeXml(title) +
         "</title>\n" +
         Text(width / 2, 20, title, "middle", " font-size=\"15\" font-weight=\"bold\"");
}

std::string RotatedText(double x, double y, const std::string& text) {
  return Text(x, y, text, "middle", " transform=\"rotate(-90 " + Px(x) + " " + Px(y) + ")\"");
}

std::string ValueText(double value, const std::optional<double>& lo,
                      const std::optional<double>& hi, const NumberStyle& style) {
  std::string text = FormatNumber(value, style);
  if (lo && hi) text += " [" + FormatNumber(*lo, style) + ", " + FormatNumber(*hi, style) + "]";
  return text;
}

std::string IntervalAttrs(const std::optional<double>& lo, const std::optional<double>& hi) {
  if (!lo || !hi) return "";
  return Attr("data-lo", RoundTripNumber(*lo)) + Attr("data-hi", RoundTripNumber(*hi));
}

std::string Whisker(double a, double b, double at, bool vertical) {
  const double cap = 4;
  if (vertical) {
    return Line(at, a, at, b, "#222") + Line(at - cap, a, at + cap, a, "#222") +
           Line(at - cap, b, at + cap, b, "#222");
  }
  return Line(a, at, b, at, "#222") + Line(a, at - cap, a, at + cap, "#222") +
         Line(b, at - cap, b, at + cap, "#222");
}

std::string Legend(const std::vector<std::string>& names, double x, double y) {
  std::string svg;
  for (std::size_t i = 0; i < names.size(); ++i) {
    svg += "<rect x=\"" + Px(x) + "\" y=\"" + Px(y - 10) + "\" width=\"12\" height=\"12\" fill=\"" +
           SeriesColor(static_cast<int>(i)) + "\"/>\n";
    svg += Text(x + 16, y, names[i]);
    x += 16 + TextWidth(names[i]) + 18;
  }
  return svg;
}

std::string NoData(double x, double y) {
  return Text(x, y, "no data", "middle", " fill=\"#888\" font-style=\"italic\"");
}

//---------------------------------------------------------------------------------------------
// Scales and axes

Scale NiceScale(double lo, double hi, double p0, double p1, bool widen) {
  if (!(hi > lo)) hi = lo + 1;
  const double raw = (hi - lo) / 5;
  const double power = std::pow(10, std::floor(std::log10(raw)));
  double step = power * 10;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw * 0.999) {
      step = m * power;
      break;
    }
  }
  if (widen) {
    lo = std::floor(lo / step + 1e-9) * step;
    hi = std::ceil(hi / step - 1e-9) * step;
  }
  return {lo, hi, p0, p1, step};
}

std::vector<double> Ticks(const Scale& s) {
  std::vector<double> ticks;
  const double first = std::ceil(s.lo / s.step - 1e-9);
  for (double k = first; k * s.step <= s.hi + s.step * 1e-9; k += 1) {
    ticks.push_back(std::abs(k * s.step) < s.step * 1e-9 ? 0.0 : k * s.step);
  }
  return ticks;
}

std::string TickLabel(double value, double step, const NumberStyle& style) {
  const double shown = style.percent ? step * 100 : step;
  const int digits = std::max(0, static_cast<int>(-std::floor(std::log10(shown) + 1e-9)));
  return FormatNumber(value, {digits, style.percent});
}

std::string HorizontalAxis(const Scale& s, double top, double y, const NumberStyle& style) {
  std::string svg;
  for (double tick : Ticks(s)) {
    const double x = s.Map(tick);
    svg += Line(x, top, x, y, tick == 0 ? kAxisColor : kGridColor);
    svg += Text(x, y + 14, TickLabel(tick, s.step, style), "middle");
  }
  return svg + Line(s.p0, y, s.p1, y, kAxisColor);
}

std::string VerticalAxis(const Scale& s, double x, double right, const NumberStyle& style) {
  std::string svg;
  for (double tick : Ticks(s)) {
    const double y = s.Map(tick);
    svg += Line(x, y, right, y, tick == 0 ? kAxisColor : kGridColor);
    svg += Text(x - 6, y + 4, TickLabel(tick, s.step, style), "end");
  }
  return svg + Line(x, s.p0, x, s.p1, kAxisColor);
}

}  // namespace mend::campaign
