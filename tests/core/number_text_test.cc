// Tests for core/number_text.cc.
#include "core/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mend::core {
namespace {

TEST(NumberTextTest, IntegersInRange) {
  EXPECT_EQ(ToInteger("42", 0, 100).value, 42);
  EXPECT_EQ(ToInteger("-7", -10, 10).value, -7);
  EXPECT_EQ(ToInteger("9223372036854775807", 0, std::numeric_limits<std::int64_t>::max()).value,
            std::numeric_limits<std::int64_t>::max());
}

TEST(NumberTextTest, IntegerBeyondRangeOrTypeSaysWhy) {
  EXPECT_EQ(ToInteger("2147483648", -2147483648LL, 2147483647LL).problem,
            "is out of range -2147483648..2147483647");
  EXPECT_EQ(ToInteger("99999999999999999999999", 0, 5).problem, "is out of range 0..5");
  EXPECT_EQ(ToInteger("-99999999999999999999999", 0, 5).problem, "is out of range 0..5");
  for (const char* bad : {"", "-", "+1", " 1", "1 ", "1.0", "0x10", "1e3", "nan"}) {
    const Converted<std::int64_t> converted = ToInteger(bad, 0, 5);
    EXPECT_FALSE(converted.ok()) << bad;
    EXPECT_EQ(converted.problem, "is not an integer") << bad;
  }
}

TEST(NumberTextTest, FiniteNumbersInRange) {
  EXPECT_DOUBLE_EQ(*ToNumber("0.25", 0, 1).value, 0.25);
  EXPECT_DOUBLE_EQ(*ToNumber("1e-3", 0, 1).value, 1e-3);
  EXPECT_DOUBLE_EQ(*ToNumber("-2", -5, 5).value, -2);
}

TEST(NumberTextTest, NanInfinityAndRangeAreRefused) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ToNumber("nan", -inf, inf).problem, "is not a finite number");
  EXPECT_EQ(ToNumber("-inf", -inf, inf).problem, "is not a finite number");
  EXPECT_EQ(ToNumber("1e999", -inf, inf).problem, "is not a finite number");
  EXPECT_EQ(ToNumber("0", 0, inf, /*open_lo=*/true).problem, "must be > 0");
  EXPECT_EQ(ToNumber("2", 0, 1).problem, "must be in [0, 1]");
  EXPECT_EQ(ToNumber("0", 0, 1, /*open_lo=*/true).problem, "must be in (0, 1]");
  for (const char* bad : {"", " 1", "1x", "+1", "0x1p3junk", "--1"}) {
    EXPECT_EQ(ToNumber(bad, -inf, inf).problem, "is not a number") << bad;
  }
}

}  // namespace
}  // namespace mend::core
