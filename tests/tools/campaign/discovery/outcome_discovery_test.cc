// Tests for tools/campaign/discovery/outcome_discovery.cc, outcome_discovery_handler.cc and
// outcome_discovery_tables.cc: sampled trials are reproducible, the campaign does not depend
// on the number of worker threads, a forced LEFT-TOUCH is labelled and identified as such, and
// the tables follow their rules.
#include "tools/campaign/discovery/outcome_discovery.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "recovery/outcome_model_parser.h"
#include "tests/sim/test_scenes.h"
#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/discovery/outcome_discovery_tables.h"

namespace mend::campaign {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

class OutcomeDiscoveryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto knowledge = core::LoadDefaultKnowledge(MEND_TEST_DATA_DIR);
    ASSERT_TRUE(knowledge.ok());
    knowledge_ = new core::Knowledge(std::move(*knowledge.value));
    auto models = recovery::LoadOutcomeModelFiles(
        recovery::DefaultOutcomeModelFiles(MEND_TEST_DATA_DIR), *knowledge_);
    ASSERT_TRUE(models.ok());
    models_ = new recovery::OutcomeModels(std::move(*models.value));
  }
  static void TearDownTestSuite() {
    delete models_;
    delete knowledge_;
  }
  static const recovery::OutcomeModel& Model() { return *models_->Find("MOVE-HAND-TO-GRASP"); }
  // bench/campaigns/discover-mhtg.toml with seed `seed`
  static campaign::CampaignConfig Config(uint64_t seed) {
    std::vector<campaign::ConfigError> errors;
    auto config = campaign::LoadCampaignConfig(
        std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns/discover-mhtg.toml", &errors);
    EXPECT_TRUE(config.has_value());
    config->seed = seed;
    return *config;
  }

  static core::Knowledge* knowledge_;
  static recovery::OutcomeModels* models_;
};
core::Knowledge* OutcomeDiscoveryTest::knowledge_ = nullptr;
recovery::OutcomeModels* OutcomeDiscoveryTest::models_ = nullptr;

// What a record says, in one string: enough to tell two runs apart.
std::string Fingerprint(const campaign::DiscoveryRecord& r) {
  std::string text = std::to_string(r.sample.index) + " " + r.kind + " " +
                     r.observation.label.outcome + " " + r.observation.label.description + " " +
                     r.observation.failure + " |";
  for (const campaign::TestValue& v : r.observation.tests) {
    text += " " + v.test + "=" + v.status + ":" + (v.value ? "T" : "F") + " " + v.detail;
  }
  if (r.observation.moa) {
    text += " | " + r.observation.moa->result + " " + r.observation.moa->identified;
    for (const campaign::MoaTestValue& t : r.observation.moa->tests_run) text += " " + t.test;
  }
  return text;
}

TEST_F(OutcomeDiscoveryTest, SamplesArePureFunctionsOfSeedAndIndex) {
  const campaign::CampaignConfig config = Config(5);
  const campaign::DiscoverySample a = campaign::SampleDiscoveryTrial(config, 3),
                                  b = campaign::SampleDiscoveryTrial(config, 3);
  EXPECT_EQ(a.trial_seed, b.trial_seed);
  EXPECT_EQ(campaign::WorldToJson(a.world), campaign::WorldToJson(b.world));
  EXPECT_EQ(a.servo_kind, b.servo_kind);
  const campaign::DiscoverySample c = campaign::SampleDiscoveryTrial(config, 4),
                                  d = campaign::SampleDiscoveryTrial(Config(6), 3);
  EXPECT_NE(a.trial_seed, c.trial_seed);
  EXPECT_NE(a.trial_seed, d.trial_seed);
  EXPECT_NE(a.world.values.at("rock.x"), c.world.values.at("rock.x"));
}

TEST_F(OutcomeDiscoveryTest, SamplesFollowDiscoverMhtgToml) {
  std::map<std::string, int> kinds;
  const campaign::CampaignConfig config = Config(1);
  for (int i = 0; i < 400; ++i) {
    const campaign::DiscoverySample s = campaign::SampleDiscoveryTrial(config, i);
    const auto& v = s.world.values;
    EXPECT_LE(std::abs(v.at("camera.offset_z")), 0.005);
    EXPECT_LE(std::abs(v.at("camera.offset_x")), 0.1);
    EXPECT_GE(v.at("rock.half_z"), 0.02);
    EXPECT_LE(v.at("rock.half_z"), 0.055);
    EXPECT_NEAR(v.at("rock.x"), 0.6, 0.03);
    ++kinds[s.servo_kind];
    if (s.servo_kind == "mhtg-lowering") {
      ASSERT_EQ(s.world.injections.size(), 1u);
      const auto& offset = s.world.injections[0].offset;
      EXPECT_NEAR(offset[2] / offset[1], 0.04 / 0.05, 1e-12);  // along one motion
      EXPECT_EQ(s.world.injections[0].action, "MOVE-HAND-TO-GRASP");
      EXPECT_EQ(s.world.injections[0].motion, 1);
    } else if (s.servo_kind == "mhtg-wrist-roll") {
      EXPECT_GE(v.at("rock.half_x"), 0.07);  // a long rock whose narrow side just fits
      EXPECT_GE(v.at("rock.half_y"), 0.06);
      EXPECT_LE(std::abs(v.at("camera.offset_x")), 0.01);
      EXPECT_GE(std::abs(s.world.injections[0].offset[5]), 0.03);  // a few degrees
      EXPECT_LE(std::abs(s.world.injections[0].offset[5]), 0.1);
    } else {
      EXPECT_EQ(s.servo_kind, "none");
      EXPECT_TRUE(s.world.injections.empty());
    }
  }
  EXPECT_EQ(kinds.size(), 3u);
  for (const auto& [kind, count] : kinds) EXPECT_GT(count, 80) << kind;  // 25%, 45%, 30%
}

// Trial 0 of `config` set up as moa-left-touch: a 6 x 5 x 6 cm rock at (0.6, 0), the head 6 cm
// off along +y, so the left finger lands on the rock.
campaign::DiscoverySample LeftTouchSample(const campaign::CampaignConfig& config) {
  campaign::DiscoverySample sample = campaign::SampleDiscoveryTrial(config, 0);
  std::map<std::string, double>& v = sample.world.values;
  v["rock.x"] = 0.6;
  v["rock.y"] = 0;
  v["rock.yaw"] = 0;
  v["rock.half_x"] = 0.03;
  v["rock.half_y"] = 0.025;
  v["rock.half_z"] = 0.03;
  v["camera.offset_x"] = 0;
  v["camera.offset_y"] = 0.06;
  v["camera.offset_z"] = 0;
  for (const char* axis : {"x", "y", "z"}) v[std::string("camera.rotation_") + axis] = 0;
  return sample;
}

TEST_F(OutcomeDiscoveryTest, ForcedLeftTouchIsLabelledAndIdentified) {
  // moa-left-touch: the head 6 cm off along +y, so the left finger lands on the rock
  campaign::CampaignConfig config = Config(1);
  config.injections.clear();
  const campaign::DiscoverySample sample = LeftTouchSample(config);
  const campaign::DiscoveryRecord r =
      campaign::RunDiscoveryTrial(config, sample, MEND_TEST_DATA_DIR, *knowledge_, Model());
  ASSERT_EQ(r.kind, "action-failed") << r.observation.failure << r.fault;
  EXPECT_EQ(r.observation.label.outcome, "LEFT-TOUCH") << r.observation.label.description;
  ASSERT_TRUE(r.observation.moa.has_value());
  EXPECT_EQ(r.observation.moa->identified, "LEFT-TOUCH") << r.observation.moa->why;
  // every test of the model was read in the failure state, in model order
  ASSERT_EQ(r.observation.tests.size(), Model().tests.size());
  for (std::size_t i = 0; i < Model().tests.size(); ++i) {
    EXPECT_EQ(r.observation.tests[i].test, Model().tests[i].name);
  }
  EXPECT_TRUE(r.observation.tests[0].read() && r.observation.tests[0].value);  // HAND-ON-OBJECT
}

TEST_F(OutcomeDiscoveryTest, ReadingsMoaAndTheChainSeeTheSameFailureState) {
  // moa-left-touch with the background servo and pot errors of discover-mhtg.toml: every
  // information-gathering action starts from the failure state with the same error draws, so
  // MOA's own run of a test reads what the discovery read
  for (uint64_t seed : {1, 2, 3}) {
    campaign::CampaignConfig config = Config(seed);
    config.injections.clear();
    const campaign::DiscoverySample sample = LeftTouchSample(config);
    const campaign::DiscoveryRecord r = campaign::RunDiscoveryTrial(
        config, sample, MEND_TEST_DATA_DIR, *knowledge_, Model(), {}, models_);
    ASSERT_EQ(r.kind, "action-failed") << r.observation.failure << r.fault;
    ASSERT_TRUE(r.observation.moa.has_value());
    int compared = 0;
    for (const campaign::MoaTestValue& run : r.observation.moa->tests_run) {
      for (const campaign::TestValue& read : r.observation.tests) {
        if (read.test != run.test || run.status != "read") continue;
        EXPECT_EQ(read.value, run.value)
            << "seed " << seed << " " << run.test << ": " << read.detail;
        ++compared;
      }
    }
    EXPECT_GT(compared, 0);
    ASSERT_TRUE(r.observation.chain.has_value());
    EXPECT_FALSE(r.observation.chain->explanation.empty());
    ASSERT_TRUE(r.observation.chain->moa.has_value()) << r.observation.chain->why;
    EXPECT_EQ(r.observation.chain->moa->identified, r.observation.moa->identified);
    // and the trial went on under the chain's decision: LEFT-TOUCH's SEARCH-LEFT, the grasp,
    // the lift (no later failure asked for aid, and the truth saw the rock lifted)
    EXPECT_EQ(r.observation.chain->decision, "patched") << r.observation.chain->why;
    EXPECT_FALSE(r.observation.chain->recovery_asked_for_aid)
        << ::testing::PrintToString(r.observation.chain->follow_up);
    EXPECT_TRUE(r.observation.chain->lifted) << "seed " << seed;
  }
}

TEST_F(OutcomeDiscoveryTest, CampaignIsDeterministicAndIndependentOfTheThreads) {
  campaign::DiscoveryOptions options;
  options.config = Config(5);
  options.config.trials = 3;
  options.data_dir = MEND_TEST_DATA_DIR;
  options.jobs = 1;
  int reports = 0;
  options.progress = [&](int done, int total) {
    EXPECT_EQ(total, 3);
    EXPECT_EQ(done, ++reports);
  };
  const campaign::DiscoveryCampaign one = campaign::RunDiscovery(options, *knowledge_, Model());
  EXPECT_EQ(reports, 3);
  options.progress = {};
  const campaign::DiscoveryCampaign again = campaign::RunDiscovery(options, *knowledge_, Model());
  options.jobs = 2;
  const campaign::DiscoveryCampaign two = campaign::RunDiscovery(options, *knowledge_, Model());
  ASSERT_EQ(one.records.size(), 3u);
  ASSERT_EQ(two.records.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(one.records[i].sample.index, i);
    EXPECT_EQ(Fingerprint(one.records[i]), Fingerprint(again.records[i]));
    EXPECT_EQ(Fingerprint(one.records[i]), Fingerprint(two.records[i]));
  }
}

//----------------------------------------------------------------------------------------------
// Tables on synthetic records

TEST(DiscoveryTablesTest, DerivedEntryRule) {
  EXPECT_EQ(campaign::DeriveEntry({20, 20}), 1);
  EXPECT_EQ(campaign::DeriveEntry({19, 20}), 1);  // 0.95 exactly
  EXPECT_EQ(campaign::DeriveEntry({18, 20}), 0);
  EXPECT_EQ(campaign::DeriveEntry({10, 20}), 0);
  EXPECT_EQ(campaign::DeriveEntry({2, 20}), 0);
  EXPECT_EQ(campaign::DeriveEntry({1, 20}), -1);  // 0.05 exactly
  EXPECT_EQ(campaign::DeriveEntry({0, 7}), -1);
  EXPECT_EQ(campaign::DeriveEntry({0, 0}), std::nullopt);
}

// A record of a failure labelled `label`, with tests A and B read as given, MOA saying `moa`.
campaign::DiscoveryRecord Synthetic(int index, const std::string& label, bool a, bool b,
                                    const std::string& moa) {
  campaign::DiscoveryRecord r;
  r.sample.index = index;
  r.kind = "action-failed";
  r.observation.kind = campaign::DiscoveryObservation::Kind::kActionFailed;
  r.observation.labelled = true;
  r.observation.label.outcome = label;
  r.observation.label.description = label == "uncatalogued" ? "rock knocked over: tilted 40 deg" : "";
  r.observation.tests = {{"A", false, "read", a, ""}, {"B", true, "read", b, ""}};
  r.observation.moa = campaign::MoaValue{moa.empty() ? "anomaly" : "identified", moa, {}, ""};
  return r;
}

TEST(DiscoveryTablesTest, TabulatesFrequenciesMatricesContradictionsAndAccuracy) {
  recovery::OutcomeModel model;
  model.name = "TOY";
  model.action = "MOVE-HAND-TO-GRASP";
  model.outcomes = {"X", "Y"};
  model.tests = {{"A", recovery::OutcomeTest::Kind::kFeedback, 0, {1, -1}, {}, {}},
                 {"B", recovery::OutcomeTest::Kind::kAcquire, 1, {0, 1}, {}, {}}};
  model.recoveries = {{"X", {}, false, {}}, {"Y", {{"SEARCH-LEFT", {"rock"}, {}}}, false, {}}};
  std::vector<campaign::DiscoveryRecord> records;
  for (int i = 0; i < 20; ++i) records.push_back(Synthetic(i, "X", true, i < 10, "X"));
  for (int i = 20; i < 29; ++i) records.push_back(Synthetic(i, "Y", i == 20, false, "Y"));
  records.push_back(Synthetic(29, "Y", false, false, "X|Y"));  // a set: Y's recovery is not X's
  records.push_back(Synthetic(30, "uncatalogued", true, true, "X"));
  campaign::DiscoveryRecord quiet;
  quiet.sample.index = 31;
  quiet.kind = "no-failure";
  records.push_back(quiet);
  const campaign::DiscoveryTables t = campaign::TabulateDiscovery(records, model);
  EXPECT_EQ(t.frequencies.at("X"), 20);
  EXPECT_EQ(t.frequencies.at("Y"), 10);
  EXPECT_EQ(t.frequencies.at("uncatalogued"), 1);
  EXPECT_EQ(t.frequencies.at("no-failure"), 1);
  EXPECT_EQ(t.empirical[0][0].true_count, 20);
  EXPECT_EQ(t.empirical[0][1].true_count, 1);  // A true once in Y: contradicts -1
  EXPECT_EQ(t.derived[0][0], 1);
  EXPECT_EQ(t.derived[0][1], 0);   // 1/10 > 0.05
  EXPECT_EQ(t.derived[1][0], 0);   // 10/20
  EXPECT_EQ(t.derived[1][1], -1);  // never true in Y: contradicts 1
  ASSERT_EQ(t.contradictions.size(), 2u);
  EXPECT_EQ(t.contradictions[0].test, "A");
  EXPECT_EQ(t.contradictions[0].outcome, "Y");
  EXPECT_THAT(t.contradictions[0].trials, ElementsAre(20));
  EXPECT_EQ(t.contradictions[1].test, "B");
  EXPECT_EQ(t.contradictions[1].n, 10);
  EXPECT_DOUBLE_EQ(t.contradictions[1].empirical_fraction, 0.0);
  ASSERT_EQ(t.uncatalogued.size(), 1u);
  EXPECT_EQ(t.uncatalogued[0].kind, "rock knocked over");
  EXPECT_EQ(t.moa_cases, 30);
  EXPECT_EQ(t.moa_correct, 29);
  EXPECT_EQ(t.moa_same_recovery, 29);
  EXPECT_EQ(t.confusion.at("Y").at("X|Y"), 1);
  EXPECT_EQ(t.confusion.at("uncatalogued").at("X"), 1);
  // derived: A is 1/0 and B is 0/-1: no test separates X and Y
  EXPECT_FALSE(t.min_tests.sufficient);
  EXPECT_TRUE(t.shipped_min_tests.sufficient);
  EXPECT_THAT(t.shipped_min_tests.tests, ElementsAre("A"));
}

TEST(DiscoveryTablesTest, AllFailuresAnomalyRecallAndChainCountUncataloguedStates) {
  recovery::OutcomeModel model;
  model.name = "TOY";
  model.action = "MOVE-HAND-TO-GRASP";
  model.outcomes = {"X", "Y"};
  model.tests = {{"A", recovery::OutcomeTest::Kind::kFeedback, 0, {1, -1}, {}, {}},
                 {"B", recovery::OutcomeTest::Kind::kAcquire, 1, {0, 1}, {}, {}}};
  std::vector<campaign::DiscoveryRecord> records;
  for (int i = 0; i < 8; ++i) records.push_back(Synthetic(i, "X", true, false, i < 7 ? "X" : "Y"));
  // four uncatalogued states: MOA calls one an anomaly, two X, one ambiguous
  records.push_back(Synthetic(8, "uncatalogued", true, true, ""));
  records.push_back(Synthetic(9, "uncatalogued", true, true, "X"));
  records.push_back(Synthetic(10, "uncatalogued", true, true, "X"));
  records.push_back(Synthetic(11, "uncatalogued", true, true, "X|Y"));
  records.back().observation.moa->result = "ambiguous";
  // the chain: right on 0..5 (X), reached no MOA on 6 and 7, an anomaly on 8, X on 9
  for (int i = 0; i < 10; ++i) {
    campaign::ChainValue chain;
    if (i != 6 && i != 7) {
      chain.moa = campaign::MoaValue{i == 8 ? "anomaly" : "identified", i == 8 ? "" : "X", {}, ""};
    }
    records[i].observation.chain = chain;
  }
  const campaign::DiscoveryTables t = campaign::TabulateDiscovery(records, model);
  EXPECT_EQ(t.moa_cases, 8);
  EXPECT_EQ(t.moa_correct, 7);
  EXPECT_EQ(t.all_cases, 12);
  EXPECT_EQ(t.all_correct, 8);  // 7 catalogued, and the one anomaly
  EXPECT_DOUBLE_EQ(t.moa_accuracy_all(), 8.0 / 12);
  EXPECT_EQ(t.uncatalogued_cases, 4);
  EXPECT_EQ(t.anomaly_reported, 1);
  EXPECT_DOUBLE_EQ(t.anomaly_recall(), 0.25);
  EXPECT_EQ(t.chain_cases, 10);
  EXPECT_EQ(t.chain_reached_moa, 8);
  EXPECT_EQ(t.chain_correct, 7);  // 0..5, and the anomaly on 8; X on uncatalogued 9 is wrong
}

// An outcome the model knows MEND cannot recover (RECOVERY HUMAN-AID, a named uncatalogued
// state) is an anomaly report when the truth is uncatalogued, and a mistake when it is not.
TEST(DiscoveryTablesTest, IdentifyingAHumanAidOutcomeReportsAnAnomaly) {
  recovery::OutcomeModel model;
  model.name = "TOY";
  model.action = "MOVE-HAND-TO-GRASP";
  model.outcomes = {"X", "LONG"};
  model.tests = {{"A", recovery::OutcomeTest::Kind::kFeedback, 0, {1, 0}, {}, {}},
                 {"B", recovery::OutcomeTest::Kind::kAcquire, 1, {0, 1}, {}, {}}};
  std::vector<campaign::DiscoveryRecord> records;
  records.push_back(Synthetic(0, "uncatalogued", true, true, "LONG"));
  records.back().observation.moa->human_aid = true;
  records.push_back(Synthetic(1, "uncatalogued", true, true, "X"));
  records.push_back(Synthetic(2, "X", true, true, "LONG"));
  records.back().observation.moa->human_aid = true;
  const campaign::DiscoveryTables t = campaign::TabulateDiscovery(records, model);
  EXPECT_EQ(t.uncatalogued_cases, 2);
  EXPECT_EQ(t.anomaly_reported, 1);
  EXPECT_EQ(t.anomaly_reported_by_moa, 1);
  EXPECT_EQ(t.moa_cases, 1);
  EXPECT_EQ(t.moa_correct, 0);  // X taken for LONG
  EXPECT_EQ(t.all_correct, 1);
  campaign::ChainValue chain;
  chain.moa = *records[0].observation.moa;
  EXPECT_TRUE(chain.reported_anomaly());
}

// Thesis 5.2.5's second kind of anomaly: MOA takes the state for a catalogued outcome and the
// recovery of that outcome fails. An uncatalogued state is reported when MOA eliminates
// everything, or when the chain's recovery (of an outcome, or of a SIMPLE reason) then asks
// for human aid; not when it spends the budget or ends without asking.
TEST(DiscoveryTablesTest, AnUncataloguedStateIsReportedByMoaOrByTheRecoveryThatFollows) {
  recovery::OutcomeModel model;
  model.name = "TOY";
  model.action = "MOVE-HAND-TO-GRASP";
  model.outcomes = {"X", "Y"};
  model.tests = {{"A", recovery::OutcomeTest::Kind::kFeedback, 0, {1, -1}, {}, {}}};
  const campaign::MoaValue x{"identified", "X", {}, ""};
  std::vector<campaign::DiscoveryRecord> records;
  auto add = [&](const std::string& label, std::optional<campaign::MoaValue> chain_moa,
                 const std::string& decision, bool asked_later) {
    records.push_back(Synthetic(static_cast<int>(records.size()), label, true, true, "X"));
    campaign::ChainValue chain;
    chain.moa = chain_moa;
    chain.decision = decision;
    chain.recovery_asked_for_aid = asked_later;
    records.back().observation.chain = chain;
  };
  add("uncatalogued", x, "patched", true);                // 0: X's recovery asked for aid
  add("uncatalogued", std::nullopt, "patched", true);     // 1: SIMPLE, then aid
  add("uncatalogued", x, "patched", false);               // 2: X's recovery spent the budget
  add("uncatalogued", std::nullopt, "human_aid", false);  // 3: aid asked for at once
  add("X", x, "patched", true);                           // 4: right, whatever followed
  add("Y", x, "patched", true);                           // 5: wrong, whatever followed
  const campaign::DiscoveryTables t = campaign::TabulateDiscovery(records, model);
  EXPECT_EQ(t.uncatalogued_cases, 4);
  // MOA-centred: the direct MOA said X on all four; only 0 was X's recovery asking for aid
  EXPECT_EQ(t.anomaly_reported_by_moa, 0);
  EXPECT_EQ(t.anomaly_reported_by_recovery, 1);
  EXPECT_EQ(t.anomaly_reported, 1);
  EXPECT_EQ(t.all_cases, 6);
  EXPECT_EQ(t.all_correct, 2);  // 0 and 4
  // the chain: 0, 1 and 3 reported, 4 right
  EXPECT_EQ(t.chain_anomalies_reported, 3);
  EXPECT_EQ(t.chain_correct, 4);
  EXPECT_EQ(t.chain_reached_moa, 4);
}

TEST(DiscoveryTablesTest, UncataloguedKindIsTheFirstClauseWithoutNumbers) {
  EXPECT_EQ(campaign::UncataloguedKind("rock knocked over: tilted 82 deg; contacts ..."),
            "rock knocked over");
  EXPECT_EQ(campaign::UncataloguedKind("rock pushed away 38 mm during the move; contacts"),
            "rock pushed away");
  EXPECT_EQ(campaign::UncataloguedKind("palm on the rock outside the fingers; contacts"),
            "palm on the rock outside the fingers");
  EXPECT_EQ(campaign::UncataloguedKind(""), "uncatalogued");
}

}  // namespace
}  // namespace mend::campaign
