// Tests for core/exec/recovery_handler.cc.
#include "core/exec/recovery_handler.h"

#include <gtest/gtest.h>

#include "tests/core/test_support.h"

namespace mend::core {
namespace {

std::string Steps(const std::vector<Step>& steps) {
  std::string text;
  for (const Step& step : steps)
    text += (text.empty() ? "" : "; ") + CallText(step.name, step.args);
  return text;
}

const KnowledgeBase& Kb() {
  return test::ShippedKnowledge().kb;
}

TEST(RecoveryHandlerTest, PreconditionsAreAchievedByTheActionWhoseResultTheyAre) {
  EXPECT_EQ(Steps(FindAchievingSteps(Kb(), {FailureKind::kPrecondition, {"OPEN-HAND", {}}})),
            "OPEN");
  EXPECT_EQ(
      Steps(FindAchievingSteps(Kb(), {FailureKind::kPrecondition, {"WITHIN-GRASP", {"ROCK1"}}})),
      "MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_EQ(Steps(FindAchievingSteps(
                Kb(), {FailureKind::kPrecondition, {"HAND-AT-APPROACH-POINT", {"ROCK1"}}})),
            "APPROACH(ROCK1)");
  // needed information comes from the action that FINDS it with the fewest demands
  EXPECT_EQ(Steps(FindAchievingSteps(Kb(), {FailureKind::kInformation, {"LOCATION", {"ROCK1"}}})),
            "LOCATE(ROCK1)");
}

TEST(RecoveryHandlerTest, NothingAchievesConstraintsOrConditionsWithUnboundParameters) {
  EXPECT_TRUE(
      FindAchievingSteps(Kb(), {FailureKind::kConstraint, {"GRASPABLE", {"ROCK1"}}}).empty());
  // LETGO results in EMPTY-HAND, but which station would it need?
  EXPECT_TRUE(FindAchievingSteps(Kb(), {FailureKind::kPrecondition, {"EMPTY-HAND", {}}}).empty());
  EXPECT_TRUE(FindAchievingSteps(Kb(), {FailureKind::kPrecondition, {"NOT-AT", {"?r", "STATION1"}}})
                  .empty());
}

}  // namespace
}  // namespace mend::core
