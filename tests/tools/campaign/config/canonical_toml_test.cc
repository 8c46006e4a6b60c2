// Tests for tools/campaign/config/canonical_toml.cc.
#include "tools/campaign/config/canonical_toml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/tools/campaign/config/config_test_util.h"
#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {
namespace {

using config_test::Parse;

// A config with every kind of setting, numbers that need all 17 digits among them.
CampaignConfig RichConfig() {
  CampaignConfig c;
  c.name = "rich \"one\"\\";
  c.trials = 7;
  c.seed = 9223372036854775807u;
  c.policies = {"mend", "fra"};
  c.scene = "/tmp/a scene.xml";
  c.rock_yaw = Distribution::Uniform(-1.5707963267948966, 1.5707963267948966);
  c.half_x = Distribution::Uniform(0.1 + 0.2 - 0.3 + 0.018, 0.04);
  c.mass = Distribution::Fixed(3);
  Distribution clipped = Distribution::Normal(0, 0.003);
  clipped.lo = -0.008;
  clipped.hi = 0.008;
  Distribution mixture;
  mixture.kind = Distribution::Kind::kMixture;
  mixture.weights = {0.1, 0.2, 0.7};
  mixture.components = {clipped, Distribution::Fixed(-0.06), Distribution::Uniform(1e-5, 2e-5)};
  c.camera_offset[0] = mixture;
  c.pot_offset[7] = Distribution::Normal(-0.0, 1e-300);
  c.servo_probability = 1.0 / 3;
  c.servo_sigma = {0.0004, 0, 0, 0, 0, 0.001};
  ServoInjection lowering;
  lowering.name = "lowering";
  lowering.action = "MOVE-HAND-TO-GRASP";
  lowering.motion = 1;
  lowering.probability = 0.45;
  lowering.group = "mhtg";
  lowering.scale = Distribution::Uniform(0.5, 1.5);
  lowering.direction = {0, 0.05, 0.04, 0, 0, 0};
  c.injections.push_back(lowering);
  ServoInjection roll;
  roll.name = "roll";
  roll.action = "MOVE-HAND-TO-GRASP";
  roll.joints[5] = mixture;
  roll.overrides["rock.half_x"] = Distribution::Uniform(0.064, 0.075);
  roll.overrides["camera.offset_y"] = Distribution::Fixed(0);
  c.injections.push_back(roll);
  ServoInjection wide;  // a world variant
  wide.name = "wide";
  wide.probability = 0.1;
  wide.overrides["rock.half_y"] = Distribution::Fixed(0.08);
  c.injections.push_back(wide);
  c.clutter_probability = 0.1;
  c.sweep = Sweep{"rock.x", {0.5, 0.6000000000000001}};
  return c;
}

TEST(CanonicalTomlTest, ParsingItGivesTheConfigBack) {
  const CampaignConfig c = RichConfig();
  const std::string text = CanonicalToml(c);
  const CampaignConfig back = Parse(text);
  config_test::ExpectSameSettings(c, back);
  EXPECT_EQ(CanonicalToml(back), text);
}

TEST(CanonicalTomlTest, WritesEveryKeyInAFixedOrder) {
  const std::string text = CanonicalToml(CampaignConfig{});
  EXPECT_THAT(text, ::testing::HasSubstr("[campaign]\nname = \"\"\ntrials = 300\nseed = 1\n"
                                         "policies = [\"none\", \"retry\", \"replan\", \"fra\", "
                                         "\"moa\", \"mend\"]\nbudget = 3\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("[rock]\nx = 0.6\ny = 0.0\nyaw = 0.0\nhalf_x = 0.03\n"
                                         "half_y = 0.025\nhalf_z = 0.03\n"
                                         "# mass: not set (the model's)\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("sigma = { waist = 0.0, shoulder = 0.0, boom = 0.0, "
                                         "wrist_roll = 0.0, wrist_pitch = 0.0, hand_roll = 0.0 }"));
  EXPECT_THAT(CanonicalToml(RichConfig()),
              ::testing::HasSubstr("offset_x = { mixture = [{ weight = 0.1, normal = [0.0, "
                                   "0.003], clip = [-0.008, 0.008] }, { weight = 0.2, fixed = "
                                   "-0.06 }, { weight = 0.7, uniform = [1e-05, 2e-05] }] }\n"));
}

TEST(CanonicalTomlTest, LayoutAndCommentsDoNotChangeIt) {
  const CampaignConfig a = Parse(R"(
# a comment
[rock]
half_x = 0.05     # m
mass = { fixed = 2 }
[campaign]
trials = 30
policies = ["mend"]
[[servo.injection]]
name = "x"
action = "A"
scale = { uniform = [5e-1, 1.5] }
direction = [0, 0.05, 0.04, 0, 0, 0]
overrides = { rock = { half_y = 0.04 } }
)");
  const CampaignConfig b = Parse(R"([campaign]
policies = [ "mend" ]
trials = 30
[rock]
mass = 2.0
half_x = 0.050
[servo]
[[servo.injection]]
direction = { boom = 0.04, shoulder = 0.05 }
overrides = { "rock.half_y" = { fixed = 0.04 } }
scale.uniform = [0.5, 1.5]
action = "A"
name = "x"
)");
  EXPECT_EQ(CanonicalToml(a), CanonicalToml(b));
}

}  // namespace
}  // namespace mend::campaign
