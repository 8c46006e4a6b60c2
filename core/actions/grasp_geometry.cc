#include "core/actions/grasp_geometry.h"

#include <algorithm>
#include <cmath>

namespace mend::core {

Vec3 HorizontalUnit(const Vec3& v, const Vec3& fallback) {
  const Vec3 flat{v[0], v[1], 0};
  const double norm = Norm(flat);
  return norm < 1e-9 ? fallback : (1.0 / norm) * flat;
}

Vec3 Fingertips(const HandFrame& hand, const ActionTuning& tuning) {
  return hand.position + tuning.fingertip_beyond_grasp * hand.approach;
}

double DistanceFromObject(const Vec3& p, const ObjectDescriptor& object) {
  const double across = std::hypot(p[0] - object.location[0], p[1] - object.location[1]);
  const double outside = std::max(0.0, across - object.width / 2);
  const double top = object.support_level + object.height;
  const double above_or_below = std::max({0.0, p[2] - top, object.support_level - p[2]});
  return std::hypot(outside, above_or_below);
}

double LowestGraspHeight(const ObjectDescriptor& object, const ActionTuning& tuning) {
  return object.support_level + tuning.fingertip_beyond_grasp + tuning.fingertip_above_support;
}

HandFrame GraspFrame(const ObjectDescriptor& object, const ActionTuning& tuning) {
  HandFrame frame;
  frame.position = object.location;
  frame.position[2] = std::max(object.location[2], LowestGraspHeight(object, tuning));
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
  if (distance > 1e-6) {
    const Vec3 beyond = (1.0 / distance) * away;
    Vec3 aside{-beyond[1], beyond[0], 0};  // toward the waist axis; either way on the line
    const Vec3 to_waist = tuning.waist_position - object.location;
    if (aside[0] * to_waist[0] + aside[1] * to_waist[1] < 0) aside = -1.0 * aside;
    frame.position = frame.position + tuning.look_beyond * beyond + tuning.look_aside * aside;
  }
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

HandFrame AtPosition(HandFrame frame, const Vec3& position) {
  frame.position = position;
  return frame;
}

Vec3 HorizontalSliding(const HandFrame& hand) {
  return HorizontalUnit(hand.sliding, {0, 1, 0});
}

Vec3 HorizontalPisv(const HandFrame& hand) {
  return HorizontalUnit(Cross(hand.approach, hand.sliding), {1, 0, 0});
}

}  // namespace mend::core
