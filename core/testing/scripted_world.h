// The ground truth of the scripted testbed: objects and stations as they really are. Only the
// scripted ARM and EYE read it; MEND sees it through their feedback (design.md section 1).
#ifndef MEND_CORE_TESTING_SCRIPTED_WORLD_H_
#define MEND_CORE_TESTING_SCRIPTED_WORLD_H_

#include <string>
#include <string_view>
#include <vector>

#include "core/operative/vec3.h"
#include "core/world/descriptors.h"

namespace mend::core::testing {

struct ScriptedObject {
  std::string name;
  Vec3 position{0, 0, 0};         // centre (m)
  double width = 0.04;            // along `grasp_direction` (m)
  double height = 0.04;           // m
  Vec3 grasp_direction{0, 1, 0};  // horizontal unit
  bool movable = true;            // false: carrying it saturates the arm (thesis 4.6.5)
  bool held = false;              // in the scripted hand

  // Heights of its bottom and top faces (m).
  double bottom() const { return position[2] - height / 2; }
  double top() const { return position[2] + height / 2; }
};

struct ScriptedStation {
  std::string name;
  Vec3 top_centre{0, 0, 0};  // centre of the top surface (m)
  double half_size = 0.06;   // half the side of its square top (m)
  double tolerance_limit = 0.03;
};

class ScriptedWorld {
 public:
  // Adds an object resting at `position` (its centre); returns it.
  ScriptedObject& AddObject(ScriptedObject object);
  // Adds a station; returns it.
  ScriptedStation& AddStation(ScriptedStation station);

  // The object or list of objects and stations, as they truly are.
  ScriptedObject* FindObject(std::string_view name);
  const ScriptedObject* FindObject(std::string_view name) const;
  std::vector<ScriptedObject>& objects() { return objects_; }
  const std::vector<ScriptedStation>& stations() const { return stations_; }

  // The height of whatever is under the horizontal point (x, y): a station's top or 0.
  double SupportBelow(const Vec3& point) const;

  // The station an object at `point` rests on, or null.
  const ScriptedStation* StationUnder(const Vec3& point) const;

  // The stations as MEND's world model is given them (location, tolerance).
  std::vector<StationDescriptor> StationDescriptors() const;

 private:
  std::vector<ScriptedObject> objects_;
  std::vector<ScriptedStation> stations_;
};

}  // namespace mend::core::testing

#endif  // MEND_CORE_TESTING_SCRIPTED_WORLD_H_
