// Tests for tools/campaign/config/config_reader.cc.
#include "tools/campaign/config/config_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/tools/campaign/config/config_test_util.h"
#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {
namespace {

using config_test::Errors;
using ::testing::ElementsAre;

TEST(ConfigReaderTest, RangesSayWhatTheyRequire) {
  EXPECT_EQ((ValueRange{0, 0.2, true, "a half extent", "m"}).Requirement(),
            "a half extent must be in (0, 0.2] m");
  EXPECT_EQ((ValueRange{0, 1, false, "a probability", ""}).Requirement(),
            "a probability must be in [0, 1]");
  EXPECT_EQ((ValueRange{0, HUGE_VAL, false, "", ""}).Requirement(), "must be >= 0");
  EXPECT_TRUE((ValueRange{0, 0.2, true, "", ""}).Contains(0.2));
  EXPECT_FALSE((ValueRange{0, 0.2, true, "", ""}).Contains(0));
  EXPECT_TRUE(ValueRange{}.Contains(-1e300));
}

// The rest read through ParseCampaignConfig: each kind of error of a value, with its exact
// message and line.

TEST(ConfigReaderTest, UnknownKeysSuggestTheNearest) {
  EXPECT_THAT(Errors("[rock]\nhalf_xx = 0.03\n"),
              ElementsAre("t.toml:2: error: rock.half_xx: unknown key; did you mean 'half_x'?"));
  EXPECT_THAT(Errors("[rokc]\n"),
              ElementsAre("t.toml:1: error: rokc: unknown table; did you mean 'rock'?"));
  EXPECT_THAT(Errors("[task]\ncolour = 1\n"),
              ElementsAre("t.toml:2: error: task.colour: unknown key; [task] takes plan, rock, "
                          "station, scene"));
  EXPECT_THAT(Errors("[rock]\nx = { unifrom = [0, 1] }\n"),
              ElementsAre("t.toml:2: error: rock.x: a distribution needs one of fixed, uniform, "
                          "normal, mixture",
                          "t.toml:2: error: rock.x.unifrom: unknown key; did you mean 'uniform'?"));
  EXPECT_THAT(Errors("[[servo.injection]]\nname = \"a\"\naction = \"A\"\nwasit = 1\n"),
              ElementsAre("t.toml:4: error: servo.injection[0].wasit: unknown key; did you mean "
                          "'waist'?"));
}

TEST(ConfigReaderTest, PhysicalRanges) {
  EXPECT_THAT(
      Errors("[rock]\nhalf_x = 0.3\nhalf_y = 0\nhalf_z = { uniform = [0.01, 0.25] }\n"
             "mass = 60\nfriction = { normal = [1, 0.2] }\nwedged_probability = 1.5\n"),
      ElementsAre(
          "t.toml:2: error: rock.half_x: got 0.3; a half extent must be in (0, 0.2] m",
          "t.toml:3: error: rock.half_y: got 0; a half extent must be in (0, 0.2] m",
          "t.toml:4: error: rock.half_z: U(0.01, 0.25) can draw 0.25; a half extent must be in "
          "(0, 0.2] m",
          "t.toml:5: error: rock.mass: got 60; a mass must be in (0, 50] kg",
          "t.toml:6: error: rock.friction: N(1, 0.2) is unbounded; a friction coefficient must "
          "be in (0, 5] (add clip = [lo, hi])",
          "t.toml:7: error: rock.wedged_probability: got 1.5; a probability must be in [0, 1]"));
  EXPECT_THAT(Errors("[clutter]\nprobability = -0.1\n[servo]\nsigma = { waist = -0.1 }\n"),
              ElementsAre("t.toml:2: error: clutter.probability: got -0.1; a probability must "
                          "be in [0, 1]",
                          "t.toml:4: error: servo.sigma.waist: got -0.1; a servo sigma must be "
                          ">= 0"));
  EXPECT_THAT(Errors("[rock]\nmass = { mixture = [ { weight = 0.5, fixed = 1 }, "
                     "{ weight = 0.5, fixed = 0 } ] }\n"),
              ElementsAre("t.toml:2: error: rock.mass: 50% 1 + 50% 0 can draw 0; a mass must be "
                          "in (0, 50] kg"));
}

TEST(ConfigReaderTest, NotFiniteNumbers) {
  EXPECT_THAT(Errors("[rock]\nx = nan\ny = { uniform = [0, inf] }\n[servo]\n"
                     "probability = -inf\n"),
              ElementsAre("t.toml:2: error: rock.x: expected a finite number, got nan",
                          "t.toml:3: error: rock.y.uniform: expected a finite number, got inf",
                          "t.toml:5: error: servo.probability: expected a finite number, got "
                          "-inf"));
}

TEST(ConfigReaderTest, BadDistributions) {
  EXPECT_THAT(Errors("[rock]\nx = {}\ny = { uniform = [1, 2], normal = [0, 1] }\n"
                     "yaw = { uniform = [2, 1] }\n"),
              ElementsAre("t.toml:2: error: rock.x: a distribution needs one of fixed, uniform, "
                          "normal, mixture",
                          "t.toml:3: error: rock.y: a distribution takes one of fixed, uniform, "
                          "normal, mixture, not both 'uniform' and 'normal'",
                          "t.toml:4: error: rock.yaw.uniform: expected min <= max, got [2, 1]"));
  EXPECT_THAT(Errors("[camera]\noffset_x = { uniform = [1] }\noffset_y = { normal = [0, -1] }\n"
                     "offset_z = { uniform = [0, 1], clip = [0, 1] }\n"
                     "rotation_x = { normal = [0, 1], clip = [1, 0] }\n"),
              ElementsAre("t.toml:2: error: camera.offset_x.uniform: expected [min, max], an "
                          "array of two numbers",
                          "t.toml:3: error: camera.offset_y.normal: the sigma must be >= 0, got -1",
                          "t.toml:4: error: camera.offset_z.clip: clip applies to a normal "
                          "distribution only",
                          "t.toml:5: error: camera.rotation_x.clip: expected lo <= hi, got [1, "
                          "0]"));
}

TEST(ConfigReaderTest, BadMixtures) {
  EXPECT_THAT(
      Errors("[camera]\n"
             "offset_x = { mixture = [ { weight = 0.5, fixed = 0 }, { weight = 0.25, fixed = 1 } "
             "] }\n"
             "offset_y = { mixture = [ { fixed = 0 }, { weight = 0, fixed = 1 }, 3 ] }\n"
             "offset_z = { mixture = [ { weight = 1, mixture = [] } ] }\n"
             "rotation_x = { mixture = [] }\n"),
      ElementsAre("t.toml:2: error: camera.offset_x.mixture: the weights sum to 0.75, not 1",
                  "t.toml:3: error: camera.offset_y.mixture[0]: a mixture component needs a "
                  "weight",
                  "t.toml:3: error: camera.offset_y.mixture[1].weight: got 0; a weight must be > "
                  "0",
                  "t.toml:3: error: camera.offset_y.mixture[2]: expected a component such as { "
                  "weight = 0.5, fixed = 0 }, got an integer",
                  "t.toml:4: error: camera.offset_z.mixture[0].mixture: a mixture component "
                  "cannot be a mixture",
                  "t.toml:5: error: camera.rotation_x.mixture: expected a non-empty array of "
                  "components such as { weight = 0.5, uniform = [a, b] }"));
}

}  // namespace
}  // namespace mend::campaign
