// A condition or piece of information about the world: a name applied to symbols, such as
// WITHIN-GRASP(rock), LOCATION(ROCK1) or NOT-AT(?r, station).
#ifndef MEND_CORE_KB_PROPOSITION_H_
#define MEND_CORE_KB_PROPOSITION_H_

#include <map>
#include <string>
#include <vector>

namespace mend::core {

// Parameter name -> the constant bound to it, e.g. rock -> ROCK1.
using Bindings = std::map<std::string, std::string>;

struct Proposition {
  std::string name;
  std::vector<std::string> args;

  friend bool operator==(const Proposition&, const Proposition&) = default;
};

// The thesis's spelling: "EMPTY-HAND", "WITHIN-GRASP(ROCK1)", "IN-CONTACT(ROCK1, STATION1)".
std::string ToString(const Proposition& proposition);

// `proposition` with every bound parameter replaced by its constant (others kept).
Proposition Substitute(const Proposition& proposition, const Bindings& bindings);

// True when `ground` is an instance of `pattern`: same name and arity, equal arguments, where a
// variable (?x) in either matches any argument.
bool Matches(const Proposition& pattern, const Proposition& ground);

}  // namespace mend::core

#endif  // MEND_CORE_KB_PROPOSITION_H_
