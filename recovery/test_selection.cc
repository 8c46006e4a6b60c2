#include "recovery/test_selection.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace mend::recovery {
namespace {

constexpr double kEpsilon = 1e-9;

// A set of outcome pairs, one bit per pair.
using PairSet = std::vector<uint64_t>;

int Count(const PairSet& set) {
  int count = 0;
  for (uint64_t word : set) count += std::popcount(word);
  return count;
}

int CountCommon(const PairSet& a, const PairSet& b) {
  int count = 0;
  for (size_t i = 0; i < a.size(); ++i) count += std::popcount(a[i] & b[i]);
  return count;
}

void Subtract(PairSet* set, const PairSet& other) {
  for (size_t i = 0; i < set->size(); ++i) (*set)[i] &= ~other[i];
}

// The set-cover instance: the pairs the whole matrix separates, and what each test covers.
struct Cover {
  int num_pairs = 0;
  std::vector<PairSet> covers;                  // per test
  std::vector<std::vector<int>> tests_of_pair;  // per pair, the tests that cover it
  PairSet all;                                  // every pair
};

Cover BuildCover(const TestMatrix& matrix) {
  Cover cover;
  std::vector<std::pair<int, int>> pairs;
  const int n = matrix.NumOutcomes();
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int t = 0; t < matrix.NumTests(); ++t) {
        if (Separates(matrix, t, a, b)) {
          pairs.push_back({a, b});
          break;
        }
      }
    }
  }
  cover.num_pairs = static_cast<int>(pairs.size());
  const size_t words = (pairs.size() + 63) / 64;
  cover.all.assign(words, 0);
  cover.covers.assign(matrix.NumTests(), PairSet(words, 0));
  cover.tests_of_pair.resize(pairs.size());
  for (size_t p = 0; p < pairs.size(); ++p) {
    cover.all[p / 64] |= uint64_t{1} << (p % 64);
    for (int t = 0; t < matrix.NumTests(); ++t) {
      if (Separates(matrix, t, pairs[p].first, pairs[p].second)) {
        cover.covers[t][p / 64] |= uint64_t{1} << (p % 64);
        cover.tests_of_pair[p].push_back(t);
      }
    }
  }
  return cover;
}

double TotalCost(const TestMatrix& matrix, const std::vector<int>& tests) {
  double cost = 0;
  for (int t : tests) cost += matrix.costs[t];
  return cost;
}

// Depth-first branch and bound; `allowed_` shrinks as branches are closed.
class BranchAndBound {
 public:
  BranchAndBound(const TestMatrix& matrix, const Cover& cover, int64_t node_limit,
                 const SearchProgress& progress)
      : matrix_(matrix),
        cover_(cover),
        node_limit_(node_limit),
        progress_(progress),
        allowed_(matrix.NumTests(), true) {}

  void Run(const TestSelection& incumbent, double root_bound) {
    best_ = incumbent.tests;
    best_cost_ = incumbent.cost;
    if (best_cost_ <= root_bound + kEpsilon) return;
    Search(cover_.all, 0);
  }

  const std::vector<int>& best() const { return best_; }
  double best_cost() const { return best_cost_; }
  int64_t nodes() const { return nodes_; }
  bool complete() const { return nodes_ <= node_limit_; }

 private:
  double LowerBound(const PairSet& uncovered, int uncovered_count) const;
  int PairToBranchOn(const PairSet& uncovered) const;
  void Search(const PairSet& uncovered, double cost);

  const TestMatrix& matrix_;
  const Cover& cover_;
  int64_t node_limit_;
  const SearchProgress& progress_;
  std::vector<bool> allowed_;
  std::vector<int> chosen_;
  std::vector<int> best_;
  double best_cost_ = 0;
  int64_t nodes_ = 0;
};

double BranchAndBound::LowerBound(const PairSet& uncovered, int uncovered_count) const {
  // every uncovered pair costs at least the cheapest cost per pair of an allowed test
  double best_ratio = std::numeric_limits<double>::infinity();
  for (int t = 0; t < matrix_.NumTests(); ++t) {
    if (!allowed_[t]) continue;
    int common = CountCommon(cover_.covers[t], uncovered);
    if (common > 0) best_ratio = std::min(best_ratio, matrix_.costs[t] / common);
  }
  return uncovered_count * best_ratio;
}

int BranchAndBound::PairToBranchOn(const PairSet& uncovered) const {
  int best_pair = -1;
  size_t fewest = std::numeric_limits<size_t>::max();
  for (int p = 0; p < cover_.num_pairs; ++p) {
    if (!((uncovered[p / 64] >> (p % 64)) & 1)) continue;
    size_t count = 0;
    for (int t : cover_.tests_of_pair[p]) count += allowed_[t];
    if (count < fewest) {
      fewest = count;
      best_pair = p;
      if (count <= 1) break;
    }
  }
  return best_pair;
}

void BranchAndBound::Search(const PairSet& uncovered, double cost) {
  if (++nodes_ > node_limit_) return;
  if (progress_ && nodes_ % kProgressNodes == 0) progress_(nodes_, best_cost_);
  int uncovered_count = Count(uncovered);
  if (uncovered_count == 0) {
    if (cost < best_cost_ - kEpsilon) {
      best_cost_ = cost;
      best_ = chosen_;
    }
    return;
  }
  if (cost + LowerBound(uncovered, uncovered_count) >= best_cost_ - kEpsilon) return;
  int pair = PairToBranchOn(uncovered);
  // the tests that can cover the pair, best coverage per cost first
  std::vector<int> candidates;
  for (int t : cover_.tests_of_pair[pair]) {
    if (allowed_[t]) candidates.push_back(t);
  }
  std::vector<double> score(matrix_.NumTests(), 0);
  for (int t : candidates) score[t] = CountCommon(cover_.covers[t], uncovered) / matrix_.costs[t];
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](int a, int b) { return score[a] > score[b]; });
  for (int t : candidates) {
    PairSet rest = uncovered;
    Subtract(&rest, cover_.covers[t]);
    chosen_.push_back(t);
    allowed_[t] = false;
    Search(rest, cost + matrix_.costs[t]);
    chosen_.pop_back();
    // later branches exclude t: the answers that hold t were all seen in this branch
  }
  for (int t : candidates) allowed_[t] = true;
}

}  // namespace

bool Separates(const TestMatrix& matrix, int test, int a, int b) {
  return matrix.entries[test][a] * matrix.entries[test][b] == -1;
}

std::vector<std::pair<int, int>> UnseparatedPairs(const TestMatrix& matrix,
                                                  const std::vector<int>& tests) {
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < matrix.NumOutcomes(); ++a) {
    for (int b = a + 1; b < matrix.NumOutcomes(); ++b) {
      bool separated = std::any_of(tests.begin(), tests.end(),
                                   [&](int t) { return Separates(matrix, t, a, b); });
      if (!separated) pairs.push_back({a, b});
    }
  }
  return pairs;
}

std::vector<std::pair<int, int>> UnseparatedPairs(const TestMatrix& matrix) {
  std::vector<int> all(matrix.NumTests());
  for (int t = 0; t < matrix.NumTests(); ++t) all[t] = t;
  return UnseparatedPairs(matrix, all);
}

bool IsSufficient(const TestMatrix& matrix) {
  return UnseparatedPairs(matrix).empty();
}

bool SeparatesAsWellAsAll(const TestMatrix& matrix, const std::vector<int>& tests) {
  return UnseparatedPairs(matrix, tests) == UnseparatedPairs(matrix);
}

std::vector<int> RemoveRedundantTests(const TestMatrix& matrix, std::vector<int> tests) {
  const auto target = UnseparatedPairs(matrix);
  for (int i = static_cast<int>(tests.size()) - 1; i >= 0; --i) {
    std::vector<int> rest = tests;
    rest.erase(rest.begin() + i);
    if (UnseparatedPairs(matrix, rest) == target) tests = std::move(rest);
  }
  return tests;
}

int Log2LowerBound(const TestMatrix& matrix) {
  // greedily grow a set of pairwise separable outcomes
  std::vector<int> group;
  for (int o = 0; o < matrix.NumOutcomes(); ++o) {
    bool separable = std::all_of(group.begin(), group.end(), [&](int g) {
      for (int t = 0; t < matrix.NumTests(); ++t) {
        if (Separates(matrix, t, g, o)) return true;
      }
      return false;
    });
    if (separable) group.push_back(o);
  }
  int bound = 0;
  while ((size_t{1} << bound) < group.size()) ++bound;
  return bound;
}

TestSelection GreedyTestSet(const TestMatrix& matrix) {
  Cover cover = BuildCover(matrix);
  PairSet uncovered = cover.all;
  std::vector<int> tests;
  while (Count(uncovered) > 0) {
    int best = -1;
    double best_score = 0;
    for (int t = 0; t < matrix.NumTests(); ++t) {
      double score = CountCommon(cover.covers[t], uncovered) / matrix.costs[t];
      if (score > best_score + kEpsilon) {
        best = t;
        best_score = score;
      }
    }
    tests.push_back(best);
    Subtract(&uncovered, cover.covers[best]);
  }
  std::sort(tests.begin(), tests.end());
  TestSelection selection;
  selection.tests = RemoveRedundantTests(matrix, tests);
  selection.cost = TotalCost(matrix, selection.tests);
  double cheapest = *std::min_element(matrix.costs.begin(), matrix.costs.end());
  selection.lower_bound = Log2LowerBound(matrix) * cheapest;
  selection.optimal = selection.cost <= selection.lower_bound + kEpsilon;
  return selection;
}

TestSelection MinimumTestSet(const TestMatrix& matrix, int64_t node_limit,
                             const SearchProgress& progress) {
  TestSelection greedy = GreedyTestSet(matrix);
  Cover cover = BuildCover(matrix);
  BranchAndBound search(matrix, cover, node_limit, progress);
  search.Run(greedy, greedy.lower_bound);
  TestSelection selection;
  selection.tests = search.best();
  std::sort(selection.tests.begin(), selection.tests.end());
  selection.cost = TotalCost(matrix, selection.tests);
  selection.nodes = search.nodes();
  selection.optimal = search.complete();
  selection.lower_bound = selection.optimal ? selection.cost : greedy.lower_bound;
  return selection;
}

}  // namespace mend::recovery
