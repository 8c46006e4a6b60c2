// Tests for tools/campaign/learning/beta_posterior.h against quantiles computed with mpmath
// (30 digits; betainc inverted by bisection), and its refusals of bad input.
#include "tools/campaign/learning/beta_posterior.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace mend::campaign {
namespace {

TEST(BetaPosteriorTest, TheIncompleteBetaMeetsItsClosedForms) {
  EXPECT_NEAR(RegularizedIncompleteBeta(2.5, 2.5, 0.5), 0.5, 1e-14);  // symmetric
  EXPECT_NEAR(RegularizedIncompleteBeta(1, 1, 0.3), 0.3, 1e-14);      // uniform
  EXPECT_NEAR(RegularizedIncompleteBeta(3, 1, 0.4), 0.064, 1e-14);    // x^3
  EXPECT_EQ(RegularizedIncompleteBeta(0.5, 0.5, 0), 0);
  EXPECT_EQ(RegularizedIncompleteBeta(0.5, 0.5, 1), 1);
}

TEST(BetaPosteriorTest, JeffreysCredibleIntervalsMatchMpmath) {
  struct Case {
    int k, n;
    double lo, hi;
  };
  const Case cases[] = {
      {0, 10, 4.78904331576e-5, 0.217196267509}, {10, 10, 0.782803732491, 0.999952109567},
      {31, 37, 0.695924738115, 0.929355535089},  {5, 20, 0.102398485683, 0.464194629241},
      {99, 103, 0.910319483345, 0.986751981313}, {3, 72, 0.0118728221729, 0.107022481948},
      {0, 0, 0.00154133313344, 0.998458666867}};
  for (const Case& c : cases) {
    const Interval interval = JeffreysPosterior(c.k, c.n).Credible(0.95);
    EXPECT_NEAR(interval.lo, c.lo, 1e-10) << c.k << " of " << c.n;
    EXPECT_NEAR(interval.hi, c.hi, 1e-10) << c.k << " of " << c.n;
  }
  EXPECT_DOUBLE_EQ(JeffreysPosterior(31, 37).mean(), 31.5 / 38);
}

TEST(BetaPosteriorTest, BadInputIsRefusedWithWhatWasWrong) {
  EXPECT_THAT([] { JeffreysPosterior(5, 4); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::HasSubstr("5 true readings exceed the 4 readings")));
  EXPECT_THROW(JeffreysPosterior(-1, 4), std::invalid_argument);
  EXPECT_THROW(JeffreysPosterior(1, 4).Credible(1.0), std::invalid_argument);
  EXPECT_THROW(RegularizedIncompleteBeta(0, 1, 0.5), std::invalid_argument);
  EXPECT_THROW(BetaQuantile(1, 1, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace mend::campaign
