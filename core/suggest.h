// "Did you mean" hints for near-miss names (edit distance), as BehaviorTree.CPP's VerifyXML gives.
#ifndef MEND_CORE_SUGGEST_H_
#define MEND_CORE_SUGGEST_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mend::core {

// Edit distance between `a` and `b`: insertions, deletions, substitutions and swaps of two
// adjacent characters cost 1 each (optimal string alignment).
std::size_t EditDistance(std::string_view a, std::string_view b);

// The candidate nearest to `name` when it is near enough to be a typo (distance at most a
// third of the name's length, and at least 1); ties go to the first candidate.
std::optional<std::string> NearestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

// "; did you mean 'X'?" for the nearest candidate, or "" when none is near.
std::string DidYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace mend::core

#endif  // MEND_CORE_SUGGEST_H_
