#include "core/kb/proposition.h"

namespace mend::core {
namespace {

bool IsVariable(const std::string& symbol) {
  return !symbol.empty() && symbol.front() == '?';
}

}  // namespace

std::string ToString(const Proposition& proposition) {
  std::string text = proposition.name;
  if (proposition.args.empty()) return text;
  text += "(";
  for (std::size_t i = 0; i < proposition.args.size(); ++i) {
    if (i > 0) text += ", ";
    text += proposition.args[i];
  }
  return text + ")";
}

Proposition Substitute(const Proposition& proposition, const Bindings& bindings) {
  Proposition result = proposition;
  for (std::string& arg : result.args) {
    const auto it = bindings.find(arg);
    if (it != bindings.end()) arg = it->second;
  }
  return result;
}

bool Matches(const Proposition& pattern, const Proposition& ground) {
  if (pattern.name != ground.name || pattern.args.size() != ground.args.size()) return false;
  for (std::size_t i = 0; i < pattern.args.size(); ++i) {
    if (IsVariable(pattern.args[i]) || IsVariable(ground.args[i])) continue;
    if (pattern.args[i] != ground.args[i]) return false;
  }
  return true;
}

}  // namespace mend::core
