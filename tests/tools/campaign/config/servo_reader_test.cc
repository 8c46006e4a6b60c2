// Tests for tools/campaign/config/servo_reader.cc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/tools/campaign/config/config_test_util.h"
#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {
namespace {

using config_test::Errors;
using config_test::Parse;
using ::testing::ElementsAre;

TEST(ServoReaderTest, ReadsInjections) {
  const CampaignConfig c = Parse(R"([servo]
sigma = [0.0004, 0.0004, 0.0004, 0.001, 0.001, 0.001]
[[servo.injection]]
name = "mhtg-lowering"
action = "MOVE-HAND-TO-GRASP"
motion = 1
group = "mhtg"
probability = 0.45
scale = { uniform = [0.5, 1.5] }
direction = { shoulder = 0.05, boom = 0.04 }
[[servo.injection]]
name = "mhtg-hand-roll"
action = "MOVE-HAND-TO-GRASP"
motion = 1
group = "mhtg"
probability = 0.3
hand_roll = { uniform = [2.0, 2.8] }
overrides = { "rock.half_x" = { uniform = [0.064, 0.075] }, camera = { offset_x = 0 } }
[[servo.injection]]
name = "wide-rock"
probability = 0.1
overrides = { "rock.half_y" = 0.08 }
)");
  EXPECT_THAT(c.servo_sigma, ElementsAre(0.0004, 0.0004, 0.0004, 0.001, 0.001, 0.001));
  ASSERT_EQ(c.injections.size(), 3u);
  const ServoInjection& lowering = c.injections[0];
  EXPECT_EQ(lowering.name, "mhtg-lowering");
  EXPECT_EQ(lowering.action, "MOVE-HAND-TO-GRASP");
  EXPECT_EQ(lowering.motion, 1);
  EXPECT_EQ(lowering.group, "mhtg");
  EXPECT_EQ(lowering.probability, 0.45);
  EXPECT_EQ(lowering.scale, Distribution::Uniform(0.5, 1.5));
  EXPECT_THAT(lowering.direction, ElementsAre(0, 0.05, 0.04, 0, 0, 0));
  EXPECT_EQ(lowering.line, 3);
  const ServoInjection& roll = c.injections[1];
  EXPECT_FALSE(roll.scale.has_value());
  EXPECT_FALSE(roll.joints[0].has_value());
  EXPECT_EQ(roll.joints[5], Distribution::Uniform(2.0, 2.8));
  ASSERT_EQ(roll.overrides.size(), 2u);
  EXPECT_EQ(roll.overrides.at("rock.half_x"), Distribution::Uniform(0.064, 0.075));
  EXPECT_EQ(roll.overrides.at("camera.offset_x"), Distribution::Fixed(0));
  const ServoInjection& wide = c.injections[2];  // a world variant
  EXPECT_EQ(wide.action, "");
  EXPECT_EQ(wide.overrides.at("rock.half_y"), Distribution::Fixed(0.08));
}

TEST(ServoReaderTest, BadServoSigma) {
  EXPECT_THAT(Errors("[servo]\nsigma = [0.1, 0.1]\n"),
              ElementsAre("t.toml:2: error: servo.sigma: expected 6 numbers (waist, shoulder, "
                          "boom, wrist_roll, wrist_pitch, hand_roll), got 2"));
  EXPECT_THAT(Errors("[servo]\nsigma = { wasit = 0.1 }\n"),
              ElementsAre("t.toml:2: error: servo.sigma.wasit: unknown key; did you mean "
                          "'waist'?"));
  EXPECT_THAT(Errors("[servo]\nsigma = 0.1\n"),
              ElementsAre("t.toml:2: error: servo.sigma: expected a table such as { waist = "
                          "0.001 } or an array of 6 numbers, got a floating-point number"));
}

TEST(ServoReaderTest, BadInjections) {
  EXPECT_THAT(Errors("[[servo.injection]]\nmotion = 1\nwaist = 0.04\n"),
              ElementsAre("t.toml:1: error: servo.injection[0].name: missing: every injection "
                          "needs a name (for records and reports)",
                          "t.toml:1: error: servo.injection[0].action: missing: the action whose "
                          "motion the error hits, e.g. \"MOVE-HAND-TO-GRASP\""));
  EXPECT_THAT(Errors("[[servo.injection]]\nname = \"a\"\n"),
              ElementsAre("t.toml:1: error: servo.injection[0]: injects nothing: give joint "
                          "distributions (waist, ...), scale with direction, or overrides"));
  EXPECT_THAT(Errors("[[servo.injection]]\nname = \"a\"\naction = \"A\"\nwaist = 1\n"
                     "scale = 1\ndirection = { boom = 1 }\n"),
              ElementsAre("t.toml:5: error: servo.injection[0].scale: give either joint "
                          "distributions (waist, shoulder, ...) or scale with direction, not "
                          "both"));
  EXPECT_THAT(Errors("[[servo.injection]]\nname = \"a\"\naction = \"A\"\nscale = 1\n"
                     "[[servo.injection]]\nname = \"b\"\naction = \"A\"\n"
                     "direction = { boom = 1 }\n"),
              ElementsAre("t.toml:4: error: servo.injection[0].scale: a scale needs a direction, "
                          "e.g. direction = { shoulder = 0.05, boom = 0.04 }",
                          "t.toml:8: error: servo.injection[1].direction: a direction needs a "
                          "scale, e.g. scale = { uniform = [0.5, 1.5] }"));
  EXPECT_THAT(Errors("[[servo.injection]]\nname = \"a\"\naction = \"A\"\nwaist = 1\n"
                     "probability = 2\nmotion = -1\n"),
              ElementsAre("t.toml:5: error: servo.injection[0].probability: got 2; a probability "
                          "must be in [0, 1]",
                          "t.toml:6: error: servo.injection[0].motion: got -1; must be in "
                          "0..1000"));
}

TEST(ServoReaderTest, BadOverrides) {
  EXPECT_THAT(
      Errors("[[servo.injection]]\nname = \"a\"\n"
             "overrides = { \"rock.halfx\" = 0.05, \"rock.half_y\" = 0.5, \"hand.x\" = 1, "
             "rock = { half_z = { uniform = [0.1, 0.3] } } }\n"
             "[[servo.injection]]\nname = \"b\"\noverrides = 3\n"),
      ElementsAre("t.toml:3: error: servo.injection[0].overrides.rock.halfx: unknown "
                  "distribution key 'rock.halfx'; did you mean 'rock.half_x'?",
                  "t.toml:3: error: servo.injection[0].overrides.rock.half_y: got 0.5; a half "
                  "extent must be in (0, 0.2] m",
                  "t.toml:3: error: servo.injection[0].overrides.hand.x: unknown distribution "
                  "key 'hand.x'; expected a key such as \"rock.half_x\" or \"camera.offset_x\"",
                  "t.toml:3: error: servo.injection[0].overrides.rock.half_z: U(0.1, 0.3) can "
                  "draw 0.3; a half extent must be in (0, 0.2] m",
                  "t.toml:6: error: servo.injection[1].overrides: expected a table such as { "
                  "\"rock.half_x\" = { uniform = [0.07, 0.09] } }, got an integer"));
  EXPECT_THAT(Errors("[[servo.injection]]\nname = \"a\"\n"
                     "overrides = { \"rock.half_x\" = 0.05, rock = { half_x = 0.06 } }\n"),
              ElementsAre("t.toml:3: error: servo.injection[0].overrides.rock.half_x: overridden "
                          "twice"));
}

}  // namespace
}  // namespace mend::campaign
