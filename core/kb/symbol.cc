#include "core/kb/symbol.h"

#include <cctype>

namespace mend::core {
namespace {

bool IsUpper(char c) {
  return std::isupper(static_cast<unsigned char>(c)) != 0;
}
bool IsLower(char c) {
  return std::islower(static_cast<unsigned char>(c)) != 0;
}
bool IsDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

}  // namespace

bool IsIdentifierChar(char c) {
  return IsUpper(c) || IsLower(c) || IsDigit(c) || c == '-' || c == '_' || c == '!' || c == '?';
}

SymbolKind ClassifySymbol(std::string_view text) {
  if (text.empty()) return SymbolKind::kInvalid;
  std::string_view digits = text.front() == '-' ? text.substr(1) : text;
  bool all_digits = !digits.empty();
  for (char c : digits) all_digits = all_digits && IsDigit(c);
  if (all_digits) return SymbolKind::kInteger;
  const bool variable = text.front() == '?';
  std::string_view body = variable ? text.substr(1) : text;
  if (body.empty() || !(IsUpper(body.front()) || IsLower(body.front()) || IsDigit(body.front()))) {
    return SymbolKind::kInvalid;
  }
  bool upper = false;
  bool lower = false;
  for (char c : body) {
    if (!IsIdentifierChar(c) || c == '?') return SymbolKind::kInvalid;
    upper = upper || IsUpper(c);
    lower = lower || IsLower(c);
  }
  if (variable) return SymbolKind::kVariable;
  if (upper && lower) return SymbolKind::kMixedCase;
  if (lower) return SymbolKind::kParameter;
  if (!upper) return SymbolKind::kInvalid;  // digits and dashes only, e.g. "1-2"
  return SymbolKind::kName;
}

}  // namespace mend::core
