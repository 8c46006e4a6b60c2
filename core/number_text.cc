#include "core/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace mend::core {
namespace {

// A bound for messages: "0.5", "1e+300", "-inf" written as "..".
// The shortest of %.15g and %.17g that reads back as `value`: 0.005, not 0.0050000000000000001.
std::string BoundText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  if (std::strtod(buffer, nullptr) == value) return buffer;
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

template <typename T>
Converted<T> Problem(std::string problem) {
  Converted<T> converted;
  converted.problem = std::move(problem);
  return converted;
}

}  // namespace

Converted<std::int64_t> ToInteger(std::string_view text, std::int64_t lo, std::int64_t hi) {
  const std::string range = "is out of range " + std::to_string(lo) + ".." + std::to_string(hi);
  const std::string_view digits = !text.empty() && text.front() == '-' ? text.substr(1) : text;
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos) {
    return Problem<std::int64_t>("is not an integer");
  }
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) return Problem<std::int64_t>(range);
  if (error != std::errc() || end != text.data() + text.size()) {
    return Problem<std::int64_t>("is not an integer");
  }
  if (value < lo || value > hi) return Problem<std::int64_t>(range);
  Converted<std::int64_t> converted;
  converted.value = value;
  return converted;
}

Converted<double> ToNumber(std::string_view text, double lo, double hi, bool open_lo) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || end != text.data() + text.size() ||
      (error != std::errc() && error != std::errc::result_out_of_range)) {
    return Problem<double>("is not a number");
  }
  if (error == std::errc::result_out_of_range || !std::isfinite(value)) {
    return Problem<double>("is not a finite number");
  }
  const bool above_lo = open_lo ? value > lo : value >= lo;
  if (!above_lo || value > hi) {
    const double inf = std::numeric_limits<double>::infinity();
    if (hi == inf) {
      return Problem<double>(std::string("must be ") + (open_lo ? "> " : ">= ") + BoundText(lo));
    }
    return Problem<double>("must be in " + std::string(open_lo ? "(" : "[") + BoundText(lo) + ", " +
                           BoundText(hi) + "]");
  }
  Converted<double> converted;
  converted.value = value;
  return converted;
}

}  // namespace mend::core
