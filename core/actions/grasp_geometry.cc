#include "core/actions/grasp_geometry.h"

#include <algorithm>

namespace mend::core {

Vec3 HorizontalUnit(const Vec3& v, const Vec3& fallback) {
  const Vec3 flat{v[0], v[1], 0};
  const double norm = Norm(flat);
  return norm < 1e-9 ? fallback : (1.0 / norm) * flat;
}

HandFrame GraspFrame(const ObjectDescriptor& object, const ActionTuning& tuning) {
  HandFrame frame;
  frame.position = object.location;
  frame.position[2] =
      std::max(object.location[2], object.support_level + tuning.grasp_above_support);
  frame.approach = {0, 0, -1};
  frame.sliding = HorizontalUnit(object.grasp_direction, {0, 1, 0});
  return frame;
}

HandFrame AboveFrame(const ObjectDescriptor& object, const ActionTuning& tuning) {
  HandFrame frame = GraspFrame(object, tuning);
  frame.position[2] = object.support_level + object.height + tuning.approach_height;
  return frame;
}

HandFrame ApproachFrame(const ObjectDescriptor& object, const ActionTuning& tuning) {
  HandFrame frame = GraspFrame(object, tuning);
  Vec3 away = object.location - tuning.eye_position;
  away[2] = 0;
  const double distance = Norm(away);
  if (distance > 1e-6) frame.position = frame.position + (tuning.look_beyond / distance) * away;
  frame.position[2] = object.support_level + object.height + tuning.look_height;
  return frame;
}

HandFrame PlaceFrame(const StationDescriptor& station, const HandDescriptor& hand,
                     const ObjectDescriptor& object, const ActionTuning& tuning) {
  HandFrame frame = hand.frame;
  const double hand_above_bottom = hand.grasp_height - object.support_level;
  frame.position = {station.location[0], station.location[1],
                    station.location[2] + hand_above_bottom + tuning.place_clearance};
  return frame;
}

HandFrame AtHeight(const HandFrame& from, double z) {
  HandFrame frame = from;
  frame.position[2] = z;
  return frame;
}

}  // namespace mend::core
