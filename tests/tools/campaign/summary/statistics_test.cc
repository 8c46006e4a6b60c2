// Tests for tools/campaign/summary/statistics.cc.
//
// Where the expected values come from:
//  - "published": the printed 4-decimal values of Newcombe (1998a), "Two-sided confidence
//    intervals for the single proportion", Stat Med 17:857 (81/263), and of Newcombe (1998b),
//    "Improved confidence intervals for the difference between binomial proportions based on
//    paired data", Stat Med 17:2635, Table II, method 10 (as also asserted by the tests of the
//    R package propint, ci.two.dep.props);
//  - "reference": full-precision values from an independent Python 3 script using only the
//    standard library: statistics.NormalDist().inv_cdf for quantiles (Wichura's AS241), the
//    textbook Wilson and Newcombe formulas, and exact McNemar p-values as ratios of integers,
//    2 * sum(comb(m, i) for i <= k) / 2**m, converted to float by Python's correctly rounded
//    integer division.
#include "tools/campaign/summary/statistics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace mend::campaign {
namespace {

using ::testing::HasSubstr;

// expects `f()` to throw std::invalid_argument whose message contains `text`
template <typename F>
void ExpectInvalidArgument(F f, const char* text) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one containing \"" << text << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(text));
  }
}

// relative closeness for values of any magnitude
void ExpectRelativelyNear(double actual, double expected, double relative) {
  EXPECT_NEAR(actual, expected, std::abs(expected) * relative) << "expected " << expected;
}

//---------------------------------------------------------------------------------------------
// NormalQuantile

TEST(NormalQuantileTest, MatchesReferenceQuantilesInBothTailsAndTheCentre) {
  // reference: statistics.NormalDist().inv_cdf
  ExpectRelativelyNear(NormalQuantile(0.975), 1.9599639845400536, 1e-15);
  ExpectRelativelyNear(NormalQuantile(0.995), 2.5758293035489, 1e-15);
  ExpectRelativelyNear(NormalQuantile(0.9), 1.2815515655446008, 1e-15);
  ExpectRelativelyNear(NormalQuantile(0.02425), -1.9729610513118845, 1e-15);  // region edge
  ExpectRelativelyNear(NormalQuantile(1e-10), -6.361340902404056, 1e-15);
  ExpectRelativelyNear(NormalQuantile(1 - 1e-12), 7.0344869100478356, 1e-12);
  EXPECT_EQ(NormalQuantile(0.5), 0.0);
}

TEST(NormalQuantileTest, IsAntisymmetricAndInfiniteAtTheEnds) {
  for (double p : {0.001, 0.01, 0.1, 0.3, 0.45}) {
    EXPECT_DOUBLE_EQ(NormalQuantile(p), -NormalQuantile(1 - p)) << p;
  }
  EXPECT_EQ(NormalQuantile(0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(NormalQuantile(1), std::numeric_limits<double>::infinity());
}

TEST(NormalQuantileTest, RejectsProbabilitiesOutsideTheUnitInterval) {
  ExpectInvalidArgument([] { NormalQuantile(1.5); }, "p must be in [0, 1]");
  ExpectInvalidArgument([] { NormalQuantile(std::nan("")); }, "p must be in [0, 1]");
}

//---------------------------------------------------------------------------------------------
// WilsonInterval

TEST(WilsonIntervalTest, MatchesNewcombesSingleProportionExample) {
  Interval ci = WilsonInterval(81, 263);
  // published: 0.2553 to 0.3662
  EXPECT_NEAR(ci.lo, 0.2553, 5e-5);
  EXPECT_NEAR(ci.hi, 0.3662, 5e-5);
  // reference
  EXPECT_NEAR(ci.lo, 0.2552885198782743, 1e-14);
  EXPECT_NEAR(ci.hi, 0.3662095769828001, 1e-14);
}

TEST(WilsonIntervalTest, UsesTheRequestedConfidence) {
  // reference, 99%
  Interval ci99 = WilsonInterval(81, 263, 0.99);
  EXPECT_NEAR(ci99.lo, 0.24013690268760773, 1e-14);
  EXPECT_NEAR(ci99.hi, 0.38528250231822986, 1e-14);
  // a lower confidence gives a narrower interval inside the 95% one
  Interval ci95 = WilsonInterval(81, 263, 0.95), ci80 = WilsonInterval(81, 263, 0.80);
  EXPECT_GT(ci80.lo, ci95.lo);
  EXPECT_LT(ci80.hi, ci95.hi);
}

TEST(WilsonIntervalTest, StaysInsideTheUnitIntervalAtNoneAndAllSuccesses) {
  // reference: 0/10 -> [0, 0.27753279986288915], 10/10 -> [0.7224672001371109, 1]
  Interval none = WilsonInterval(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.27753279986288915, 1e-14);
  Interval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.lo, 0.7224672001371109, 1e-14);
  EXPECT_EQ(all.hi, 1.0);
}

TEST(WilsonIntervalTest, IsTheWholeUnitIntervalWithoutTrials) {
  Interval ci = WilsonInterval(0, 0);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_EQ(ci.hi, 1.0);
}

TEST(WilsonIntervalTest, NarrowsAsTrialsGrowAtTheSameRate) {
  double previous_width = 1;
  for (int n : {10, 100, 1000, 100000}) {
    Interval ci = WilsonInterval(3 * n / 10, n);
    EXPECT_LT(ci.lo, 0.3);
    EXPECT_GT(ci.hi, 0.3);
    EXPECT_LT(ci.hi - ci.lo, previous_width) << n;
    previous_width = ci.hi - ci.lo;
  }
}

TEST(WilsonIntervalTest, RejectsImpossibleCountsAndConfidences) {
  ExpectInvalidArgument([] { WilsonInterval(5, 3); }, "successes (5) exceed trials (3)");
  ExpectInvalidArgument([] { WilsonInterval(-1, 3); }, "successes must be >= 0");
  ExpectInvalidArgument([] { WilsonInterval(0, -3); }, "trials must be >= 0");
  ExpectInvalidArgument([] { WilsonInterval(1, 3, 1.0); }, "confidence must be in (0, 1)");
  ExpectInvalidArgument([] { WilsonInterval(1, 3, 0.0); }, "confidence must be in (0, 1)");
}

//---------------------------------------------------------------------------------------------
// McNemarExactP

TEST(McNemarExactPTest, MatchesExactBinomialSumsForSmallCounts) {
  // 9 vs 2: 2 (C(11,0) + C(11,1) + C(11,2)) / 2^11 = 134 / 2048
  ExpectRelativelyNear(McNemarExactP(9, 2), 0.0654296875, 1e-14);
  // 12 vs 2: 2 (1 + 14 + 91) / 2^14
  ExpectRelativelyNear(McNemarExactP(12, 2), 0.012939453125, 1e-14);
  // 30 vs 0: 2 / 2^30, exactly
  EXPECT_EQ(McNemarExactP(30, 0), std::ldexp(1.0, -29));
}

TEST(McNemarExactPTest, IsSymmetricInTheTwoDiscordantCounts) {
  EXPECT_EQ(McNemarExactP(9, 2), McNemarExactP(2, 9));
  EXPECT_EQ(McNemarExactP(50400, 50000), McNemarExactP(50000, 50400));
}

TEST(McNemarExactPTest, IsOneWithoutEvidenceOfADifference) {
  EXPECT_EQ(McNemarExactP(0, 0), 1.0);  // no discordant pairs
  EXPECT_EQ(McNemarExactP(5, 5), 1.0);
  EXPECT_EQ(McNemarExactP(3, 4), 1.0);  // P(X <= 3) = 1/2 exactly for m = 7
  EXPECT_EQ(McNemarExactP(50000, 50000), 1.0);
}

TEST(McNemarExactPTest, IsAccurateForOneHundredThousandDiscordantPairs) {
  // reference: exact integer sums
  double p = McNemarExactP(50000, 50400);
  EXPECT_TRUE(std::isfinite(p));
  EXPECT_GT(p, 0.0);
  EXPECT_LT(p, 1.0);
  ExpectRelativelyNear(p, 0.20794602416762883, 1e-12);
  ExpectRelativelyNear(McNemarExactP(49000, 51000), 2.588716038346898e-10, 1e-12);
  ExpectRelativelyNear(McNemarExactP(45000, 55000), 8.600341645714696e-220, 1e-11);
}

TEST(McNemarExactPTest, KeepsRelativeAccuracyDeepInTheTail) {
  // reference: 2 (1 + 1001) / 2^1001 and 2 / 2^1000
  ExpectRelativelyNear(McNemarExactP(1, 1000), 9.351301457402253e-299, 1e-12);
  ExpectRelativelyNear(McNemarExactP(0, 1000), 1.8665272370064378e-301, 1e-15);
  EXPECT_EQ(McNemarExactP(0, 100000), 0.0);  // 2^-99999 underflows
}

TEST(McNemarExactPTest, RejectsNegativeCounts) {
  ExpectInvalidArgument([] { McNemarExactP(-1, 3); }, "a_only must be >= 0, got -1");
}

//---------------------------------------------------------------------------------------------
// ComparePaired

struct NewcombeCase {
  int both, a_only, b_only, neither;
  double published_lo, published_hi;  // Newcombe (1998b) Table II, method 10
  double reference_lo, reference_hi;
};

TEST(ComparePairedTest, ReproducesNewcombesMethodTenExamples) {
  const NewcombeCase cases[] = {
      {36, 12, 2, 0, 0.0569, 0.3404, 0.05692958400323883, 0.3404276029749405},
      {18, 12, 2, 18, 0.0562, 0.3290, 0.05617184398825323, 0.3289759688858015},
      {53, 0, 0, 1, -0.0729, 0.0729, -0.07293814547857687, 0.07293814547857687},
      {0, 30, 0, 0, 0.8395, 1.0, 0.839467819862384, 1.0},
  };
  for (const NewcombeCase& c : cases) {
    SCOPED_TRACE(::testing::Message()
                 << c.both << " " << c.a_only << " " << c.b_only << " " << c.neither);
    PairedComparison r = ComparePaired(c.both, c.a_only, c.b_only, c.neither);
    double n = c.both + c.a_only + c.b_only + c.neither;
    EXPECT_DOUBLE_EQ(r.difference, (c.a_only - c.b_only) / n);
    EXPECT_NEAR(r.difference_ci.lo, c.published_lo, 5e-5);
    EXPECT_NEAR(r.difference_ci.hi, c.published_hi, 5e-5);
    EXPECT_NEAR(r.difference_ci.lo, c.reference_lo, 1e-14);
    EXPECT_NEAR(r.difference_ci.hi, c.reference_hi, 1e-14);
  }
}

TEST(ComparePairedTest, ReportsTheTableAndTheExactMcNemarP) {
  PairedComparison r = ComparePaired(12, 9, 2, 21);
  EXPECT_EQ(r.both, 12);
  EXPECT_EQ(r.a_only, 9);
  EXPECT_EQ(r.b_only, 2);
  EXPECT_EQ(r.neither, 21);
  EXPECT_DOUBLE_EQ(r.difference, 7.0 / 44);
  ExpectRelativelyNear(r.mcnemar_p, 0.0654296875, 1e-14);  // 134 / 2048, as above
  // reference (Newcombe's formulas on this table): 0.011242503551198463 to 0.2953717806466093
  EXPECT_NEAR(r.difference_ci.lo, 0.011242503551198463, 1e-14);
  EXPECT_NEAR(r.difference_ci.hi, 0.2953717806466093, 1e-14);
}

TEST(ComparePairedTest, SwappingThePoliciesMirrorsTheResult) {
  PairedComparison ab = ComparePaired(36, 12, 2, 0);
  PairedComparison ba = ComparePaired(36, 2, 12, 0);
  EXPECT_DOUBLE_EQ(ba.difference, -ab.difference);
  EXPECT_NEAR(ba.difference_ci.lo, -ab.difference_ci.hi, 1e-15);
  EXPECT_NEAR(ba.difference_ci.hi, -ab.difference_ci.lo, 1e-15);
  EXPECT_EQ(ba.mcnemar_p, ab.mcnemar_p);
}

TEST(ComparePairedTest, AllSuccessesGiveNoDifferenceAndASymmetricInterval) {
  PairedComparison r = ComparePaired(30, 0, 0, 0);
  EXPECT_EQ(r.difference, 0.0);
  EXPECT_EQ(r.mcnemar_p, 1.0);
  // reference: phi = 0 (empty margins), +-0.11351339317396858 (the 30/30 Wilson width)
  EXPECT_NEAR(r.difference_ci.lo, -0.11351339317396858, 1e-14);
  EXPECT_NEAR(r.difference_ci.hi, 0.11351339317396858, 1e-14);
}

TEST(ComparePairedTest, NoTrialsGiveTheWholeRange) {
  PairedComparison r = ComparePaired(0, 0, 0, 0);
  EXPECT_EQ(r.difference, 0.0);
  EXPECT_EQ(r.difference_ci.lo, -1.0);
  EXPECT_EQ(r.difference_ci.hi, 1.0);
  EXPECT_EQ(r.mcnemar_p, 1.0);
}

TEST(ComparePairedTest, HandlesLargeCampaigns) {
  // reference: only discordant pairs (phi = -1), and two billion concordant ones around them
  PairedComparison r = ComparePaired(0, 50000, 50400, 0);
  EXPECT_DOUBLE_EQ(r.difference, -400.0 / 100400);
  EXPECT_NEAR(r.difference_ci.lo, -0.010169335380671607, 1e-13);
  EXPECT_NEAR(r.difference_ci.hi, 0.0022015127518122957, 1e-13);
  ExpectRelativelyNear(r.mcnemar_p, 0.20794602416762883, 1e-12);

  PairedComparison big = ComparePaired(1000000000, 50000, 50400, 1000000000);
  EXPECT_DOUBLE_EQ(big.difference, -400.0 / 2000100400);  // exact, not p1 - p2 rounded
  EXPECT_NEAR(big.difference_ci.lo, -5.104926118984464e-07, 1e-13);
  EXPECT_NEAR(big.difference_ci.hi, 1.1051269083095051e-07, 1e-13);
  EXPECT_EQ(big.mcnemar_p, r.mcnemar_p);  // only the discordant pairs count
}

TEST(ComparePairedTest, RejectsNegativeCountsAndBadConfidence) {
  ExpectInvalidArgument([] { ComparePaired(1, -2, 3, 4); }, "a_only must be >= 0, got -2");
  ExpectInvalidArgument([] { ComparePaired(1, 2, 3, -4); }, "neither must be >= 0, got -4");
  ExpectInvalidArgument([] { ComparePaired(1, 2, 3, 4, 1.5); }, "confidence must be in (0, 1)");
}

//---------------------------------------------------------------------------------------------
// ComparePairedOutcomes

TEST(ComparePairedOutcomesTest, BuildsTheTwoByTwoTableFromTrials) {
  //                         both  both  a     a     a     b     neither
  std::vector<bool> a = {true, true, true, true, true, false, false};
  std::vector<bool> b = {true, true, false, false, false, true, false};
  PairedComparison r = ComparePairedOutcomes(a, b, 0.9);
  EXPECT_EQ(r.both, 2);
  EXPECT_EQ(r.a_only, 3);
  EXPECT_EQ(r.b_only, 1);
  EXPECT_EQ(r.neither, 1);
  PairedComparison expected = ComparePaired(2, 3, 1, 1, 0.9);
  EXPECT_EQ(r.difference, expected.difference);
  EXPECT_EQ(r.difference_ci.lo, expected.difference_ci.lo);
  EXPECT_EQ(r.difference_ci.hi, expected.difference_ci.hi);
  EXPECT_EQ(r.mcnemar_p, expected.mcnemar_p);
}

TEST(ComparePairedOutcomesTest, RejectsOutcomesOfDifferentLengths) {
  ExpectInvalidArgument(
      [] {
        ComparePairedOutcomes({true, false, true}, {true, false});
      },
      "a has 3 outcomes but b has 2");
}

}  // namespace
}  // namespace mend::campaign
