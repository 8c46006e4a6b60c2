// Tests for core/plan/instantiate.cc.
#include "core/plan/instantiate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/plan/plan_parser.h"
#include "tests/core/test_support.h"

namespace mend::core {
namespace {

using ::testing::ElementsAre;

std::vector<std::string> Texts(const std::vector<ActionCall>& calls) {
  std::vector<std::string> texts;
  for (const ActionCall& call : calls) texts.push_back(ToString(call));
  return texts;
}

std::vector<std::string> Origins(const std::vector<ActionCall>& calls) {
  std::vector<std::string> origins;
  for (const ActionCall& call : calls) origins.push_back(call.origin);
  return origins;
}

TEST(InstantiateTest, PickupBindsRockToRock1) {
  const Knowledge& k = test::ShippedKnowledge();
  const Parsed<std::vector<ActionCall>> calls = InstantiatePlan(k.plans, k.kb, "PICKUP", {"ROCK1"});
  ASSERT_TRUE(calls.ok());
  // the steps of thesis 2.6, then our LIFT
  EXPECT_THAT(Texts(*calls.value), ElementsAre("LOCATE(ROCK1)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK1)",
                                               "GRASP(ROCK1)", "LIFT(ROCK1)"));
  EXPECT_THAT(Origins(*calls.value), ::testing::Each(::testing::Eq("PICKUP")));
}

TEST(InstantiateTest, CollectHasThePickupStepsOfTheThesisWithoutLift) {
  const Knowledge& k = test::ShippedKnowledge();
  const Parsed<std::vector<ActionCall>> calls =
      InstantiatePlan(k.plans, k.kb, "COLLECT", {"ROCK2", "STATION1"});
  ASSERT_TRUE(calls.ok());
  EXPECT_THAT(Texts(*calls.value),
              ElementsAre("LOCATE(ROCK2)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK2)", "GRASP(ROCK2)",
                          "TRANSPORT(ROCK2, STATION1)", "LETGO(ROCK2, STATION1)"));
  EXPECT_THAT(Origins(*calls.value), ::testing::Each(::testing::Eq("COLLECT")));  // no PICKUP
}

TEST(InstantiateTest, PlansCallingPlansAreExpanded) {
  // the shipped plans call no plan: a test plan calls PICKUP, whose steps it binds in turn
  Parsed<PlanLibrary> plans = ParsePlans(
      "PLACE = (rock, station)\nBEGIN\n  PICKUP(rock);\n  TRANSPORT(rock, station);\n"
      "  LETGO(rock, station)\nEND\n",
      "place.plan");
  ASSERT_TRUE(plans.ok());
  Knowledge k = test::ShippedKnowledge();
  k.plans.Merge(*plans.value);
  const Parsed<std::vector<ActionCall>> calls =
      InstantiatePlan(k.plans, k.kb, "PLACE", {"ROCK2", "STATION1"});
  ASSERT_TRUE(calls.ok());
  EXPECT_THAT(Texts(*calls.value),
              ElementsAre("LOCATE(ROCK2)", "OPEN", "MOVE-HAND-TO-GRASP(ROCK2)", "GRASP(ROCK2)",
                          "LIFT(ROCK2)", "TRANSPORT(ROCK2, STATION1)", "LETGO(ROCK2, STATION1)"));
  EXPECT_THAT(Origins(*calls.value), ElementsAre("PLACE/PICKUP", "PLACE/PICKUP", "PLACE/PICKUP",
                                                 "PLACE/PICKUP", "PLACE/PICKUP", "PLACE", "PLACE"));
}

TEST(InstantiateTest, ASingleActionCanBeRun) {
  const Knowledge& k = test::ShippedKnowledge();
  const Parsed<std::vector<ActionCall>> calls = InstantiatePlan(k.plans, k.kb, "OPEN", {});
  ASSERT_TRUE(calls.ok());
  EXPECT_THAT(Texts(*calls.value), ElementsAre("OPEN"));
}

TEST(InstantiateTest, UnboundParameterIsReportedAtThePlan) {
  const Knowledge& k = test::ShippedKnowledge();
  const Parsed<std::vector<ActionCall>> calls =
      InstantiatePlan(k.plans, k.kb, "COLLECT", {"ROCK1"});
  EXPECT_FALSE(calls.ok());
  ASSERT_EQ(calls.diagnostics.size(), 1u);
  EXPECT_EQ(calls.diagnostics[0].message,
            "COLLECT expects 2 argument(s): parameter 'station' is unbound");
  EXPECT_THAT(calls.diagnostics[0].location.file, ::testing::EndsWith("collect.plan"));
  EXPECT_EQ(calls.diagnostics[0].location.line, 6);  // COLLECT = (rock, station)
}

TEST(InstantiateTest, ExtraAndNonConstantArgumentsAreReported) {
  const Knowledge& k = test::ShippedKnowledge();
  Parsed<std::vector<ActionCall>> calls =
      InstantiatePlan(k.plans, k.kb, "PICKUP", {"ROCK1", "ROCK2"});
  ASSERT_EQ(calls.diagnostics.size(), 1u);
  EXPECT_EQ(calls.diagnostics[0].message, "PICKUP expects 1 argument(s): extra argument 'ROCK2'");
  calls = InstantiatePlan(k.plans, k.kb, "PICKUP", {"rock1"});
  ASSERT_EQ(calls.diagnostics.size(), 1u);
  EXPECT_EQ(calls.diagnostics[0].message,
            "argument 'rock1' of PICKUP must be an upper-case constant such as ROCK1");
}

TEST(InstantiateTest, UnknownPlanGetsASuggestion) {
  const Knowledge& k = test::ShippedKnowledge();
  const Parsed<std::vector<ActionCall>> calls = InstantiatePlan(k.plans, k.kb, "COLECT", {"R"});
  ASSERT_EQ(calls.diagnostics.size(), 1u);
  EXPECT_EQ(FormatDiagnostic(calls.diagnostics[0]),
            "<request>: error: unknown plan or action 'COLECT'; did you mean 'COLLECT'?");
}

TEST(InstantiateTest, StepsOfTheFailureReasonModelBindTheirParameters) {
  const Knowledge& k = test::ShippedKnowledge();
  const FailureReason& slide =
      *k.kb.FindAction("GRASP")->FindReason(FailureKind::kOperational, {"SLIDE-OUT", {}});
  std::vector<ActionCall> all;
  for (const Step& step : slide.to_correct) {
    Parsed<std::vector<ActionCall>> calls =
        InstantiateStep(k.plans, k.kb, step, {{"rock", "ROCK1"}});
    ASSERT_TRUE(calls.ok());
    all.insert(all.end(), calls.value->begin(), calls.value->end());
  }
  EXPECT_THAT(Texts(all), ElementsAre("OPEN", "APPROACH(ROCK1)", "LOCATE-RELATIVE-TO-HAND(ROCK1)",
                                      "MOVE-HAND-TO-GRASP(ROCK1)", "GRASP(ROCK1)"));
}

}  // namespace
}  // namespace mend::core
