// Tests for tools/campaign/config/campaign_config.cc.
#include "tools/campaign/config/campaign_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/tools/campaign/config/config_test_util.h"
#include "tools/campaign/config/canonical_toml.h"

namespace mend::campaign {
namespace {

using config_test::Errors;
using config_test::Parse;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

//----------------------------------------------------------------------------------------------
// what a good file gives

TEST(CampaignConfigTest, AnEmptyFileGivesTheDefaults) {
  const CampaignConfig c = Parse("");
  EXPECT_EQ(c.name, "t");  // the file's stem
  EXPECT_EQ(c.path, "t.toml");
  EXPECT_EQ(c.trials, 300);
  EXPECT_EQ(c.seed, 1u);
  EXPECT_THAT(c.policies, ElementsAre("none", "retry", "replan", "fra", "moa", "mend"));
  EXPECT_EQ(c.plan, "PICKUP");
  EXPECT_EQ(c.rock_x, Distribution::Fixed(0.6));
  EXPECT_FALSE(c.mass.has_value());
  EXPECT_TRUE(c.injections.empty());
  EXPECT_FALSE(c.sweep.has_value());
}

TEST(CampaignConfigTest, ReadsEverySection) {
  const CampaignConfig c = Parse(R"(
[campaign]
name = "x"
trials = 30
seed = 9223372036854775807
policies = ["mend", "none"]
budget = 5
retry_limit = 1
jobs = 4
[task]
plan = "COLLECT"
rock = "ROCK2"
station = "STATION2"
scene = "mjcf/collect.xml"
[rock]
x = 0.5
half_x = { uniform = [0.018, 0.04] }
mass = 2
friction = { normal = [1, 0.1], clip = [0.5, 1.5] }
wedged_probability = 0.25
[camera]
offset_y = { mixture = [ { weight = 0.7, fixed = 0 }, { weight = 0.3, uniform = [0.02, 0.04] } ] }
[potentiometer]
finger_right = { normal = [0, 0.0002] }
[servo]
probability = 0.5
sigma = { shoulder = 0.001 }
[clutter]
probability = 0.1
x = 0.4
[sweep]
key = "camera.offset_x"
values = [0, 0.02, 0.04]
)");
  EXPECT_EQ(c.name, "x");
  EXPECT_EQ(c.trials, 30);
  EXPECT_EQ(c.seed, 9223372036854775807u);
  EXPECT_THAT(c.policies, ElementsAre("mend", "none"));
  EXPECT_EQ(c.budget, 5);
  EXPECT_EQ(c.retry_limit, 1);
  EXPECT_EQ(c.jobs, 4);
  EXPECT_EQ(c.plan, "COLLECT");
  EXPECT_EQ(c.rock, "ROCK2");
  EXPECT_EQ(c.station, "STATION2");
  EXPECT_EQ(c.scene, "mjcf/collect.xml");
  EXPECT_EQ(c.rock_x, Distribution::Fixed(0.5));
  EXPECT_EQ(c.half_x, Distribution::Uniform(0.018, 0.04));
  EXPECT_EQ(c.half_y, Distribution::Fixed(0.025));  // a default kept
  EXPECT_EQ(c.mass, Distribution::Fixed(2));
  ASSERT_TRUE(c.friction.has_value());
  EXPECT_EQ(c.friction->ToString(), "N(1, 0.1) in [0.5, 1.5]");
  EXPECT_EQ(c.wedged_probability, 0.25);
  EXPECT_EQ(c.camera_offset[1].ToString(), "70% 0 + 30% U(0.02, 0.04)");
  EXPECT_EQ(c.pot_offset[7], Distribution::Normal(0, 0.0002));
  EXPECT_EQ(c.servo_probability, 0.5);
  EXPECT_THAT(c.servo_sigma, ElementsAre(0, 0.001, 0, 0, 0, 0));
  EXPECT_EQ(c.clutter_probability, 0.1);
  EXPECT_EQ(c.clutter_x, Distribution::Fixed(0.4));
  ASSERT_TRUE(c.sweep.has_value());
  EXPECT_EQ(c.sweep->key, "camera.offset_x");
  EXPECT_THAT(c.sweep->values, ElementsAre(0, 0.02, 0.04));
  EXPECT_EQ(c.key_lines.at("rock.half_x"), 17);
  EXPECT_EQ(c.key_lines.at("sweep"), 31);
}

//----------------------------------------------------------------------------------------------
// errors: the exact message and line of each kind

TEST(CampaignConfigErrorTest, ToStringNamesFileLineAndKey) {
  EXPECT_EQ((ConfigError{"a.toml", 3, "rock.x", "m"}).ToString(), "a.toml:3: error: rock.x: m");
  EXPECT_EQ((ConfigError{"a.toml", 3, "", "m"}).ToString(), "a.toml:3: error: m");
  EXPECT_EQ((ConfigError{"a.toml", 0, "", "m"}).ToString(), "a.toml: error: m");
}

TEST(CampaignConfigErrorTest, SyntaxError) {
  EXPECT_THAT(Errors("[campaign]\ntrials = \n"),
              ElementsAre("t.toml:2: error: Error while parsing key-value pair: expected value, "
                          "saw '\\n'"));
  EXPECT_THAT(Errors("[rock\n"),
              ElementsAre("t.toml:1: error: Error while parsing table header: expected ']', "
                          "saw '\\n'"));
}

TEST(CampaignConfigErrorTest, MissingFile) {
  std::vector<ConfigError> errors;
  EXPECT_FALSE(LoadCampaignConfig("/nonexistent/x.toml", &errors).has_value());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].ToString(),
            "/nonexistent/x.toml: error: cannot read the file: No such file or directory");
  errors.clear();
  const std::string dir = std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns";
  EXPECT_FALSE(LoadCampaignConfig(dir, &errors).has_value());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].ToString(), dir + ": error: cannot read the file: it is a directory");
}

TEST(CampaignConfigErrorTest, CrOnlyCrlfAndByteOrderMarkAreAccepted) {
  for (const std::string& text :
       {std::string("[campaign]\rname = \"cr\"\rtrials = 3\r"),
        std::string("\xef\xbb\xbf[campaign]\r\nname = \"bom\"\r\ntrials = 3\r\n")}) {
    std::vector<ConfigError> errors;
    const std::optional<CampaignConfig> config = ParseCampaignConfig(text, "t.toml", &errors);
    ASSERT_TRUE(config.has_value()) << (errors.empty() ? "" : errors[0].ToString());
    EXPECT_EQ(config->trials, 3);
  }
}

TEST(CampaignConfigErrorTest, ControlBytesAndLongKeysAreEscapedAndCut) {
  const std::string key(100000, 'k');
  const std::vector<std::string> long_key = Errors("[campaign]\n" + key + " = 1\n");
  ASSERT_EQ(long_key.size(), 1u);
  EXPECT_THAT(long_key[0], ::testing::StartsWith("t.toml:2: error: 'campaign." +
                                                 std::string(55, 'k') + "...': unknown key"));
  EXPECT_LT(long_key[0].size(), 400u);
  // a key holding ESC (written \u001b, which TOML allows) is shown escaped
  EXPECT_THAT(
      Errors("[campaign]\n\"\\u001b[2J\" = 2\n"),
      ElementsAre(::testing::StartsWith(R"(t.toml:2: error: campaign.\x1b[2J: unknown key)")));
}

TEST(CampaignConfigErrorTest, DeepDottedKeysAndTableHeadersAreErrorsNotStackOverflows) {
  std::string dotted = "a", header = "[a";
  for (int i = 0; i < 200000; ++i) dotted += ".a", header += ".a";
  EXPECT_THAT(Errors("[campaign]\n" + dotted + " = 1\n"),
              ElementsAre("t.toml:2: error: keys nest more than 64 levels deep on this line"));
  EXPECT_THAT(Errors("# c\n" + header + "]\n"),
              ElementsAre("t.toml:2: error: keys nest more than 64 levels deep on this line"));
  std::string tables;
  for (int i = 0; i < 1100; ++i) tables += "[t" + std::to_string(i) + "]\n";
  EXPECT_THAT(
      Errors(tables),
      ElementsAre("t.toml:1025: error: more than 1024 tables ([...] headers) in one config"));
}

TEST(CampaignConfigErrorTest, NumbersDatesAndDotsInStringsAreNotKeyLevels) {
  std::string values;
  for (int i = 0; i < 200; ++i) values += (i ? ", 0." : "0.") + std::to_string(i + 1);
  std::string quoted = "\"";
  for (int i = 0; i < 200; ++i) quoted += "a.";
  quoted += "\"";
  // each line is well within the limits: what toml++ says next is about the keys, not nesting
  const std::vector<std::string> errors = Errors("[sweep]\nkey = \"camera.offset_x\"\nvalues = [" +
                                                 values + "]\n" + "# " + quoted + "\n");
  for (const std::string& e : errors) EXPECT_THAT(e, Not(HasSubstr("levels deep"))) << e;
}

TEST(CampaignConfigErrorTest, AConfigAboveTheSizeLimitIsRefused) {
  std::vector<ConfigError> errors;
  EXPECT_FALSE(ParseCampaignConfig(std::string((1 << 20) + 1, '#'), "t.toml", &errors).has_value());
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].ToString(),
            "t.toml: error: the file is larger than the limit of 1048576 bytes (1 MiB)");
}

TEST(CampaignConfigErrorTest, WrongTypes) {
  EXPECT_THAT(Errors("[campaign]\ntrials = \"many\"\nseed = 1.5\nname = 3\n"),
              ElementsAre("t.toml:2: error: campaign.trials: expected an integer, got a string",
                          "t.toml:3: error: campaign.seed: expected an integer, got a "
                          "floating-point number",
                          "t.toml:4: error: campaign.name: expected a string, got an integer"));
  EXPECT_THAT(Errors("[rock]\nx = \"near\"\nwedged_probability = true\n"),
              ElementsAre("t.toml:2: error: rock.x: expected a distribution (a number, or a table "
                          "such as { uniform = [a, b] }), got a string",
                          "t.toml:3: error: rock.wedged_probability: expected a number, got a "
                          "boolean"));
  EXPECT_THAT(Errors("rock = 1\n"),
              ElementsAre("t.toml:1: error: rock: expected a table ([rock]), got an integer"));
  EXPECT_THAT(Errors("[servo.injection]\nname = \"a\"\n"),
              ElementsAre("t.toml:1: error: servo.injection: expected [[servo.injection]] "
                          "tables, got a table"));
}

TEST(CampaignConfigErrorTest, IntegersOutOfRange) {
  EXPECT_THAT(Errors("[campaign]\ntrials = 0\nseed = -1\nbudget = 101\njobs = 2000\n"),
              ElementsAre("t.toml:2: error: campaign.trials: got 0; must be in 1..10000000",
                          "t.toml:3: error: campaign.seed: got -1; must be in "
                          "0..9223372036854775807",
                          "t.toml:4: error: campaign.budget: got 101; must be in 0..100",
                          "t.toml:5: error: campaign.jobs: got 2000; must be in 0..1024"));
}

TEST(CampaignConfigErrorTest, BadPoliciesAndTask) {
  // the names themselves are checked after parsing (trial/campaign_policies.h)
  EXPECT_THAT(Errors("[campaign]\npolicies = [\"none\", \"mnd\", 3, \"none\", \"perfect\"]\n"),
              ElementsAre("t.toml:2: error: campaign.policies[2]: expected a policy name, got an "
                          "integer",
                          "t.toml:2: error: campaign.policies[3]: policy 'none' is listed twice"));
  EXPECT_THAT(Errors("[campaign]\npolicies = []\n"),
              ElementsAre("t.toml:2: error: campaign.policies: needs at least one policy"));
  EXPECT_THAT(Errors("[task]\nplan = \"PIKCUP\"\nrock = \"\"\n"),
              ElementsAre("t.toml:2: error: task.plan: unknown plan 'PIKCUP'; did you mean "
                          "'PICKUP'?",
                          "t.toml:3: error: task.rock: must not be empty"));
  EXPECT_THAT(Errors("[task]\nplan = \"FETCH\"\n"),
              ElementsAre("t.toml:2: error: task.plan: unknown plan 'FETCH'; expected one of "
                          "PICKUP, COLLECT"));
}

TEST(CampaignConfigTest, AnOutcomeModelFileIsHeldAbsoluteFromTheConfigsFolder) {
  std::vector<ConfigError> errors;
  const auto config = ParseCampaignConfig("[campaign]\noutcome_model = \"../models/learned.kb\"\n",
                                          "/data/configs/c.toml", &errors);
  ASSERT_TRUE(config.has_value());
  EXPECT_EQ(config->outcome_model, "/data/models/learned.kb");
  // the canonical form names it, and reading that back anywhere gives the same file
  const std::string canonical = CanonicalToml(*config);
  EXPECT_THAT(canonical, HasSubstr("outcome_model = \"/data/models/learned.kb\"\n"));
  const auto again = ParseCampaignConfig(canonical, "/elsewhere/config.toml", &errors);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->outcome_model, "/data/models/learned.kb");
  // without the key: the shipped models, and the canonical form has no such line
  EXPECT_EQ(Parse("").outcome_model, "");
  EXPECT_THAT(CanonicalToml(Parse("")), Not(HasSubstr("outcome_model")));
  EXPECT_THAT(Errors("[campaign]\noutcome_model = \"\"\n"),
              ElementsAre("t.toml:2: error: campaign.outcome_model: must not be empty (leave it "
                          "out for the shipped outcome models)"));
}

TEST(CampaignConfigErrorTest, GroupsAndNames) {
  EXPECT_THAT(Errors("[[servo.injection]]\nname = \"a\"\naction = \"A\"\nwaist = 1\n"
                     "group = \"g\"\nprobability = 0.6\n"
                     "[[servo.injection]]\nname = \"a\"\naction = \"A\"\nwaist = 1\n"
                     "group = \"g\"\nprobability = 0.5\n"),
              ElementsAre("t.toml:8: error: servo.injection[1].name: the name 'a' is taken by "
                          "servo.injection[0]",
                          "t.toml:12: error: servo.injection[1].probability: the probabilities of "
                          "group 'g' sum to 1.1 here; at most 1"));
}

TEST(CampaignConfigErrorTest, BadSweeps) {
  EXPECT_THAT(Errors("[sweep]\nkey = \"rock.halfx\"\nvalues = [0.01]\n"),
              ElementsAre("t.toml:2: error: sweep.key: unknown distribution key 'rock.halfx'; "
                          "did you mean 'rock.half_x'?"));
  EXPECT_THAT(Errors("[sweep]\nkey = \"rock.half_x\"\nvalues = [0.01, 0.3]\n"),
              ElementsAre("t.toml:3: error: sweep.values[1]: got 0.3; a half extent must be in "
                          "(0, 0.2] m"));
  EXPECT_THAT(Errors("[sweep]\nvalues = []\n"),
              ElementsAre("t.toml:1: error: sweep.key: missing: the distribution to sweep, e.g. "
                          "\"camera.offset_x\"",
                          "t.toml:2: error: sweep.values: expected a non-empty array of numbers"));
  EXPECT_THAT(Errors("[sweep]\nkey = \"rock.x\"\n"),
              ElementsAre("t.toml:1: error: sweep.values: missing: the values to sweep, e.g. [0, "
                          "0.02, 0.04]"));
}

TEST(CampaignConfigErrorTest, EveryErrorOfTheFileInLineOrder) {
  EXPECT_THAT(Errors("[campaign]\ntrials = 0\n[rock]\nhalf_x = 0.5\n[campagin]\n"
                     "[servo]\nprobability = 2\n"),
              ElementsAre("t.toml:2: error: campaign.trials: got 0; must be in 1..10000000",
                          "t.toml:4: error: rock.half_x: got 0.5; a half extent must be in (0, "
                          "0.2] m",
                          "t.toml:5: error: campagin: unknown table; did you mean 'campaign'?",
                          "t.toml:7: error: servo.probability: got 2; a probability must be in "
                          "[0, 1]"));
}

//----------------------------------------------------------------------------------------------
// the shipped configs

std::vector<std::filesystem::path> ShippedConfigs() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = std::filesystem::path(MEND_TEST_DATA_DIR) / "bench/campaigns";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ShippedCampaignConfigTest, EveryOneParsesAndSurvivesTheRoundTrip) {
  const std::vector<std::filesystem::path> files = ShippedConfigs();
  EXPECT_GE(files.size(), 3u);
  for (const std::filesystem::path& file : files) {
    std::vector<ConfigError> errors;
    const std::optional<CampaignConfig> config = LoadCampaignConfig(file.string(), &errors);
    for (const ConfigError& error : errors) ADD_FAILURE() << error.ToString();
    ASSERT_TRUE(config.has_value()) << file;
    EXPECT_EQ(config->name, file.stem().string());
    const CampaignConfig back = Parse(CanonicalToml(*config));
    config_test::ExpectSameSettings(*config, back);
  }
}

CampaignConfig Shipped(const std::string& name) {
  std::vector<ConfigError> errors;
  const std::optional<CampaignConfig> config = LoadCampaignConfig(
      std::string(MEND_TEST_DATA_DIR) + "/bench/campaigns/" + name + ".toml", &errors);
  for (const ConfigError& error : errors) ADD_FAILURE() << error.ToString();
  return config.value_or(CampaignConfig{});
}

TEST(ShippedCampaignConfigTest, SmokeAndStandardRunEveryPolicy) {
  const CampaignConfig smoke = Shipped("smoke"), standard = Shipped("standard");
  EXPECT_EQ(smoke.trials, 30);
  EXPECT_EQ(standard.trials, 300);
  EXPECT_THAT(smoke.policies, ElementsAre("none", "retry", "replan", "fra", "moa", "mend"));
  // and the upper bound told the truth, beside them (tools/campaign/README.md)
  EXPECT_THAT(standard.policies,
              ElementsAre("none", "retry", "replan", "fra", "moa", "mend", "oracle"));
  for (const CampaignConfig* c : {&smoke, &standard}) {
    EXPECT_EQ(c->plan, "PICKUP");
    EXPECT_EQ(c->rock, "ROCK1");
  }
}

TEST(ShippedCampaignConfigTest, DiscoverMhtgIsTheDiscoverySampler) {
  // the constants of SampleDiscoveryTrial and DiscoveryTrialConfig
  // (tools/campaign/discovery/outcome_discovery.cc)
  const CampaignConfig c = Shipped("discover-mhtg");
  EXPECT_THAT(c.policies, ElementsAre("mend"));
  EXPECT_EQ(c.rock_x, Distribution::Uniform(0.57, 0.63));
  EXPECT_EQ(c.rock_yaw, Distribution::Uniform(-M_PI / 2, M_PI / 2));
  EXPECT_EQ(c.half_x, Distribution::Uniform(0.018, 0.04));
  EXPECT_EQ(c.half_z, Distribution::Uniform(0.02, 0.055));
  EXPECT_EQ(c.camera_offset[0], Distribution::Uniform(-0.01, 0.01));
  EXPECT_EQ(c.camera_offset[2], Distribution::Uniform(-0.005, 0.005));
  EXPECT_EQ(c.servo_probability, 1);
  EXPECT_THAT(c.servo_sigma, ElementsAre(0.0004, 0.0004, 0.0004, 0.001, 0.001, 0.001));
  EXPECT_EQ(c.pot_offset[0], Distribution::Normal(0, 0.0002));
  EXPECT_EQ(c.pot_offset[5], Distribution::Normal(0, 0.0005));
  ASSERT_EQ(c.injections.size(), 3u);
  const ServoInjection &camera = c.injections[0], &lowering = c.injections[1],
                       &roll = c.injections[2];
  EXPECT_EQ(camera.probability, 0.6);
  EXPECT_EQ(camera.overrides.at("camera.offset_x"), Distribution::Uniform(-0.1, 0.1));
  EXPECT_EQ(lowering.probability, 0.45);
  EXPECT_EQ(lowering.motion, 1);
  EXPECT_EQ(lowering.scale, Distribution::Uniform(0.5, 1.5));
  EXPECT_THAT(lowering.direction, ElementsAre(0, 0.05, 0.04, 0, 0, 0));
  EXPECT_EQ(roll.probability, 0.3);
  EXPECT_EQ(roll.group, lowering.group);
  ASSERT_TRUE(roll.joints[5].has_value());
  // a wrist servo error of a few degrees on a rock that just fits the hand (DOUBLE-TOUCH)
  EXPECT_EQ(roll.joints[5]->ToString(), "50% U(-0.1, -0.03) + 50% U(0.03, 0.1)");
  EXPECT_EQ(roll.overrides.at("rock.half_x"), Distribution::Uniform(0.07, 0.08));
  EXPECT_EQ(roll.overrides.at("rock.half_y"), Distribution::Uniform(0.06, 0.064));
  EXPECT_EQ(roll.overrides.at("camera.offset_y"), Distribution::Uniform(-0.01, 0.01));
}

}  // namespace
}  // namespace mend::campaign

namespace mend::campaign {
namespace {

TEST(CampaignConfigNoiseTest, NegativeNoiseIsRefusedWithItsLine) {
  const std::vector<std::string> errors = config_test::Errors("[noise]\ntouch_sigma = -0.1\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_THAT(errors[0], ::testing::HasSubstr("t.toml:2"));
  EXPECT_THAT(errors[0], ::testing::HasSubstr("noise.touch_sigma"));
}

}  // namespace
}  // namespace mend::campaign
