// Tests for tools/campaign/learning/named_states.cc: the model mend learn fits with a probe and
// the named Fig 5.8 state, and the relabelling of the training records it is fitted to.
#include "tools/campaign/learning/named_states.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/campaign/discovery/outcome_discovery_tables.h"

namespace mend::campaign {
namespace {

using ::testing::ElementsAre;

recovery::OutcomeModel Shipped() {
  recovery::OutcomeModel model;
  model.name = "TOY";
  model.action = "MOVE-HAND-TO-GRASP";
  model.outcomes = {"DOUBLE-TOUCH", "IN-GRASP"};
  model.tests = {{"A", recovery::OutcomeTest::Kind::kFeedback, 0, {1, -1}, {}, {}}};
  model.recoveries.resize(2);
  model.recoveries[0].outcome = "DOUBLE-TOUCH";
  model.recoveries[0].steps = {{"MOVE-HAND-TO-GRASP-PERPENDICULAR", {"rock"}, {}}};
  model.recoveries[1].outcome = "IN-GRASP";
  return model;
}

DiscoveryRecord Failure(const std::string& label, const std::string& description,
                        double probe_seconds) {
  DiscoveryRecord r;
  r.kind = "action-failed";
  r.observation.labelled = true;
  r.observation.label.outcome = label;
  r.observation.label.description = description;
  r.observation.tests = {{"ALONG-PROBE-3", true, "read", true, "", probe_seconds}};
  return r;
}

TEST(NamedStatesTest, TheFig58StateIsNamedAndTakenForDoubleTouch) {
  ASSERT_EQ(NamedStates().size(), 1u);
  EXPECT_EQ(NamedStates()[0].outcome, "LONG-ONE-TOUCH");
  EXPECT_EQ(NamedStates()[0].kind, "one finger on a rock longer than the open hand");
  EXPECT_THAT(NamedStates()[0].mistaken_for, ElementsAre("DOUBLE-TOUCH"));
}

TEST(NamedStatesTest, TheModelGetsTheOutcomeWithHumanAidAndTheProbeWithItsRule) {
  const recovery::OutcomeModel model = WithNamedStates(Shipped(), "ALONG-PROBE-3", NamedStates());
  EXPECT_THAT(model.outcomes, ElementsAre("DOUBLE-TOUCH", "IN-GRASP", "LONG-ONE-TOUCH"));
  ASSERT_EQ(model.tests.size(), 2u);
  EXPECT_THAT(model.tests[0].entries, ElementsAre(1, -1, 0));
  EXPECT_EQ(model.tests[1].name, "ALONG-PROBE-3");
  EXPECT_EQ(model.tests[1].kind, recovery::OutcomeTest::Kind::kAcquire);
  EXPECT_THAT(model.tests[1].entries, ElementsAre(0, 0, 0));
  const recovery::OutcomeRecovery* aid = model.RecoveryOf("LONG-ONE-TOUCH");
  ASSERT_NE(aid, nullptr);
  EXPECT_TRUE(aid->human_aid);
  ASSERT_EQ(model.rules.size(), 1u);
  EXPECT_EQ(model.rules[0].test, "ALONG-PROBE-3");
  EXPECT_THAT(model.rules[0].if_any, ElementsAre("DOUBLE-TOUCH", "LONG-ONE-TOUCH"));
  // without a probe and without named states: the shipped model
  const recovery::OutcomeModel same = WithNamedStates(Shipped(), "", {});
  EXPECT_EQ(same.outcomes, Shipped().outcomes);
  EXPECT_EQ(same.tests.size(), 1u);
}

TEST(NamedStatesTest, OnlyTheNamedKindIsRelabelled) {
  std::vector<DiscoveryRecord> records = {
      Failure("uncatalogued", "one finger on a rock longer than the open hand; thesis Fig 5.8",
              6.0),
      Failure("uncatalogued", "rock knocked over: tilted 40 deg", 8.0),
      Failure("DOUBLE-TOUCH", "contacts with the rock: both pads", 7.0)};
  NameStates(NamedStates(), &records);
  EXPECT_EQ(records[0].observation.label.outcome, "LONG-ONE-TOUCH");
  EXPECT_EQ(records[1].observation.label.outcome, "uncatalogued");
  EXPECT_EQ(records[2].observation.label.outcome, "DOUBLE-TOUCH");
  EXPECT_DOUBLE_EQ(MeanSeconds(records, "ALONG-PROBE-3"), 7.0);
  EXPECT_DOUBLE_EQ(MeanSeconds(records, "VISION"), 0.0);
}

}  // namespace
}  // namespace mend::campaign
