// Tests for recovery/test_selection.cc.
#include "recovery/test_selection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

namespace mend::recovery {
namespace {

using Pair = std::pair<int, int>;

TestMatrix MakeMatrix(const std::vector<std::vector<int>>& entries) {
  TestMatrix m;
  for (size_t o = 0; o < entries[0].size(); ++o) m.outcomes.push_back("O" + std::to_string(o));
  for (size_t t = 0; t < entries.size(); ++t) m.tests.push_back("T" + std::to_string(t));
  m.entries = entries;
  m.costs.assign(entries.size(), 1.0);
  m.priors.assign(entries[0].size(), 1.0);
  return m;
}

TestMatrix RandomMatrix(std::mt19937* rng, int n, int m) {
  std::uniform_int_distribution<int> entry(-1, 1);
  std::vector<std::vector<int>> entries(m, std::vector<int>(n));
  for (auto& row : entries) {
    for (int& e : row) e = entry(*rng);
  }
  return MakeMatrix(entries);
}

// The least cost over all 2^m subsets that separate every separable pair (n <= 11).
double BruteForceMinimumCost(const TestMatrix& m) {
  const int n = m.NumOutcomes(), tests = m.NumTests();
  std::vector<uint64_t> cover(tests, 0);
  for (int t = 0; t < tests; ++t) {
    int bit = 0;
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b, ++bit) {
        if (m.entries[t][a] * m.entries[t][b] == -1) cover[t] |= uint64_t{1} << bit;
      }
    }
  }
  std::vector<uint64_t> covered(size_t{1} << tests, 0);
  std::vector<double> cost(size_t{1} << tests, 0);
  double best = 1e300;
  for (size_t mask = 1; mask < covered.size(); ++mask) {
    int low = __builtin_ctzll(mask);
    covered[mask] = covered[mask & (mask - 1)] | cover[low];
    cost[mask] = cost[mask & (mask - 1)] + m.costs[low];
  }
  const uint64_t target = covered.back();
  for (size_t mask = 0; mask < covered.size(); ++mask) {
    if (covered[mask] == target) best = std::min(best, cost[mask]);
  }
  return best;
}

// Every answer separates what the matrix separates, and no test of it can be dropped.
void ExpectIrredundant(const TestMatrix& m, const std::vector<int>& tests) {
  EXPECT_TRUE(SeparatesAsWellAsAll(m, tests));
  for (size_t i = 0; i < tests.size(); ++i) {
    std::vector<int> rest = tests;
    rest.erase(rest.begin() + i);
    EXPECT_FALSE(SeparatesAsWellAsAll(m, rest)) << "test " << tests[i] << " is removable";
  }
}

TEST(TestSelectionTest, SeparatesNeedsOneAndMinusOne) {
  TestMatrix m = MakeMatrix({{1, -1, 0}});
  EXPECT_TRUE(Separates(m, 0, 0, 1));
  EXPECT_TRUE(Separates(m, 0, 1, 0));
  EXPECT_FALSE(Separates(m, 0, 0, 2));
  EXPECT_FALSE(Separates(m, 0, 1, 2));
  EXPECT_EQ(UnseparatedPairs(m), (std::vector<Pair>{{0, 2}, {1, 2}}));
  EXPECT_FALSE(IsSufficient(m));
}

TEST(TestSelectionTest, ExactEqualsBruteForceOn300RandomMatrices) {
  std::mt19937 rng(20240607);
  std::uniform_int_distribution<int> outcomes(2, 11), tests(1, 14), cost(1, 5);
  for (int trial = 0; trial < 300; ++trial) {
    TestMatrix m = RandomMatrix(&rng, outcomes(rng), tests(rng));
    TestSelection fewest = MinimumTestSet(m);
    ASSERT_TRUE(fewest.optimal) << "trial " << trial;
    EXPECT_EQ(fewest.cost, BruteForceMinimumCost(m)) << "trial " << trial;
    EXPECT_EQ(fewest.tests.size(), fewest.cost);
    ExpectIrredundant(m, fewest.tests);
    TestSelection greedy = GreedyTestSet(m);
    EXPECT_GE(greedy.cost, fewest.cost);
    ExpectIrredundant(m, greedy.tests);
    // with costs
    for (double& c : m.costs) c = cost(rng);
    TestSelection cheapest = MinimumTestSet(m);
    ASSERT_TRUE(cheapest.optimal);
    EXPECT_EQ(cheapest.cost, BruteForceMinimumCost(m)) << "trial " << trial;
    ExpectIrredundant(m, cheapest.tests);
    EXPECT_GE(GreedyTestSet(m).cost, cheapest.cost);
  }
}

TEST(TestSelectionTest, PlantedBinaryCodeOfKTestsIsFoundAmongNoise) {
  std::mt19937 rng(7);
  for (int k = 1; k <= 5; ++k) {
    const int n = 1 << k;
    // k planted tests: bit j of the outcome index; then 12 random noise tests
    std::vector<std::vector<int>> entries;
    for (int j = 0; j < k; ++j) {
      std::vector<int> row(n);
      for (int o = 0; o < n; ++o) row[o] = (o >> j) & 1 ? 1 : -1;
      entries.push_back(row);
    }
    TestMatrix noise = RandomMatrix(&rng, n, 12);
    entries.insert(entries.begin(), noise.entries.begin(), noise.entries.end());
    TestMatrix m = MakeMatrix(entries);
    ASSERT_TRUE(IsSufficient(m));
    EXPECT_EQ(Log2LowerBound(m), k);
    TestSelection selection = MinimumTestSet(m);
    EXPECT_TRUE(selection.optimal);
    EXPECT_EQ(selection.tests.size(), static_cast<size_t>(k)) << "k = " << k;
    ExpectIrredundant(m, selection.tests);
    EXPECT_GE(GreedyTestSet(m).tests.size(), static_cast<size_t>(k));
  }
}

TEST(TestSelectionTest, CostsChangeWhichTestsAreBest) {
  // three indicator tests T0..T2 (any two suffice) and T3 = O0 against O1 only
  TestMatrix m = MakeMatrix({{1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 0}});
  TestSelection fewest = MinimumTestSet(m);
  EXPECT_EQ(fewest.tests, (std::vector<int>{0, 1}));
  m.costs = {5, 5, 1, 1};
  TestSelection cheapest = MinimumTestSet(m);
  EXPECT_EQ(cheapest.tests, (std::vector<int>{2, 3}));
  EXPECT_EQ(cheapest.cost, 2);
}

TEST(TestSelectionTest, NodeLimitLeavesTheAnswerUnproven) {
  std::mt19937 rng(3);
  TestMatrix m = RandomMatrix(&rng, 12, 20);
  TestSelection limited = MinimumTestSet(m, 1);
  TestSelection full = MinimumTestSet(m);
  EXPECT_TRUE(full.optimal);
  // the greedy start is already optimal here, but one node is too few to prove it
  EXPECT_FALSE(limited.optimal);
  EXPECT_EQ(limited.nodes, 2);
  EXPECT_EQ(limited.cost, 9);
  EXPECT_EQ(limited.lower_bound, 4);  // ceil(log2 12)
  EXPECT_EQ(full.cost, 9);
  EXPECT_EQ(full.nodes, 16);
  EXPECT_TRUE(SeparatesAsWellAsAll(m, limited.tests));
}

TEST(TestSelectionTest, ShippedMoveHandToGraspMatrixIsNotSufficient) {
  std::ifstream in(std::string(MEND_TEST_DATA_DIR) + "/core/knowledge/outcomes/mhtg_tests.csv");
  std::stringstream text;
  text << in.rdbuf();
  TestMatrixLoad load = ParseTestMatrix(text.str(), "mhtg_tests.csv");
  ASSERT_TRUE(load.matrix.has_value()) << load.error;
  const TestMatrix& m = *load.matrix;
  ASSERT_EQ(m.NumOutcomes(), 6);
  ASSERT_EQ(m.NumTests(), 5);
  // feedback cannot tell the three touches apart, nor OUTSIDE-GRASP from PALM-TOUCH and
  // IN-GRASP (Fig 5.4 as physics corrected it): what the actions of Fig 5.6 are for
  EXPECT_FALSE(IsSufficient(m));
  EXPECT_EQ(UnseparatedPairs(m), (std::vector<Pair>{{0, 1}, {0, 2}, {1, 2}, {3, 5}, {4, 5}}));
  TestSelection selection = MinimumTestSet(m);
  EXPECT_TRUE(selection.optimal);
  ASSERT_EQ(selection.tests, (std::vector<int>{0, 1}));
  EXPECT_EQ(m.tests[0], "HAND-ON-OBJECT");
  EXPECT_EQ(m.tests[1], "PALM-ON-OBJECT");
  EXPECT_EQ(GreedyTestSet(m).tests, (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace mend::recovery
