// Tests for tools/campaign/falsify/trial_score.h: the score's sign is the task's truth, it falls
// with recoveries spent, a slipping rock and human aid, and constraint failures are excluded
// unless asked for.
#include "tools/campaign/falsify/trial_score.h"

#include <gtest/gtest.h>

#include "core/knowledge_loader.h"

namespace mend::campaign {
namespace {

const core::KnowledgeBase& Kb() {
  static const core::Parsed<core::Knowledge> loaded =
      core::LoadDefaultKnowledge(MEND_TEST_DATA_DIR);
  EXPECT_TRUE(loaded.ok());
  return loaded.value->kb;
}

nlohmann::json Record(bool success, const std::string& status,
                      const std::vector<std::pair<std::string, std::string>>& failures) {
  nlohmann::json f = nlohmann::json::array();
  for (const auto& [decision, cause] : failures) {
    f.push_back({{"decision", decision}, {"true_causes", {cause}}});
  }
  return {{"success", success}, {"status", status}, {"failures", f}};
}

sim::TaskScore Truth(bool success, double rise, bool held) {
  sim::TaskScore t;
  t.scored = true;
  t.success = success;
  t.goal = "ROCK1 lifted";
  t.rise = rise;
  t.held = held;
  return t;
}

TEST(TrialScoreTest, ASuccessScoresAboveZeroLessForEachRecoveryAndForASlippingRock) {
  const sim::TaskScore lifted = Truth(true, 0.15, true);
  const double clean = ScoreTrial(Record(true, "success", {}), &lifted, 3, Kb(), false).score;
  EXPECT_DOUBLE_EQ(clean, 1.0);
  const double one =
      ScoreTrial(Record(true, "success", {{"patched", "SERVO-ERROR@MOVE-HAND-TO-GRASP"}}), &lifted,
                 3, Kb(), false)
          .score;
  EXPECT_DOUBLE_EQ(one, 0.5 * (1 - 1.0 / 4) + 0.5);
  const sim::TaskScore slipping = Truth(true, 0.117, true);
  const TrialScore slipped = ScoreTrial(Record(true, "success", {}), &slipping, 3, Kb(), false);
  EXPECT_NEAR(slipped.score, 0.5 + 0.5 * 0.67, 1e-12);
  EXPECT_FALSE(slipped.failure);
  EXPECT_FALSE(slipped.counterexample);
  EXPECT_GT(slipped.objective, 0);
}

TEST(TrialScoreTest, AFailureScoresBelowZeroAndHumanAidCountsAgainstIt) {
  const sim::TaskScore dropped = Truth(false, 0.0, false);
  const TrialScore spent = ScoreTrial(
      Record(false, "budget_exhausted", {{"patched", "SLIDE-OUT@LIFT"}}), &dropped, 3, Kb(), false);
  EXPECT_DOUBLE_EQ(spent.score, -0.5);
  EXPECT_TRUE(spent.counterexample);
  EXPECT_DOUBLE_EQ(spent.objective, -0.5);
  const TrialScore aid = ScoreTrial(Record(false, "human_aid", {{"human_aid", "SLIDE-OUT@LIFT"}}),
                                    &dropped, 3, Kb(), false);
  EXPECT_DOUBLE_EQ(aid.score, -1.0);
  // held but not high enough: close to the goal, just below zero
  const sim::TaskScore low = Truth(false, 0.049, true);
  const TrialScore near = ScoreTrial(Record(false, "budget_exhausted", {}), &low, 3, Kb(), false);
  EXPECT_LT(near.score, 0);
  EXPECT_GT(near.score, -0.01);
  // a trial that threw has no truth: the worst score
  EXPECT_DOUBLE_EQ(ScoreTrial(Record(false, "sim_error", {}), nullptr, 3, Kb(), false).score, -1);
}

TEST(TrialScoreTest, AConstraintFirstFailureIsNoCounterexampleUnlessIncluded) {
  const sim::TaskScore stuck = Truth(false, 0.0, false);
  const nlohmann::json wide =
      Record(false, "human_aid", {{"human_aid", "GRASPABLE@MOVE-HAND-TO-GRASP"}});
  const TrialScore excluded = ScoreTrial(wide, &stuck, 3, Kb(), false);
  EXPECT_TRUE(excluded.failure);
  EXPECT_TRUE(excluded.constraint);
  EXPECT_FALSE(excluded.counterexample);
  EXPECT_DOUBLE_EQ(excluded.objective, 1.0);  // the search is not drawn to it
  const TrialScore included = ScoreTrial(wide, &stuck, 3, Kb(), true);
  EXPECT_TRUE(included.counterexample);
  EXPECT_DOUBLE_EQ(included.objective, included.score);
  EXPECT_TRUE(IsConstraintCause("MOVABLE@LIFT", Kb()));
  EXPECT_FALSE(IsConstraintCause("SLIDE-OUT@LIFT", Kb()));
  EXPECT_FALSE(IsConstraintCause("GRASPABLE@NO-SUCH-ACTION", Kb()));
}

}  // namespace
}  // namespace mend::campaign
