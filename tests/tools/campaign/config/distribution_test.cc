// Tests for tools/campaign/config/distribution.cc.
#include "tools/campaign/config/distribution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mend::campaign {
namespace {

constexpr int kDraws = 200'000;

struct Moments {
  double mean = 0, sd = 0, lowest = HUGE_VAL, highest = -HUGE_VAL;
};

Moments Sample(const Distribution& d, uint64_t seed, int n = kDraws) {
  std::mt19937_64 rng(seed);
  double sum = 0, sum2 = 0;
  Moments m;
  for (int i = 0; i < n; ++i) {
    const double v = d.Draw(rng);
    sum += v;
    sum2 += v * v;
    m.lowest = std::min(m.lowest, v);
    m.highest = std::max(m.highest, v);
  }
  m.mean = sum / n;
  m.sd = std::sqrt(std::max(0.0, sum2 / n - m.mean * m.mean));
  return m;
}

Distribution Mixture(std::vector<double> weights, std::vector<Distribution> components) {
  Distribution d;
  d.kind = Distribution::Kind::kMixture;
  d.weights = std::move(weights);
  d.components = std::move(components);
  return d;
}

Distribution Clipped(double mean, double sigma, double lo, double hi) {
  Distribution d = Distribution::Normal(mean, sigma);
  d.lo = lo;
  d.hi = hi;
  return d;
}

TEST(DistributionTest, FixedAlwaysDrawsItsValue) {
  std::mt19937_64 rng(3);
  const Distribution d = Distribution::Fixed(0.3);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(d.Draw(rng), 0.3);
}

TEST(DistributionTest, UniformHasTheMeanAndSpreadOfItsInterval) {
  const Distribution d = Distribution::Uniform(0.018, 0.04);
  const Moments m = Sample(d, 1);
  EXPECT_NEAR(m.mean, 0.029, 0.0002);
  EXPECT_NEAR(m.sd, 0.022 / std::sqrt(12.0), 0.0002);
  EXPECT_GE(m.lowest, 0.018);
  EXPECT_LT(m.highest, 0.04);
}

TEST(DistributionTest, UniformIsTheTop53BitsOfTheSecondRawOutput) {
  std::mt19937_64 rng(42), reference(42);
  reference();  // the component draw
  const double expected = static_cast<double>(reference() >> 11) * 0x1.0p-53;
  EXPECT_EQ(Distribution::Uniform(0, 1).Draw(rng), expected);
}

TEST(DistributionTest, DrawsAreTheSameOnEveryMachine) {
  // golden values: mt19937_64 is fixed by the standard and the uniform is exact; the normal also
  // rests on the C library's log and cos, so a failure here on another platform means its
  // normal draws differ in the last bits
  std::mt19937_64 rng(1);
  EXPECT_EQ(Distribution::Uniform(0, 1).Draw(rng), 0x1.175c928118c7cp-3);
  EXPECT_EQ(Distribution::Normal(0, 1).Draw(rng), 0x1.01c9a344df5dfp+0);
}

TEST(DistributionTest, NormalHasItsMeanAndSigma) {
  const Moments m = Sample(Distribution::Normal(0.5, 0.002), 2);
  EXPECT_NEAR(m.mean, 0.5, 0.00005);
  EXPECT_NEAR(m.sd, 0.002, 0.00005);
}

TEST(DistributionTest, StandardNormalTailsAreRight) {
  std::mt19937_64 rng(9);
  const Distribution d = Distribution::Normal(0, 1);
  int beyond_two = 0;
  for (int i = 0; i < kDraws; ++i) beyond_two += std::fabs(d.Draw(rng)) > 2 ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(beyond_two) / kDraws, 0.0455, 0.003);
}

TEST(DistributionTest, ClippedNormalStaysWithinItsClip) {
  const Moments m = Sample(Clipped(0, 0.003, -0.005, 0.005), 4);
  EXPECT_GE(m.lowest, -0.005);
  EXPECT_LE(m.highest, 0.005);
  EXPECT_EQ(m.lowest, -0.005);  // 1.7 sigma: many draws are clipped
  EXPECT_NEAR(m.mean, 0, 0.0001);
}

TEST(DistributionTest, MixtureDrawsEachComponentWithItsWeight) {
  const Distribution d =
      Mixture({0.7, 0.3}, {Distribution::Fixed(0), Distribution::Uniform(0.02, 0.04)});
  std::mt19937_64 rng(5);
  int zeros = 0;
  double sum = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double v = d.Draw(rng);
    if (v == 0) {
      ++zeros;
    } else {
      EXPECT_GE(v, 0.02);
      EXPECT_LT(v, 0.04);
    }
    sum += v;
  }
  EXPECT_NEAR(static_cast<double>(zeros) / kDraws, 0.7, 0.005);
  EXPECT_NEAR(sum / kDraws, 0.3 * 0.03, 0.0002);
}

TEST(DistributionTest, MixtureOfSymmetricUniformsLeavesAGapAroundZero) {
  // the hand-roll error of outcome discovery: U(-2.8, -2.0) or U(2.0, 2.8), half each
  const Distribution d =
      Mixture({0.5, 0.5}, {Distribution::Uniform(-2.8, -2.0), Distribution::Uniform(2.0, 2.8)});
  std::mt19937_64 rng(6);
  int negative = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double v = d.Draw(rng);
    EXPECT_GE(std::fabs(v), 2.0);
    EXPECT_LE(std::fabs(v), 2.8);
    negative += v < 0 ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(negative) / kDraws, 0.5, 0.005);
}

TEST(DistributionTest, TheSameSeedGivesTheSameDraws) {
  const Distribution d =
      Mixture({0.4, 0.6}, {Distribution::Normal(0, 0.01), Distribution::Uniform(-0.1, 0.1)});
  std::mt19937_64 a(11), b(11), c(12);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = d.Draw(a);
    EXPECT_EQ(x, d.Draw(b));
    differs = differs || x != d.Draw(c);
  }
  EXPECT_TRUE(differs);
}

TEST(DistributionTest, EveryKindConsumesTheSameNumberOfRawOutputs) {
  const std::vector<Distribution> kinds = {
      Distribution::Fixed(1),
      Distribution::Uniform(0, 1),
      Distribution::Normal(0, 1),
      Clipped(0, 1, -0.1, 0.1),
      Mixture({0.5, 0.5}, {Distribution::Fixed(0), Distribution::Normal(0, 1)}),
      Mixture({1.0}, {Distribution::Uniform(2, 3)}),
  };
  ASSERT_EQ(Distribution::kRawDraws, 4);
  for (const Distribution& d : kinds) {
    std::mt19937_64 rng(77), reference(77);
    for (int draw = 0; draw < 5; ++draw) {
      d.Draw(rng);
      reference.discard(Distribution::kRawDraws);
      EXPECT_EQ(rng, reference) << d.ToString() << ", draw " << draw;
    }
  }
}

TEST(DistributionTest, ChangingOneDistributionDoesNotShiftTheNext) {
  // two keys drawn one after the other from one stream: the second's draw is the same whatever
  // the first's kind
  const Distribution second = Distribution::Uniform(0, 1);
  std::vector<double> seconds;
  for (const Distribution& first :
       {Distribution::Fixed(0), Distribution::Normal(0, 1),
        Mixture({0.3, 0.7}, {Distribution::Fixed(0), Distribution::Uniform(0, 1)})}) {
    std::mt19937_64 rng(8);
    first.Draw(rng);
    seconds.push_back(second.Draw(rng));
  }
  EXPECT_EQ(seconds[0], seconds[1]);
  EXPECT_EQ(seconds[0], seconds[2]);
}

TEST(DistributionTest, LowestAndHighestBoundEveryDraw) {
  EXPECT_EQ(Distribution::Fixed(0.3).Lowest(), 0.3);
  EXPECT_EQ(Distribution::Fixed(0.3).Highest(), 0.3);
  EXPECT_EQ(Distribution::Uniform(0.018, 0.04).Lowest(), 0.018);
  EXPECT_EQ(Distribution::Uniform(0.018, 0.04).Highest(), 0.04);
  EXPECT_EQ(Clipped(0, 0.003, -0.005, 0.005).Lowest(), -0.005);
  EXPECT_EQ(Clipped(0, 0.003, -0.005, 0.005).Highest(), 0.005);
  EXPECT_LE(Distribution::Normal(0, 1).Lowest(), -1e300);  // unbounded
  EXPECT_GE(Distribution::Normal(0, 1).Highest(), 1e300);
  EXPECT_EQ(Distribution::Normal(0.2, 0).Lowest(), 0.2);  // sigma 0: the mean
  EXPECT_EQ(Distribution::Normal(0.2, 0).Highest(), 0.2);
  const Distribution mixture =
      Mixture({0.5, 0.5}, {Distribution::Uniform(-2.8, -2.0), Distribution::Fixed(2.5)});
  EXPECT_EQ(mixture.Lowest(), -2.8);
  EXPECT_EQ(mixture.Highest(), 2.5);
}

TEST(DistributionTest, ToStringSaysItInWords) {
  EXPECT_EQ(Distribution::Fixed(0.3).ToString(), "0.3");
  EXPECT_EQ(Distribution::Uniform(0.018, 0.04).ToString(), "U(0.018, 0.04)");
  EXPECT_EQ(Distribution::Normal(0, 0.002).ToString(), "N(0, 0.002)");
  EXPECT_EQ(Clipped(0, 0.002, -0.005, 0.005).ToString(), "N(0, 0.002) in [-0.005, 0.005]");
  EXPECT_EQ(
      Mixture({0.7, 0.3}, {Distribution::Fixed(0), Distribution::Uniform(0.02, 0.04)}).ToString(),
      "70% 0 + 30% U(0.02, 0.04)");
  EXPECT_EQ(Mixture({0.45, 0.55}, {Distribution::Fixed(-1e-05), Distribution::Fixed(2)}).ToString(),
            "45% -1e-05 + 55% 2");
}

TEST(DistributionTest, ExactNumberIsTheShortestTextThatReadsBack) {
  EXPECT_EQ(ExactNumber(0.018), "0.018");
  EXPECT_EQ(ExactNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(ExactNumber(2), "2");
  EXPECT_EQ(ExactNumber(0.0002), "0.0002");
  EXPECT_EQ(ExactNumber(1e16), "1e+16");
  EXPECT_EQ(ExactNumber(1e-5), "1e-05");
  EXPECT_EQ(ExactNumber(std::nan("")), "nan");
  EXPECT_EQ(ExactNumber(-HUGE_VAL), "-inf");
}

TEST(DistributionTest, EqualityComparesKindAndParameters) {
  EXPECT_EQ(Distribution::Uniform(0, 1), Distribution::Uniform(0, 1));
  EXPECT_NE(Distribution::Uniform(0, 1), Distribution::Uniform(0, 2));
  EXPECT_NE(Distribution::Normal(0, 1), Clipped(0, 1, -1, 1));
  EXPECT_NE(Distribution::Fixed(0), Distribution::Uniform(0, 0));
}

}  // namespace
}  // namespace mend::campaign
