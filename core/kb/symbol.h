// The thesis's naming convention, shared by knowledge and plan files: upper case names constants
// (actions, conditions, objects), lower case names parameters, `?x` an existential variable.
#ifndef MEND_CORE_KB_SYMBOL_H_
#define MEND_CORE_KB_SYMBOL_H_

#include <string_view>

namespace mend::core {

enum class SymbolKind {
  kName,       // MOVE-HAND-TO-GRASP, ROCK1, SERVO-ERROR
  kParameter,  // rock, station
  kVariable,   // ?s, ?R (TRANSPORT's NOT-AT(?r, station))
  kInteger,    // 3, -1 (SEVERITY)
  kMixedCase,  // Rock: neither a parameter nor a constant
  kInvalid,    // anything else, e.g. "@" or "-"
};

// What kind of symbol `text` is (see SymbolKind).
SymbolKind ClassifySymbol(std::string_view text);

// True for the characters an identifier may hold after its first: letters, digits, - _ ! ?
bool IsIdentifierChar(char c);

}  // namespace mend::core

#endif  // MEND_CORE_KB_SYMBOL_H_
