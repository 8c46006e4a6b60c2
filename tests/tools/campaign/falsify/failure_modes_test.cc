// Tests for tools/campaign/falsify/failure_modes.h: counterexamples split by signature and by
// where they lie, each mode's region named by the keys that define it.
#include "tools/campaign/falsify/failure_modes.h"

#include <gtest/gtest.h>

namespace mend::campaign {
namespace {

nlohmann::json Failed(const std::string& action, const std::string& cause) {
  return {{"status", "budget_exhausted"},
          {"false_success", false},
          {"failures",
           {{{"action", action},
             {"trigger", "SATURATION"},
             {"true_causes", {cause}},
             {"true_outcome", nullptr}}}}};
}

TEST(FailureModesTest, SplitsBySignatureThenByRegionAndNamesTheDefiningKeys) {
  CampaignConfig config;
  config.friction = Distribution::Normal(0.62, 0.1);
  config.rock_x = Distribution::Normal(0.6, 0.01);
  const LatentSpace space = LatentSpace::Of(config);
  const int friction = [&] {
    for (int d = 0; d < space.dims(); ++d)
      if (space.Key(d) == "rock.friction") return d;
    return -1;
  }();
  const int x = [&] {
    for (int d = 0; d < space.dims(); ++d)
      if (space.Key(d) == "rock.x") return d;
    return -1;
  }();
  ASSERT_GE(friction, 0);
  ASSERT_GE(x, 0);
  std::vector<SearchedTrial> trials;
  const auto add = [&](double zf, double zx, const nlohmann::json& record, bool cx) {
    Latent z(space.dims(), 0.1 * static_cast<double>(trials.size() % 3) - 0.1);
    z[friction] = zf;
    z[x] = zx;
    trials.push_back({static_cast<int>(trials.size()), z, record, cx});
  };
  // a slide-out mode at low friction (4 trials), two separate clusters of a servo mode
  for (double zf : {-3.0, -3.2, -2.9, -3.1})
    add(zf, 0.3, Failed("LIFT(ROCK1)", "SLIDE-OUT@LIFT"), true);
  for (double zx : {2.5, 2.7}) add(0.2, zx, Failed("MHTG", "SERVO-ERROR@MHTG"), true);
  for (double zx : {-2.6, -2.4}) add(0.2, zx, Failed("MHTG", "SERVO-ERROR@MHTG"), true);
  add(-3.0, 0.0, Failed("LIFT(ROCK1)", "SLIDE-OUT@LIFT"), false);  // not a counterexample
  const std::vector<FailureMode> modes = ClusterFailureModes(config, space, trials);
  ASSERT_EQ(modes.size(), 3u);
  EXPECT_EQ(modes[0].id, "mode-1");
  EXPECT_EQ(modes[0].members.size(), 4u);
  EXPECT_EQ(modes[0].signature["true_causes"][0], "SLIDE-OUT@LIFT");
  ASSERT_EQ(modes[0].region.size(), 1u);
  EXPECT_EQ(modes[0].region[0].key, "rock.friction");
  EXPECT_NEAR(modes[0].region[0].lo, 0.62 - 0.32, 1e-12);
  EXPECT_NEAR(modes[0].region[0].hi, 0.62 - 0.29, 1e-12);
  EXPECT_EQ(modes[0].representative, 2);  // z_f = -2.9: the most probable world of the four
  for (int m : {1, 2}) {
    EXPECT_EQ(modes[m].members.size(), 2u);
    ASSERT_EQ(modes[m].region.size(), 1u);
    EXPECT_EQ(modes[m].region[0].key, "rock.x");
  }
  EXPECT_GT(modes[1].region[0].lo, 0.6);  // the first of the two found first: high x
  EXPECT_LT(modes[2].region[0].hi, 0.6);
}

TEST(FailureModesTest, BranchesNameWhatAYesNoOrGroupDrawDecides) {
  CampaignConfig config;
  config.wedged_probability = 0.1;
  ServoInjection a;
  a.name = "a";
  a.group = "g";
  a.probability = 0.2;
  ServoInjection b = a;
  b.name = "b";
  config.injections = {a, b};
  EXPECT_EQ(BranchOf(config, "rock.wedged", 0.05), "wedged");
  EXPECT_EQ(BranchOf(config, "rock.wedged", 0.5), "not wedged");
  EXPECT_EQ(BranchOf(config, "servo.group.g", 0.1), "a");
  EXPECT_EQ(BranchOf(config, "servo.group.g", 0.3), "b");
  EXPECT_EQ(BranchOf(config, "servo.group.g", 0.5), "none of group g");
}

TEST(FailureModesTest, AFailureWithoutAnEpisodeIsSignedByItsStatus) {
  const nlohmann::json record = {
      {"status", "success"}, {"false_success", true}, {"failures", nlohmann::json::array()}};
  EXPECT_EQ(FailureSignature(record)["trigger"], "false_success");
  EXPECT_EQ(FailureSignature(record)["action"], "-");
}

}  // namespace
}  // namespace mend::campaign
