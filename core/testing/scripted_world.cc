#include "core/testing/scripted_world.h"

#include <cmath>

namespace mend::core::testing {

ScriptedObject& ScriptedWorld::AddObject(ScriptedObject object) {
  objects_.push_back(std::move(object));
  return objects_.back();
}

ScriptedStation& ScriptedWorld::AddStation(ScriptedStation station) {
  stations_.push_back(std::move(station));
  return stations_.back();
}

ScriptedObject* ScriptedWorld::FindObject(std::string_view name) {
  for (ScriptedObject& object : objects_) {
    if (object.name == name) return &object;
  }
  return nullptr;
}

const ScriptedObject* ScriptedWorld::FindObject(std::string_view name) const {
  return const_cast<ScriptedWorld*>(this)->FindObject(name);
}

const ScriptedStation* ScriptedWorld::StationUnder(const Vec3& point) const {
  for (const ScriptedStation& station : stations_) {
    if (std::fabs(point[0] - station.top_centre[0]) <= station.half_size &&
        std::fabs(point[1] - station.top_centre[1]) <= station.half_size) {
      return &station;
    }
  }
  return nullptr;
}

double ScriptedWorld::SupportBelow(const Vec3& point) const {
  const ScriptedStation* station = StationUnder(point);
  return station == nullptr ? 0.0 : station->top_centre[2];
}

std::vector<StationDescriptor> ScriptedWorld::StationDescriptors() const {
  std::vector<StationDescriptor> descriptors;
  for (const ScriptedStation& station : stations_) {
    StationDescriptor descriptor;
    descriptor.name = station.name;
    descriptor.location = station.top_centre;
    descriptor.tolerance_limit = station.tolerance_limit;
    descriptors.push_back(descriptor);
  }
  return descriptors;
}

}  // namespace mend::core::testing
