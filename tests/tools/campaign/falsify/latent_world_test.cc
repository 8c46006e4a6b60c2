// Tests for tools/campaign/falsify/latent_world.h: a latent point is a world of the config's
// support, N(0, 1) scores are the nominal distribution, and every draw of the sampler is listed.
#include "tools/campaign/falsify/latent_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tools/campaign/falsify/normal_math.h"
#include "tools/campaign/summary/statistics.h"

namespace mend::campaign {
namespace {

Distribution Mixture() {
  Distribution d;
  d.kind = Distribution::Kind::kMixture;
  d.weights = {0.3, 0.7};
  d.components = {Distribution::Uniform(-0.05, -0.03), Distribution::Normal(0.2, 0.01)};
  return d;
}

Distribution ClippedNormal() {
  Distribution d = Distribution::Normal(0.62, 0.1);
  d.lo = 0.2;
  d.hi = 1.0;
  return d;
}

TEST(LatentValueTest, EachKindMapsItsScoreByItsOwnQuantile) {
  EXPECT_DOUBLE_EQ(LatentValue(Distribution::Normal(1, 2), 0.5), 2.0);
  EXPECT_DOUBLE_EQ(LatentValue(ClippedNormal(), -10), 0.2);  // the clip holds
  EXPECT_DOUBLE_EQ(LatentValue(ClippedNormal(), 10), 1.0);
  EXPECT_NEAR(LatentValue(Distribution::Uniform(2, 4), 0), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(LatentValue(Distribution::Fixed(7), 3), 7.0);
  // a mixture: Phi(z) below 0.3 is the first component, rescaled within it
  const double z_first = -1.0;  // Phi = 0.159: 0.53 of the way through [-0.05, -0.03)
  EXPECT_NEAR(LatentValue(Mixture(), z_first), -0.05 + 0.02 * NormalCdf(z_first) / 0.3, 1e-12);
  // Phi(0) = 0.5: (0.5 - 0.3) / 0.7 of the way through the second component
  EXPECT_NEAR(LatentValue(Mixture(), 0.0), 0.2 + 0.01 * NormalQuantile(0.2 / 0.7), 1e-12);
}

TEST(LatentValueTest, NormalScoresAreTheNominalDistribution) {
  // the means and spreads of 40,000 values at N(0, 1) scores against 40,000 nominal draws
  std::mt19937_64 rng(11);
  for (const Distribution& d : {ClippedNormal(), Distribution::Uniform(0.018, 0.04), Mixture()}) {
    double sum = 0, sum2 = 0, nominal = 0, nominal2 = 0;
    constexpr int kN = 40000;
    for (int i = 0; i < kN; ++i) {
      const double v = LatentValue(d, StandardNormal(rng));
      const double w = d.Draw(rng);
      EXPECT_GE(v, d.Lowest());
      EXPECT_LE(v, d.Highest());
      sum += v, sum2 += v * v, nominal += w, nominal2 += w * w;
    }
    const double mean = sum / kN, var = sum2 / kN - mean * mean;
    const double nominal_mean = nominal / kN;
    const double nominal_var = nominal2 / kN - nominal_mean * nominal_mean;
    EXPECT_NEAR(mean, nominal_mean, 4 * std::sqrt(nominal_var / kN) * 1.5) << d.ToString();
    EXPECT_NEAR(var / nominal_var, 1.0, 0.05) << d.ToString();
  }
}

TEST(LatentValueTest, AMixtureShareFollowsItsWeights) {
  int first = 0;
  std::mt19937_64 rng(3);
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) first += LatentValue(Mixture(), StandardNormal(rng)) < 0;
  EXPECT_NEAR(double(first) / kN, 0.3, 0.015);
}

CampaignConfig Config() {
  CampaignConfig c;
  c.rock_x = Distribution::Uniform(0.58, 0.62);
  c.friction = ClippedNormal();
  c.wedged_probability = 0.1;
  c.clutter_probability = 0;  // never: not searched
  ServoInjection a;
  a.name = "a";
  a.action = "MOVE-HAND-TO-GRASP";
  a.group = "servo";
  a.probability = 0.2;
  a.scale = Distribution::Uniform(0.5, 1.5);
  a.direction[1] = 0.05;
  ServoInjection b = a;
  b.name = "b";
  b.scale.reset();
  b.joints[0] = Mixture();
  b.overrides["rock.half_x"] = Distribution::Uniform(0.07, 0.09);
  c.injections = {a, b};
  return c;
}

TEST(LatentSpaceTest, SearchesTheDrawsThatCanChangeTheWorld) {
  const LatentSpace space = LatentSpace::Of(Config());
  std::vector<std::string> searched;
  for (int d = 0; d < space.dims(); ++d) searched.push_back(space.Key(d));
  const std::vector<std::string> expected = {"rock.x",
                                             "rock.friction",
                                             "rock.wedged",
                                             "servo.group.servo",
                                             "servo.injection.a.scale",
                                             "servo.injection.b.waist",
                                             "servo.injection.b.override.rock.half_x"};
  EXPECT_EQ(searched, expected);  // fixed values and the clutter that never happens are not
}

TEST(LatentSpaceTest, EveryDrawOfTheSamplerIsListedAndWithinItsSupport) {
  const CampaignConfig config = Config();
  const LatentSpace space = LatentSpace::Of(config);
  std::mt19937_64 rng(5);
  int injected = 0;
  for (int t = 0; t < 300; ++t) {
    Latent z(space.dims());
    for (double& v : z) v = 3 * StandardNormal(rng);  // far out too
    WorldSample sample;
    ASSERT_NO_THROW(sample = LatentWorld(config, space, t, 99, z));
    EXPECT_EQ(sample.seed, 99u);
    EXPECT_GE(sample.values.at("rock.friction"), 0.2);
    EXPECT_LE(sample.values.at("rock.friction"), 1.0);
    EXPECT_GE(sample.values.at("rock.x"), 0.58);
    EXPECT_LE(sample.values.at("rock.x"), 0.62);
    injected += !sample.injections.empty();
  }
  EXPECT_GT(injected, 50);  // the group's draw picks the injections
}

TEST(LatentSpaceTest, ZeroScoresGiveEachKeysMedianAndJsonRoundTrips) {
  const CampaignConfig config = Config();
  const LatentSpace space = LatentSpace::Of(config);
  const Latent z(space.dims(), 0.0);
  const WorldSample sample = LatentWorld(config, space, 0, 1, z);
  EXPECT_NEAR(sample.values.at("rock.x"), 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(sample.values.at("rock.friction"), 0.62);
  EXPECT_FALSE(sample.wedged);  // Phi(0) = 0.5 is not below 0.1
  Latent w(space.dims());
  for (int d = 0; d < space.dims(); ++d) w[d] = 0.1 * d - 0.123456789012345;
  std::string error;
  EXPECT_EQ(LatentFromJson(space, LatentToJson(space, w), &error), w);
  nlohmann::json missing = LatentToJson(space, w);
  missing.erase("rock.x");
  EXPECT_FALSE(LatentFromJson(space, missing, &error));
  EXPECT_EQ(error, "\"latent\" has no finite number for rock.x");
  nlohmann::json extra = LatentToJson(space, w);
  extra["rock.y"] = 0;
  EXPECT_FALSE(LatentFromJson(space, extra, &error));
}

}  // namespace
}  // namespace mend::campaign
