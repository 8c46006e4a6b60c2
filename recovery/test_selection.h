// Minimum test collection (Appendix 2; Garey & Johnson SP6): which tests of a test matrix
// tell the outcomes apart, and the fewest (or cheapest) tests that do. Test t separates
// outcomes a and b when its entries on them are 1 and -1 (in either order).
#ifndef MEND_RECOVERY_TEST_SELECTION_H_
#define MEND_RECOVERY_TEST_SELECTION_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "recovery/test_matrix.h"

namespace mend::recovery {

//---------------------------------------------------------------------------------------------
// Sufficiency

// Whether test `test` separates outcomes `a` and `b`.
bool Separates(const TestMatrix& matrix, int test, int a, int b);

// Every pair (a < b) of outcomes that no test among `tests` separates, in order.
std::vector<std::pair<int, int>> UnseparatedPairs(const TestMatrix& matrix,
                                                  const std::vector<int>& tests);

// Every pair of outcomes that no test of the matrix separates, in order.
std::vector<std::pair<int, int>> UnseparatedPairs(const TestMatrix& matrix);

// The matrix is sufficient when every pair of outcomes is separated by some test.
bool IsSufficient(const TestMatrix& matrix);

// Whether `tests` separate every pair that the whole matrix separates (for a sufficient
// matrix: whether `tests` alone are sufficient).
bool SeparatesAsWellAsAll(const TestMatrix& matrix, const std::vector<int>& tests);

//---------------------------------------------------------------------------------------------
// Selection. The target is every pair the whole matrix separates; the objective is the total
// of `matrix.costs` (all 1 for the fewest tests: see WithObjective).

struct TestSelection {
  std::vector<int> tests;  // indices into matrix.tests, ascending
  double cost = 0;         // total cost of `tests`
  double lower_bound = 0;  // a proven lower bound on the optimal cost
  bool optimal = false;    // proven optimal (search completed, or cost == lower_bound)
  int64_t nodes = 0;       // branch-and-bound nodes visited (0 for greedy)
};

// The exact optimum by branch and bound over set cover of outcome pairs: branches on the
// uncovered pair with the fewest covering tests; bounds by the uncovered pairs times the
// cheapest cost per pair of a test still allowed; at the root also ceil(log2 q) times the
// cheapest cost, for q outcomes that are pairwise separable (Log2LowerBound). Starts from the
// greedy answer. Stops after `node_limit` nodes with the best found so far (then `optimal` may be
// false). `progress` (may be empty) is called every kProgressNodes nodes with the nodes visited
// and the cost of the best set so far.
inline constexpr int64_t kProgressNodes = int64_t{1} << 16;
using SearchProgress = std::function<void(int64_t nodes, double best_cost)>;
TestSelection MinimumTestSet(const TestMatrix& matrix, int64_t node_limit = 50'000'000,
                             const SearchProgress& progress = {});

// Greedy set cover: repeatedly the test with the most newly separated pairs per cost, then
// redundant tests removed. Guarantee: cost <= H(p) * optimum <= (1 + 2 ln n) * optimum, p
// the number of pairs (at most n(n-1)/2) and n the number of outcomes.
TestSelection GreedyTestSet(const TestMatrix& matrix);

// `tests` with tests removed, last first, while the rest still separate as well as all.
std::vector<int> RemoveRedundantTests(const TestMatrix& matrix, std::vector<int> tests);

// A lower bound on the number of tests: ceil(log2 q), for q outcomes (found greedily) that
// are pairwise separated by the matrix; k tests tell at most 2^k outcomes apart.
int Log2LowerBound(const TestMatrix& matrix);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_TEST_SELECTION_H_
