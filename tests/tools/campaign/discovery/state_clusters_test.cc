// Tests for tools/campaign/discovery/state_clusters.cc: uncatalogued failures clustered by kind,
// pads and readings, each with what MEND took it for, and each kind against that outcome with
// the tests and probes ordered by how well they separate the two.
#include "tools/campaign/discovery/state_clusters.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

namespace mend::campaign {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr const char* kFig58 = "one finger on a rock longer than the open hand; thesis Fig 5.8";

recovery::OutcomeModel Toy() {
  recovery::OutcomeModel model;
  model.name = "TOY";
  model.action = "MOVE-HAND-TO-GRASP";
  model.outcomes = {"DOUBLE-TOUCH", "LEFT-TOUCH"};
  model.tests = {{"A", recovery::OutcomeTest::Kind::kFeedback, 0, {1, 1}, {}, {}},
                 {"B", recovery::OutcomeTest::Kind::kAcquire, 1, {1, 0}, {}, {}}};
  return model;
}

// A failure labelled `label` (`description` for uncatalogued ones), pads `pads`, tests A and B
// and probe P read as given (P absent when `p` < 0), MOA answering `moa`.
DiscoveryRecord Failure(int index, const std::string& label, const std::string& pads, bool a,
                        bool b, int p, const std::string& moa, double reach = 0) {
  DiscoveryRecord r;
  r.sample.index = index;
  r.kind = "action-failed";
  r.observation.kind = DiscoveryObservation::Kind::kActionFailed;
  r.observation.labelled = true;
  r.observation.label.outcome = label;
  r.observation.label.description = label == "uncatalogued" ? kFig58 : "";
  r.observation.label.pads = pads;
  r.observation.label.reach_past_pads = reach;
  r.observation.tests = {{"A", false, "read", a, "", 0}, {"B", true, "read", b, "", 2.0}};
  if (p >= 0) r.observation.probes = {{"P", true, "read", p == 1, "", 6.0}};
  r.observation.moa = MoaValue{"identified", moa, {}, ""};
  return r;
}

TEST(StateClustersTest, ClustersByKindPadsAndReadingsWithWhatMendTookThemFor) {
  std::vector<DiscoveryRecord> records;
  // three Fig 5.8 states on the left pad reading A B = 1 1, taken for DOUBLE-TOUCH twice
  records.push_back(Failure(0, "uncatalogued", "left", true, true, -1, "DOUBLE-TOUCH", -0.004));
  records.push_back(Failure(1, "uncatalogued", "left", true, true, -1, "DOUBLE-TOUCH", -0.002));
  records.push_back(Failure(2, "uncatalogued", "left", true, true, -1, "LEFT-TOUCH", 0.001));
  // one on the right pad, and a DOUBLE-TOUCH with the left cluster's readings
  records.push_back(Failure(3, "uncatalogued", "right", true, false, -1, "LEFT-TOUCH"));
  records.push_back(Failure(4, "DOUBLE-TOUCH", "both", true, true, -1, "DOUBLE-TOUCH"));
  const StateClusters s = ClusterUncatalogued(records, Toy());
  ASSERT_EQ(s.clusters.size(), 2u);
  const StateCluster& left = s.clusters[0];  // the largest first
  EXPECT_EQ(left.kind, "one finger on a rock longer than the open hand");
  EXPECT_EQ(left.pads, "left");
  EXPECT_EQ(left.readings, "11");
  EXPECT_THAT(left.trials, ElementsAre(0, 1, 2));
  EXPECT_EQ(left.mistaken_for.at("DOUBLE-TOUCH"), 2);
  EXPECT_EQ(left.same_readings_as.at("DOUBLE-TOUCH"), 1);
  EXPECT_DOUBLE_EQ(left.reach_median, -0.002);
  EXPECT_DOUBLE_EQ(left.reach_min, -0.004);
  EXPECT_EQ(s.clusters[1].readings, "10");
  EXPECT_TRUE(s.clusters[1].same_readings_as.empty());
  // the states taken for each outcome against that outcome's: DOUBLE-TOUCH (2 of 4) before
  // LEFT-TOUCH (2 of 4, but later in the model's order)
  ASSERT_EQ(s.pairs.size(), 2u);
  EXPECT_EQ(s.pairs[0].outcome, "DOUBLE-TOUCH");
  EXPECT_EQ(s.pairs[0].kind_states, 2);
  EXPECT_EQ(s.pairs[0].outcome_states, 1);
  EXPECT_EQ(s.pairs[1].outcome, "LEFT-TOUCH");
  EXPECT_EQ(s.pairs[1].kind_states, 2);
  EXPECT_EQ(s.pairs[1].outcome_states, 0);
  // A reads true on all four taken for DOUBLE-TOUCH and on the DOUBLE-TOUCH: no separation
  EXPECT_EQ(s.pairs[0].tests.back().on_kind.n, 2);
}

TEST(StateClustersTest, ATestThatReadsDifferentlyOnTheTwoComesFirst) {
  std::vector<DiscoveryRecord> records;
  // probe P reads true on every DOUBLE-TOUCH and on one of four Fig 5.8 states; A reads true
  // on all of them; B on half of each
  for (int i = 0; i < 4; ++i) {
    records.push_back(Failure(i, "DOUBLE-TOUCH", "both", true, i % 2 == 0, 1, "DOUBLE-TOUCH"));
    records.push_back(
        Failure(10 + i, "uncatalogued", "left", true, i % 2 == 0, i == 0 ? 1 : 0, "DOUBLE-TOUCH"));
  }
  const StateClusters s = ClusterUncatalogued(records, Toy());
  ASSERT_EQ(s.pairs.size(), 1u);
  const std::vector<ProbeSeparation>& tests = s.pairs[0].tests;
  ASSERT_EQ(tests.size(), 3u);
  EXPECT_EQ(tests[0].test, "P");
  EXPECT_TRUE(tests[0].probe);
  EXPECT_DOUBLE_EQ(tests[0].separation(), 0.75);
  EXPECT_EQ(tests[0].on_kind.true_count, 1);
  EXPECT_EQ(tests[0].on_outcome.n, 4);
  EXPECT_DOUBLE_EQ(tests[0].mean_seconds, 6.0);
  // A and B do not separate them: the cheaper (the feedback test A) first
  EXPECT_EQ(tests[1].test, "A");
  EXPECT_EQ(tests[2].test, "B");
  EXPECT_DOUBLE_EQ(tests[2].separation(), 0);

  std::ostringstream md;
  StateClustersMarkdown(s, {}, md);
  EXPECT_THAT(md.str(), HasSubstr("| P | probe | 1/4 = 0.25 | 4/4 = 1.00 | 0.75 | 6.0 |"));
  EXPECT_THAT(md.str(), HasSubstr("taken for DOUBLE-TOUCH (4) against DOUBLE-TOUCH (4)"));
  const nlohmann::json j = StateClustersJson(s, {});
  EXPECT_EQ(j["separations"][0]["tests"][0]["test"], "P");
  EXPECT_EQ(j["clusters"][0]["count"], 2);  // B splits the four: 11 and 10
}

TEST(StateClustersTest, NoUncataloguedStatesNoClusters) {
  std::vector<DiscoveryRecord> records{Failure(0, "DOUBLE-TOUCH", "both", true, true, -1, "")};
  const StateClusters s = ClusterUncatalogued(records, Toy());
  EXPECT_TRUE(s.clusters.empty());
  EXPECT_TRUE(s.pairs.empty());
  std::ostringstream md;
  StateClustersMarkdown(s, {}, md);
  EXPECT_THAT(md.str(), HasSubstr("None."));
}

}  // namespace
}  // namespace mend::campaign
