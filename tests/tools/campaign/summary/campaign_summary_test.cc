// Tests for tools/campaign/summary/campaign_summary.cc.
#include "tools/campaign/summary/campaign_summary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/io/json_lines.h"

namespace mend::campaign {
namespace {

using nlohmann::json;

// A record of `policy` on `trial` with the keys the summary reads.
json Record(int trial, const std::string& policy, bool success, json failures = json::array()) {
  return {{"trial", trial},
          {"policy", policy},
          {"success", success},
          {"false_success", false},
          {"status", success ? "success" : "aborted"},
          {"actions", 4 + trial},
          {"vision_calls", 1},
          {"info_actions", trial % 2},
          {"sim_time_s", 0.5 * trial},
          {"failures", failures}};
}

json Failure(const std::string& outcome, const std::string& cause) {
  return {{"action", "GRASP"},
          {"trigger", "SATURATION"},
          {"true_causes", json::array({cause})},
          {"diagnosis_correct", nullptr},
          {"identified_outcome", outcome},
          {"true_outcome", outcome}};
}

CampaignConfig Config(const std::vector<std::string>& policies) {
  CampaignConfig config;
  config.name = "t";
  config.policies = policies;
  return config;
}

// summary.json of a campaign that MEND ran (tests/tools/campaign/summary/data/smoke-3: the first
// 3 trials of smoke.toml, summarised by Summarise as it was before it streamed) is the same text
TEST(CampaignSummaryTest, TheSummaryOfRealRecordsIsUnchangedToTheByte) {
  const std::string dir = std::string(MEND_TEST_DATA) + "/smoke-3";
  std::vector<ConfigError> errors;
  const std::optional<CampaignConfig> config = LoadCampaignConfig(dir + "/config.toml", &errors);
  ASSERT_TRUE(config) << errors.size();
  std::ifstream summary_file(dir + "/summary.json");
  json expected = json::parse(summary_file);
  expected.erase("provenance");  // FinishCampaign adds it
  const std::vector<json> records = ReadJsonLines(dir + "/results.jsonl", false);
  ASSERT_EQ(records.size(), 18u);
  EXPECT_EQ(Summarise(*config, records).dump(2), expected.dump(2));
}

TEST(CampaignSummaryTest, CountsAndMeansPerPolicy) {
  SummaryAccumulator summary(Config({"none", "mend"}));
  // json::array: a one-element brace list is an array under GCC but the element under Clang
  summary.Add(Record(0, "none", false, json::array({Failure("IN-GRASP", "SERVO-ERROR@GRASP")})));
  summary.Add(Record(0, "mend", true));
  summary.Add(Record(1, "none", true));
  summary.Add(Record(1, "mend", true));
  summary.Add(Record(1, "someone-else", true));  // not a policy of the config: counted only
  const json s = summary.Finish();
  EXPECT_EQ(s["records"], 5);
  EXPECT_EQ(s["trials"], 2);
  EXPECT_EQ(s["per_policy"]["none"]["trials"], 2);
  EXPECT_EQ(s["per_policy"]["none"]["successes"], 1);
  EXPECT_EQ(s["per_policy"]["none"]["mean_actions"], 4.5);
  EXPECT_EQ(s["per_policy"]["none"]["status_counts"], json({{"aborted", 1}, {"success", 1}}));
  EXPECT_EQ(s["per_policy"]["mend"]["successes"], 2);
  EXPECT_EQ(s["first_failure_causes"], json({{"SERVO-ERROR@GRASP", 1}}));
  EXPECT_EQ(s["first_failure_triggers"], json({{"GRASP: SATURATION", 1}}));
  EXPECT_EQ(s["trials_without_failure"], 1);
  EXPECT_EQ(s["moa_confusion"]["policy"], "mend");
  EXPECT_EQ(s["paired"]["mend_vs_none"]["a_only"], 1);
  EXPECT_EQ(s["paired"]["mend_vs_none"]["both"], 1);
}

TEST(CampaignSummaryTest, PairsRecordsOfTheSameTrialWhenSomeAreMissing) {
  // trial 1 has no record of b (a shard cut short, say): a's trial 2 pairs with b's trial 2,
  // not with b's second record
  const std::vector<json> records = {Record(0, "a", true), Record(0, "b", false),
                                     Record(1, "a", false), Record(2, "a", true),
                                     Record(2, "b", true)};
  const json pair = Summarise(Config({"a", "b"}), records)["paired"]["b_vs_a"];
  EXPECT_EQ(pair["a"], "b");
  EXPECT_EQ(pair["both"], 1);    // trial 2
  EXPECT_EQ(pair["b_only"], 1);  // trial 0: only policy a (the pair's b) succeeded
  EXPECT_EQ(pair["a_only"], 0);  // by position, a's trial 1 would meet b's trial 2 here
  EXPECT_EQ(pair["neither"], 0);
}

TEST(CampaignSummaryTest, FinishMayBeCalledBeforeTheLastRecord) {
  SummaryAccumulator summary(Config({"a", "b"}));
  summary.Add(Record(0, "a", true));
  summary.Add(Record(0, "b", true));
  const json first = summary.Finish();  // the trial being read is paired too
  EXPECT_EQ(first["paired"]["b_vs_a"]["both"], 1);
  EXPECT_EQ(summary.Finish(), first);
  summary.Add(Record(3, "a", false));
  summary.Add(Record(3, "b", false));
  const json second = summary.Finish();
  EXPECT_EQ(second["trials"], 2);
  EXPECT_EQ(second["paired"]["b_vs_a"]["neither"], 1);
  EXPECT_EQ(second["paired"]["b_vs_a"]["both"], 1);
}

TEST(CampaignSummaryTest, SweepCountsEachTrialAtItsValue) {
  CampaignConfig config = Config({"a"});
  config.sweep = Sweep{"camera.offset_x", {0.0, 0.02}};
  std::vector<json> records;
  for (int t = 0; t < 5; ++t) records.push_back(Record(t, "a", t < 2));
  const json points = Summarise(config, records)["sweep"]["per_policy"]["a"];
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0]["trials"], 3);  // trials 0, 2, 4
  EXPECT_EQ(points[0]["successes"], 1);
  EXPECT_EQ(points[1]["trials"], 2);  // trials 1, 3
  EXPECT_EQ(points[1]["successes"], 1);
}

}  // namespace
}  // namespace mend::campaign
