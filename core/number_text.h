// The one way MEND turns text from an input file into a number: whole text, checked range, no
// NaN or infinity, never an exception (std::stoi and friends are not used on input).
#ifndef MEND_CORE_NUMBER_TEXT_H_
#define MEND_CORE_NUMBER_TEXT_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mend::core {

// A number read from text, or what is wrong with the text ("is not an integer", "is out of
// range -5..5"), to follow the quoted text in a message.
template <typename T>
struct Converted {
  std::optional<T> value;
  std::string problem;  // empty when `value` is set

  bool ok() const { return value.has_value(); }
};

// The integer `text` spells (digits after an optional '-'; nothing else) within [lo, hi].
Converted<std::int64_t> ToInteger(std::string_view text, std::int64_t lo, std::int64_t hi);

// The finite number `text` spells ("2", "-0.5", "1e-3"; not "nan", "inf" or " 1") within
// [lo, hi], or (lo, hi] when `open_lo`.
Converted<double> ToNumber(std::string_view text, double lo, double hi, bool open_lo = false);

}  // namespace mend::core

#endif  // MEND_CORE_NUMBER_TEXT_H_
