#include "sim/physics/scene_stations.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "sim/physics/data_pool.h"

namespace mend::sim {

std::vector<core::StationDescriptor> SceneStations(const mjModel* model) {
  std::vector<core::StationDescriptor> stations;
  // site positions in the world: the model's body_pos chain, computed on a scratch mjData
  const PooledData scratch = TakePooledData(model);
  mjData* data = scratch.get();
  ResetKinematicInputs(model, data);
  mj_kinematics(model, data);
  for (int body = 1; body < model->nbody; ++body) {
    std::string name =
        mj_id2name(model, mjOBJ_BODY, body) ? mj_id2name(model, mjOBJ_BODY, body) : "";
    if (name.rfind("station", 0) != 0) continue;
    const int site = mj_name2id(model, mjOBJ_SITE, (name + "_site").c_str());
    if (site < 0) continue;
    core::StationDescriptor station;
    station.name = name;
    std::transform(station.name.begin(), station.name.end(), station.name.begin(),
                   [](unsigned char c) { return std::toupper(c); });
    const double* p = data->site_xpos + 3 * site;
    station.location = {p[0], p[1], p[2]};
    station.tolerance_limit = model->site_size[3 * site];
    stations.push_back(station);
  }
  return stations;
}

}  // namespace mend::sim
