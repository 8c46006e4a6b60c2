#include "sim/errors/station_survey.h"

#include <random>

#include "sim/errors/random_stream.h"

namespace mend::sim {

std::vector<core::StationDescriptor> SurveyStations(std::vector<core::StationDescriptor> stations,
                                                    const StationSurveyConfig& config,
                                                    uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (core::StationDescriptor& station : stations) {
    for (int i = 0; i < 3; ++i) station.location[i] += config.sigma * StandardNormal(rng);
  }
  return stations;
}

}  // namespace mend::sim
