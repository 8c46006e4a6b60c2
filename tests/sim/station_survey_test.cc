// Tests for sim/errors/station_survey.cc: MEND's stations are surveyed, not true.
#include "sim/errors/station_survey.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mend::sim {
namespace {

std::vector<core::StationDescriptor> Stations(int count) {
  std::vector<core::StationDescriptor> stations(count);
  for (int i = 0; i < count; ++i) {
    stations[i].name = "STATION" + std::to_string(i + 1);
    stations[i].location = {0.5, 0.1 * i, 0.2};
    stations[i].tolerance_limit = 0.05;
  }
  return stations;
}

TEST(StationSurveyTest, SameSeedSameErrorOtherSeedOther) {
  const StationSurveyConfig config;
  const auto a = SurveyStations(Stations(3), config, 4);
  const auto b = SurveyStations(Stations(3), config, 4);
  const auto c = SurveyStations(Stations(3), config, 5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i].location, b[i].location);
    EXPECT_NE(a[i].location, c[i].location);
    EXPECT_EQ(a[i].name, "STATION" + std::to_string(i + 1));
    EXPECT_EQ(a[i].tolerance_limit, 0.05);
  }
}

TEST(StationSurveyTest, ErrorHasTheConfiguredSpreadAndZeroIsExact) {
  StationSurveyConfig config;
  config.sigma = 0.003;
  const auto truth = Stations(3000);
  const auto surveyed = SurveyStations(truth, config, 11);
  double square = 0, mean = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double e = surveyed[i].location[k] - truth[i].location[k];
      mean += e;
      square += e * e;
    }
  }
  EXPECT_NEAR(mean / 9000, 0.0, 0.0002);
  EXPECT_NEAR(std::sqrt(square / 9000), 0.003, 0.0002);
  config.sigma = 0;
  EXPECT_EQ(SurveyStations(truth, config, 11)[7].location, truth[7].location);
}

}  // namespace
}  // namespace mend::sim
