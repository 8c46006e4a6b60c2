// Tests for core/suggest.cc.
#include "core/suggest.h"

#include <gtest/gtest.h>

namespace mend::core {
namespace {

TEST(SuggestTest, EditDistanceCountsSwapsAsOne) {
  EXPECT_EQ(EditDistance("GRASP", "GRASP"), 0u);
  EXPECT_EQ(EditDistance("GRAPS", "GRASP"), 1u);
  EXPECT_EQ(EditDistance("PRECONDITON", "PRECONDITION"), 1u);
  EXPECT_EQ(EditDistance("", "OPEN"), 4u);
  EXPECT_EQ(EditDistance("LOCATE", "LETGO"), 5u);
}

TEST(SuggestTest, OnlyNearMissesAreSuggested) {
  const std::vector<std::string> names = {"GRASP", "OPEN", "LOCATE", "LETGO"};
  EXPECT_EQ(NearestName("GRAPS", names), "GRASP");
  EXPECT_EQ(NearestName("LOCAT", names), "LOCATE");
  EXPECT_FALSE(NearestName("TRANSPORT", names).has_value());
  EXPECT_FALSE(NearestName("OPEN", names).has_value());  // itself is no suggestion
  EXPECT_EQ(DidYouMean("OPN", names), "; did you mean 'OPEN'?");
  EXPECT_EQ(DidYouMean("XYZZY", names), "");
}

}  // namespace
}  // namespace mend::core
