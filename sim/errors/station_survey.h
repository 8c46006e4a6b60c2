// The stations' places as MEND knows them: surveyed, so off their true places by a small
// error drawn once per trial (the fixtures of a laboratory are measured, not known exactly).
#ifndef MEND_SIM_ERRORS_STATION_SURVEY_H_
#define MEND_SIM_ERRORS_STATION_SURVEY_H_

#include <cstdint>
#include <vector>

#include "core/world/descriptors.h"

namespace mend::sim {

struct StationSurveyConfig {
  // Standard deviation of each coordinate's survey error (m). A tape-and-level survey of a
  // table or tray a metre from the robot is good to a few millimetres; 3 mm is a twentieth
  // of the smallest STATION-TOLERANCE-LIMIT of the shipped scenes (5 cm). 0: exact.
  double sigma = 0.003;
};

// `stations` (true places, e.g. from SceneStations) with each location moved by the survey
// error; names and tolerance limits unchanged. The same seed gives the same error.
std::vector<core::StationDescriptor> SurveyStations(std::vector<core::StationDescriptor> stations,
                                                    const StationSurveyConfig& config,
                                                    uint64_t seed);

}  // namespace mend::sim

#endif  // MEND_SIM_ERRORS_STATION_SURVEY_H_
