// Tests for recovery/test_policy.cc.
#include "recovery/test_policy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace mend::recovery {
namespace {

TestMatrix MakeMatrix(const std::vector<std::vector<int>>& entries) {
  TestMatrix m;
  const char* names[] = {"A", "B", "C", "D"};
  for (size_t o = 0; o < entries[0].size(); ++o) {
    m.outcomes.push_back(o < 4 ? names[o] : "O" + std::to_string(o));
  }
  for (size_t t = 0; t < entries.size(); ++t) m.tests.push_back("T" + std::to_string(t));
  m.entries = entries;
  m.costs.assign(entries.size(), 1.0);
  m.priors.assign(entries[0].size(), 1.0);
  return m;
}

// Indicator tests: T0 is A, T1 is B, T2 is C.
TestMatrix Indicators() {
  return MakeMatrix({{1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}});
}

TEST(TestPolicyTest, BinaryCodeTakesBothTests) {
  TestMatrix m = MakeMatrix({{1, 1, -1, -1}, {1, -1, 1, -1}});
  TestPolicy policy = OptimalTestPolicy(m);
  EXPECT_DOUBLE_EQ(policy.expected_cost, 2);
  EXPECT_EQ(FormatTestPolicy(m, policy),
            "T0?\n"
            "  true:  T1?\n"
            "    true:  A\n"
            "    false: B\n"
            "  false: T1?\n"
            "    true:  C\n"
            "    false: D\n");
}

TEST(TestPolicyTest, PriorsAskAboutTheLikelyOutcomeFirst) {
  TestMatrix m = Indicators();
  m.priors = {0.1, 0.2, 0.7};
  TestPolicy policy = OptimalTestPolicy(m);
  EXPECT_DOUBLE_EQ(policy.expected_cost, 1.3);
  EXPECT_EQ(FormatTestPolicy(m, policy),
            "T2?\n"
            "  true:  C\n"
            "  false: T0?\n"
            "    true:  A\n"
            "    false: B\n");
}

TEST(TestPolicyTest, CostsAvoidTheDearTest) {
  TestMatrix m = Indicators();
  m.costs = {10, 1, 1};
  TestPolicy policy = OptimalTestPolicy(m);
  EXPECT_DOUBLE_EQ(policy.expected_cost, 1 + 2.0 / 3);
  EXPECT_EQ(FormatTestPolicy(m, policy),
            "T1?\n"
            "  true:  B\n"
            "  false: T2?\n"
            "    true:  C\n"
            "    false: A\n");
}

TEST(TestPolicyTest, DontCareOutcomeFollowsBothBranches) {
  TestMatrix m = MakeMatrix({{1, -1, 0}, {1, 0, -1}, {0, 1, -1}});
  TestPolicy policy = OptimalTestPolicy(m);
  EXPECT_DOUBLE_EQ(policy.expected_cost, 2);
  EXPECT_EQ(FormatTestPolicy(m, policy),
            "T0?\n"
            "  true:  T1?\n"
            "    true:  A\n"
            "    false: C\n"
            "  false: T2?\n"
            "    true:  B\n"
            "    false: C\n");
}

TEST(TestPolicyTest, UnseparableOutcomesShareALeaf) {
  TestMatrix m = MakeMatrix({{1, 1, -1}});
  TestPolicy policy = OptimalTestPolicy(m);
  EXPECT_DOUBLE_EQ(policy.expected_cost, 1);
  ASSERT_EQ(policy.nodes.size(), 3u);
  EXPECT_EQ(policy.nodes[1].outcomes, (std::vector<int>{0, 1}));
  EXPECT_EQ(FormatTestPolicy(m, policy),
            "T0?\n"
            "  true:  {A, B} (no test tells these apart)\n"
            "  false: C\n");
}

TEST(TestPolicyTest, RefusesMoreThanSixteenOutcomes) {
  TestMatrix m = MakeMatrix({std::vector<int>(17, 1)});
  EXPECT_THROW(
      {
        try {
          OptimalTestPolicy(m);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "OptimalTestPolicy: 17 outcomes; 1 to 16 supported");
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace mend::recovery
