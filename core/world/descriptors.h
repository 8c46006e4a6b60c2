// The descriptors of MEND's world model (thesis 3.3): hand, objects, stations, frames. Every
// value is belief, built from feedback; none is simulator truth (design.md section 1).
#ifndef MEND_CORE_WORLD_DESCRIPTORS_H_
#define MEND_CORE_WORLD_DESCRIPTORS_H_

#include <string>
#include <string_view>
#include <vector>

#include "core/operative/hand_frame.h"
#include "core/operative/vec3.h"

namespace mend::core {

class WorldModel;

// GRASP-STATE (3.3.1): is the hand empty, touching an object, or holding one?
enum class GraspState { kEmpty, kTouching, kHolding };

// "EMPTY", "TOUCHING", "HOLDING".
std::string_view GraspStateName(GraspState state);

// ABSTRACT-LOCATION (3.3.2): where an object is, in words.
enum class PlaceKind { kUnknown, kOnGround, kAtStation, kInHand, kTouchingHand };

struct AbstractLocation {
  PlaceKind kind = PlaceKind::kUnknown;
  std::string station;  // for kAtStation

  // The places by name: OnGround(), At(station), InHand(), TouchingHand().
  static AbstractLocation OnGround() { return {PlaceKind::kOnGround, {}}; }
  static AbstractLocation At(std::string station) {
    return {PlaceKind::kAtStation, std::move(station)};
  }
  static AbstractLocation InHand() { return {PlaceKind::kInHand, {}}; }
  static AbstractLocation TouchingHand() { return {PlaceKind::kTouchingHand, {}}; }

  friend bool operator==(const AbstractLocation&, const AbstractLocation&) = default;
};

// "UNKNOWN", "ON-GROUND", "AT(STATION1)", "IN-HAND", "TOUCHING-HAND".
std::string ToString(const AbstractLocation& location);

// The hand state descriptor (3.3.1, Fig 3.5), updated after every ARM primitive.
struct HandDescriptor {
  std::vector<double> joint_angles;  // potentiometer readings
  HandFrame frame;                   // position, approach and sliding vectors, from the joints
  double left_touch = 0;             // N; left = the finger in the sliding-vector direction
  double right_touch = 0;
  double finger_separation = 0;  // m
  double max_separation = 0;     // m, from the ARM
  double grasp_height = 0;       // GRASP-HEIGHT: hand z when the object was grasped
  // The touch sensors when the object was grasped (N): how each pad bore on it
  double grasp_left_touch = 0, grasp_right_touch = 0;

  // GRASP-STATE and the object it concerns; only WorldModel::SetAbstractLocation sets them.
  GraspState grasp_state() const { return grasp_state_; }
  const std::string& grasp_object() const { return grasp_object_; }

 private:
  friend class WorldModel;
  GraspState grasp_state_ = GraspState::kEmpty;
  std::string grasp_object_;
};

// An object descriptor (3.3.2): what LOCATE estimated, plus what MEND has learnt.
struct ObjectDescriptor {
  std::string name;
  bool located = false;           // a LOCATION has been found or provided
  Vec3 location{0, 0, 0};         // centre (m); when IN-HAND, WorldModel::ObjectLocation is right
  Vec3 orientation{1, 0, 0};      // axis of the longest dimension
  Vec3 grasp_direction{0, 1, 0};  // horizontal axis to close the fingers along
  double width = 0;               // along the grasp direction (m)
  double height = 0;              // m
  double support_level = 0;       // height of the surface it rests on (m)
  std::string located_by;         // the action that last gave LOCATION, e.g. "LOCATE"
  bool known_graspable = false;   // it has been held: GRASPABLE is verified (4.6.2)
  bool known_movable = false;     // it has been carried: MOVABLE is verified

  // ABSTRACT-LOCATION; only WorldModel::SetAbstractLocation sets it.
  const AbstractLocation& abstract_location() const { return abstract_location_; }

 private:
  friend class WorldModel;
  AbstractLocation abstract_location_;
};

// A station descriptor (3.3.3): a named place for objects, on the ground or the platform.
struct StationDescriptor {
  std::string name;
  Vec3 location{0, 0, 0};      // centre of the station's top surface (m)
  double tolerance_limit = 0;  // STATION-TOLERANCE-LIMIT: horizontal placement error allowed (m)

  // OCCUPANCY: the object at the station ("" when unoccupied); set with the object's
  // ABSTRACT-LOCATION by WorldModel::SetAbstractLocation.
  bool occupied() const { return !occupant_.empty(); }
  const std::string& occupant() const { return occupant_; }

 private:
  friend class WorldModel;
  std::string occupant_;
};

// A frame descriptor (3.3.4): a named hand configuration, e.g. an intermediate via point.
struct FrameDescriptor {
  std::string name;
  HandFrame frame;
};

}  // namespace mend::core

#endif  // MEND_CORE_WORLD_DESCRIPTORS_H_
