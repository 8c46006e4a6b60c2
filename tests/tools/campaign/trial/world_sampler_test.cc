// Tests for tools/campaign/trial/world_sampler.cc: what a sampled world gives the trial.
#include "tools/campaign/trial/world_sampler.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/tools/campaign/config/config_test_util.h"
#include "tools/campaign/config/canonical_toml.h"

namespace mend::campaign {
namespace {

using config_test::Parse;

TEST(CampaignConfigNoiseTest, NoiseLevelsReachTheTrialAndRoundTrip) {
  const CampaignConfig c = Parse(R"(
[noise]
touch_sigma = 0.2
station_survey_sigma = { uniform = [0.001, 0.004] }
image_sigma = 3
)");
  ASSERT_TRUE(c.touch_sigma.has_value());
  ASSERT_TRUE(c.station_survey_sigma.has_value());
  const WorldSample sample = SampleWorld(c, 3);
  const sim::TrialConfig trial = TrialConfigFor(c, sample, "/data");
  EXPECT_EQ(trial.arm_errors.touch_sigma, 0.2);
  EXPECT_GE(trial.station_survey.sigma, 0.001);
  EXPECT_LT(trial.station_survey.sigma, 0.004);
  EXPECT_EQ(trial.eye.noise_sigma, 3);
  config_test::ExpectSameSettings(c, Parse(CanonicalToml(c)));
  // absent: the sensors' defaults, and no [noise] in the canonical form
  const CampaignConfig plain = Parse("");
  const sim::TrialConfig defaults = TrialConfigFor(plain, SampleWorld(plain, 3), "/data");
  EXPECT_EQ(defaults.arm_errors.touch_sigma, sim::ErrorConfig{}.touch_sigma);
  EXPECT_EQ(defaults.station_survey.sigma, sim::StationSurveyConfig{}.sigma);
  EXPECT_EQ(defaults.eye.noise_sigma, sim::EyeConfig{}.noise_sigma);
  EXPECT_EQ(CanonicalToml(plain).find("[noise]"), std::string::npos);
}

}  // namespace
}  // namespace mend::campaign
