// Tests for core/operative/completion.cc.
#include "core/operative/completion.h"

#include <gtest/gtest.h>

namespace mend::core {
namespace {

TEST(CompletionTest, NamesRoundTripInThesisSpelling) {
  EXPECT_EQ(CompletionName(Completion::kToleranceExceeded), "TOLERANCE-EXCEEDED");
  EXPECT_EQ(CompletionFromName("SATURATION"), Completion::kSaturation);
  for (auto c : {Completion::kCompleted, Completion::kToleranceExceeded, Completion::kSaturation,
                 Completion::kNotReachable, Completion::kNotFound, Completion::kSimulationFault}) {
    EXPECT_EQ(CompletionFromName(CompletionName(c)), c);
  }
  EXPECT_FALSE(CompletionFromName("saturation").has_value());
}

}  // namespace
}  // namespace mend::core
