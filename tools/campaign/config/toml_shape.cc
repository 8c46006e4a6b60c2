#include "tools/campaign/config/toml_shape.h"

#include <cctype>

namespace mend::campaign {
namespace {

bool IsDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// Where a token ends: the characters that separate keys and values.
bool IsSeparator(char c) {
  return c == ',' || c == '=' || c == '[' || c == ']' || c == '{' || c == '}' || c == ' ' ||
         c == '\t';
}

// A scanner over the text that skips strings (all four kinds) and comments.
class ShapeScanner {
 public:
  explicit ShapeScanner(std::string_view text) : text_(text) {}

  std::optional<TomlShapeError> Scan() {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\n') {
        NewLine();
      } else if (c == '#') {
        while (i_ < text_.size() && text_[i_] != '\n') ++i_;
        continue;
      } else if (c == '"' || c == '\'') {
        SkipString(c);
        token_dots_ = 0;
        continue;
      } else if (c == '[' && at_line_start_) {
        if (++tables_ > kMaxTomlTables) {
          return TomlShapeError{line_, "more than " + std::to_string(kMaxTomlTables) +
                                           " tables ([...] headers) in one config"};
        }
      } else if (c == '.') {
        // the one dot of a number (0.25, 1e-3.. no) is not a key level; any other dot is
        const bool in_number = i_ > 0 && IsDigit(text_[i_ - 1]) && i_ + 1 < text_.size() &&
                               IsDigit(text_[i_ + 1]) && token_dots_ == 0;
        ++token_dots_;
        if (!in_number && ++line_depth_ > kMaxTomlKeyDepth) {
          return TomlShapeError{line_, "keys nest more than " + std::to_string(kMaxTomlKeyDepth) +
                                           " levels deep on this line"};
        }
      } else if (IsSeparator(c)) {
        token_dots_ = 0;
      }
      if (c != ' ' && c != '\t' && c != '\n') at_line_start_ = false;
      ++i_;
    }
    return std::nullopt;
  }

 private:
  void NewLine() {
    ++line_;
    line_depth_ = 0;
    token_dots_ = 0;
    at_line_start_ = true;
  }

  // Skips the string opening at i_ (basic or literal, one line or three quotes), counting lines.
  void SkipString(char quote) {
    const bool multi = text_.substr(i_, 3) == std::string(3, quote);
    i_ += multi ? 3 : 1;
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == '\\' && quote == '"') {
        i_ += 2;
        continue;
      }
      if (c == '\n') {
        if (!multi) return;  // an unterminated string: toml++ reports it
        NewLine();
        at_line_start_ = false;
      }
      if (c == quote && (!multi || text_.substr(i_, 3) == std::string(3, quote))) {
        i_ += multi ? 3 : 1;
        at_line_start_ = false;
        return;
      }
      ++i_;
    }
  }

  std::string_view text_;
  std::size_t i_ = 0;
  int line_ = 1;
  int line_depth_ = 0;  // key levels opened on this line
  int token_dots_ = 0;  // dots in the current token (a number has at most one)
  int tables_ = 0;
  bool at_line_start_ = true;
};

}  // namespace

std::optional<TomlShapeError> CheckTomlShape(std::string_view text) {
  return ShapeScanner(text).Scan();
}

}  // namespace mend::campaign
