// Helpers of the campaign config tests: parse a text, get its messages, compare two configs.
#ifndef MEND_TESTS_TOOLS_CAMPAIGN_CONFIG_TEST_UTIL_H_
#define MEND_TESTS_TOOLS_CAMPAIGN_CONFIG_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign::config_test {

// The messages of parsing `text` as t.toml (empty when it parses).
inline std::vector<std::string> Errors(const std::string& text) {
  std::vector<ConfigError> errors;
  const std::optional<CampaignConfig> config = ParseCampaignConfig(text, "t.toml", &errors);
  EXPECT_EQ(config.has_value(), errors.empty());
  std::vector<std::string> messages;
  for (const ConfigError& error : errors) messages.push_back(error.ToString());
  return messages;
}

// The config `text` gives as t.toml; each error fails the test.
inline CampaignConfig Parse(const std::string& text) {
  std::vector<ConfigError> errors;
  std::optional<CampaignConfig> config = ParseCampaignConfig(text, "t.toml", &errors);
  for (const ConfigError& error : errors) ADD_FAILURE() << error.ToString();
  return config.value_or(CampaignConfig{});
}

// Every setting of `a` and `b` equal (the file's path and lines aside).
inline void ExpectSameSettings(const CampaignConfig& a, const CampaignConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.policies, b.policies);
  EXPECT_EQ(a.budget, b.budget);
  EXPECT_EQ(a.retry_limit, b.retry_limit);
  EXPECT_EQ(a.trial_sim_limit_s, b.trial_sim_limit_s);
  EXPECT_EQ(a.trial_wall_limit_s, b.trial_wall_limit_s);
  EXPECT_EQ(a.jobs, b.jobs);
  EXPECT_EQ(a.plan, b.plan);
  EXPECT_EQ(a.rock, b.rock);
  EXPECT_EQ(a.station, b.station);
  EXPECT_EQ(a.scene, b.scene);
  for (const std::string& key : DistributionKeys()) {
    EXPECT_EQ(GetDistribution(a, key), GetDistribution(b, key)) << key;
  }
  EXPECT_EQ(a.wedged_probability, b.wedged_probability);
  EXPECT_EQ(a.servo_probability, b.servo_probability);
  EXPECT_EQ(a.servo_sigma, b.servo_sigma);
  ASSERT_EQ(a.injections.size(), b.injections.size());
  for (std::size_t i = 0; i < a.injections.size(); ++i) {
    const ServoInjection &x = a.injections[i], &y = b.injections[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.action, y.action);
    EXPECT_EQ(x.motion, y.motion);
    EXPECT_EQ(x.probability, y.probability);
    EXPECT_EQ(x.joints, y.joints);
    EXPECT_EQ(x.scale, y.scale);
    EXPECT_EQ(x.direction, y.direction);
    EXPECT_EQ(x.group, y.group);
    EXPECT_EQ(x.overrides, y.overrides);
  }
  EXPECT_EQ(a.clutter_probability, b.clutter_probability);
  EXPECT_EQ(a.touch_sigma, b.touch_sigma);
  EXPECT_EQ(a.station_survey_sigma, b.station_survey_sigma);
  EXPECT_EQ(a.image_sigma, b.image_sigma);
  ASSERT_EQ(a.sweep.has_value(), b.sweep.has_value());
  if (a.sweep) {
    EXPECT_EQ(a.sweep->key, b.sweep->key);
    EXPECT_EQ(a.sweep->values, b.sweep->values);
  }
}

}  // namespace mend::campaign::config_test

#endif  // MEND_TESTS_TOOLS_CAMPAIGN_CONFIG_TEST_UTIL_H_
