// The stations of a scene, as MEND's a-priori world knowledge (thesis 3.3.3): fixtures whose
// place and tolerance are known before the task, like the plans themselves.
#ifndef MEND_SIM_PHYSICS_SCENE_STATIONS_H_
#define MEND_SIM_PHYSICS_SCENE_STATIONS_H_

#include <vector>

#include "core/world/descriptors.h"

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace mend::sim {

// Every body `stationN` with a site `stationN_site` (mjcf/README.md): the descriptor named in
// upper case (STATION1), located at the site, with the site's radius as its
// STATION-TOLERANCE-LIMIT. In body order.
std::vector<core::StationDescriptor> SceneStations(const mjModel* model);

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_SCENE_STATIONS_H_
