// Tests for render/image_noise.cc: the noise has the asked-for spread and no bias, is a pure
// function of its seed, and clips at the ends of the grey scale.
#include "render/image_noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mend::render {
namespace {

CameraImage Flat(int width, int height, unsigned char level) {
  CameraImage image;
  image.width = width;
  image.height = height;
  image.rgb.assign(width * height * 3, level);
  return image;
}

TEST(ImageNoiseTest, HasTheAskedForSpreadAndNoBias) {
  CameraImage image = Flat(320, 240, 128);
  AddImageNoise(&image, 2.0, 7);
  double sum = 0, squares = 0;
  for (unsigned char value : image.rgb) {
    sum += value - 128.0;
    squares += (value - 128.0) * (value - 128.0);
  }
  const double n = static_cast<double>(image.rgb.size());
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  // rounding to whole levels adds 1/12 to the variance
  EXPECT_NEAR(std::sqrt(squares / n), std::sqrt(4.0 + 1.0 / 12), 0.03);
}

TEST(ImageNoiseTest, TheSameSeedGivesTheSamePixelsAndAnotherSeedOthers) {
  CameraImage a = Flat(64, 48, 100), b = Flat(64, 48, 100), c = Flat(64, 48, 100);
  AddImageNoise(&a, 2.0, 42);
  AddImageNoise(&b, 2.0, 42);
  AddImageNoise(&c, 2.0, 43);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_NE(a.rgb, c.rgb);
  EXPECT_NE(a.rgb, Flat(64, 48, 100).rgb);
}

TEST(ImageNoiseTest, FollowsTheRoundedGaussian) {
  CameraImage image = Flat(320, 240, 100);
  AddImageNoise(&image, 2.0, 1);
  int widest = 0, zero = 0, beyond_two_sigma = 0;
  for (unsigned char value : image.rgb) {
    widest = std::max(widest, std::abs(value - 100));
    zero += value == 100;
    beyond_two_sigma += std::abs(value - 100) > 4;  // |round(2 Z)| > 4: |Z| > 2.25
  }
  const double n = static_cast<double>(image.rgb.size());
  EXPECT_LE(widest, 6);                              // the quantiles end at 2.9 sigma
  EXPECT_NEAR(zero / n, 0.197, 0.01);                // P(|Z| < 0.25)
  EXPECT_NEAR(beyond_two_sigma / n, 0.0244, 0.005);  // P(|Z| > 2.25)
}

TEST(ImageNoiseTest, ClipsAtTheEndsAndZeroSigmaChangesNothing) {
  CameraImage dark = Flat(32, 32, 0), bright = Flat(32, 32, 255), same = Flat(32, 32, 77);
  AddImageNoise(&dark, 5.0, 3);
  AddImageNoise(&bright, 5.0, 3);
  AddImageNoise(&same, 0.0, 3);
  int raised = 0, lowered = 0;
  for (size_t i = 0; i < dark.rgb.size(); ++i) {
    raised += dark.rgb[i] > 0;
    lowered += bright.rgb[i] < 255;
  }
  EXPECT_GT(raised, 0);
  EXPECT_GT(lowered, 0);
  EXPECT_EQ(same.rgb, Flat(32, 32, 77).rgb);
}

}  // namespace
}  // namespace mend::render
