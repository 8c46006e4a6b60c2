// Tests for tools/campaign/trial/campaign_policies.cc: a config's policy names against the
// registry, oracle and its own [policies.NAME].
#include "tools/campaign/trial/campaign_policies.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mend::campaign {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

CampaignConfig Parsed(const std::string& text) {
  std::vector<ConfigError> errors;
  std::optional<CampaignConfig> config = ParseCampaignConfig(text, "t.toml", &errors);
  EXPECT_TRUE(config.has_value()) << (errors.empty() ? "" : errors.front().ToString());
  return config.value_or(CampaignConfig{});
}

std::vector<std::string> Texts(const std::vector<ConfigError>& errors) {
  std::vector<std::string> out;
  for (const ConfigError& e : errors) out.push_back(e.ToString());
  return out;
}

TEST(CampaignPoliciesTest, TheRegisteredOnesThenOracleThenTheConfigs) {
  const CampaignConfig config = Parsed(
      "[policies.my-llm]\ncommand = [\"python3\", \"p.py\"]\n[policies.bt]\ncommand = "
      "[\"bt\"]\n");
  EXPECT_THAT(CampaignPolicyNames(config),
              ElementsAre("none", "retry", "replan", "fra", "moa", "mend", "moa-bayes",
                          "mend-bayes", "retry-fra", "oracle", "my-llm", "bt"));
}

TEST(CampaignPoliciesTest, UnknownNamesWithDidYouMeanAndTheList) {
  const CampaignConfig config = Parsed(
      "[campaign]\npolicies = [\"none\", \"mnd\",\n  \"perfect\", \"my-llm\"]\n"
      "[policies.my-llm]\ncommand = [\"x\"]\n");
  EXPECT_THAT(Texts(CheckCampaignPolicies(config)),
              ElementsAre("t.toml:2: error: campaign.policies[1]: unknown policy 'mnd'; did you "
                          "mean 'mend'?; expected one of none, retry, replan, fra, moa, mend, "
                          "moa-bayes, mend-bayes, retry-fra, oracle, my-llm",
                          "t.toml:3: error: campaign.policies[2]: unknown policy 'perfect'; "
                          "expected one of none, retry, replan, fra, moa, mend, moa-bayes, "
                          "mend-bayes, retry-fra, oracle, my-llm"));
  EXPECT_THAT(CheckCampaignPolicies(Parsed("[campaign]\npolicies = [\"oracle\", \"retry-fra\"]\n")),
              IsEmpty());
}

TEST(CampaignPoliciesTest, AnExternalPolicyMayNotTakeABuiltInsName) {
  const CampaignConfig config =
      Parsed("[policies.oracle]\ncommand = [\"x\"]\n\n[policies.mend]\ncommand = [\"y\"]\n");
  EXPECT_THAT(Texts(CheckCampaignPolicies(config)),
              ElementsAre("t.toml:1: error: policies.oracle: 'oracle' is a built-in policy's "
                          "name; choose another",
                          "t.toml:4: error: policies.mend: 'mend' is a built-in policy's name; "
                          "choose another"));
}

}  // namespace
}  // namespace mend::campaign
