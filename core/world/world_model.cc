#include "core/world/world_model.h"

#include <stdexcept>

namespace mend::core {

std::string_view GraspStateName(GraspState state) {
  switch (state) {
    case GraspState::kEmpty:
      return "EMPTY";
    case GraspState::kTouching:
      return "TOUCHING";
    case GraspState::kHolding:
      return "HOLDING";
  }
  return "EMPTY";
}

std::string ToString(const AbstractLocation& location) {
  switch (location.kind) {
    case PlaceKind::kUnknown:
      return "UNKNOWN";
    case PlaceKind::kOnGround:
      return "ON-GROUND";
    case PlaceKind::kAtStation:
      return "AT(" + location.station + ")";
    case PlaceKind::kInHand:
      return "IN-HAND";
    case PlaceKind::kTouchingHand:
      return "TOUCHING-HAND";
  }
  return "UNKNOWN";
}

void WorldModel::Reset() {
  *this = WorldModel();
}

void WorldModel::UpdateHand(const ArmFeedback& feedback) {
  hand_.joint_angles = feedback.joint_angles;
  hand_.frame = feedback.hand;
  hand_.left_touch = feedback.left_touch;
  hand_.right_touch = feedback.right_touch;
  hand_.finger_separation = feedback.finger_separation;
}

const ObjectDescriptor* WorldModel::FindObject(std::string_view name) const {
  const auto it = objects_.find(name);
  return it == objects_.end() ? nullptr : &it->second;
}

ObjectDescriptor& WorldModel::Object(const std::string& name) {
  auto [it, inserted] = objects_.try_emplace(name);
  if (inserted) it->second.name = name;
  return it->second;
}

void WorldModel::RecordLocation(const std::string& name, const LocateResult& found,
                                const std::string& by) {
  ObjectDescriptor& object = Object(name);
  object.located = true;
  object.location = found.location;
  object.orientation = found.orientation;
  object.grasp_direction = found.grasp_direction;
  object.width = found.width;
  object.height = found.height;
  object.support_level = found.support_level;
  object.located_by = by;
  const PlaceKind kind = object.abstract_location().kind;
  if (kind == PlaceKind::kUnknown) SetAbstractLocation(name, AbstractLocation::OnGround());
}

Vec3 WorldModel::ObjectLocation(std::string_view name) const {
  const ObjectDescriptor* object = FindObject(name);
  if (object == nullptr) return {0, 0, 0};
  if (object->abstract_location().kind == PlaceKind::kInHand) return hand_.frame.position;
  return object->location;
}

void WorldModel::Vacate(std::string object) {
  ObjectDescriptor& descriptor = Object(object);
  const AbstractLocation& old = descriptor.abstract_location_;
  if (old.kind == PlaceKind::kAtStation) {
    const auto station = stations_.find(old.station);
    if (station != stations_.end() && station->second.occupant_ == object) {
      station->second.occupant_.clear();
    }
  }
  if (hand_.grasp_object_ == object) {
    hand_.grasp_state_ = GraspState::kEmpty;
    hand_.grasp_object_.clear();
  }
  descriptor.abstract_location_ = AbstractLocation{};
}

void WorldModel::SetAbstractLocation(const std::string& object, const AbstractLocation& location) {
  if (location.kind == PlaceKind::kAtStation && stations_.count(location.station) == 0) {
    throw std::invalid_argument("unknown station '" + location.station + "'");
  }
  Vacate(object);
  if (location.kind == PlaceKind::kInHand || location.kind == PlaceKind::kTouchingHand) {
    if (!hand_.grasp_object_.empty()) Vacate(hand_.grasp_object_);  // now UNKNOWN
    hand_.grasp_state_ =
        location.kind == PlaceKind::kInHand ? GraspState::kHolding : GraspState::kTouching;
    hand_.grasp_object_ = object;
  }
  if (location.kind == PlaceKind::kAtStation) {
    StationDescriptor& station = stations_.at(location.station);
    if (station.occupied()) Vacate(station.occupant_);  // now UNKNOWN
    station.occupant_ = object;
  }
  Object(object).abstract_location_ = location;
}

void WorldModel::AddStation(const StationDescriptor& station) {
  StationDescriptor added = station;
  added.occupant_.clear();
  stations_.insert_or_assign(station.name, std::move(added));
}

const StationDescriptor* WorldModel::FindStation(std::string_view name) const {
  const auto it = stations_.find(name);
  return it == stations_.end() ? nullptr : &it->second;
}

void WorldModel::AddFrame(const FrameDescriptor& frame) {
  frames_.insert_or_assign(frame.name, frame);
}

const FrameDescriptor* WorldModel::FindFrame(std::string_view name) const {
  const auto it = frames_.find(name);
  return it == frames_.end() ? nullptr : &it->second;
}

bool WorldModel::IsConsistent() const {
  int in_hand = 0;
  for (const auto& [name, object] : objects_) {
    const AbstractLocation& at = object.abstract_location();
    const bool hand_says = hand_.grasp_object_ == name;
    if (at.kind == PlaceKind::kInHand &&
        !(hand_says && hand_.grasp_state_ == GraspState::kHolding)) {
      return false;
    }
    if (at.kind == PlaceKind::kTouchingHand &&
        !(hand_says && hand_.grasp_state_ == GraspState::kTouching)) {
      return false;
    }
    if (at.kind == PlaceKind::kInHand || at.kind == PlaceKind::kTouchingHand) ++in_hand;
    if (at.kind == PlaceKind::kAtStation) {
      const StationDescriptor* station = FindStation(at.station);
      if (station == nullptr || station->occupant() != name) return false;
    }
  }
  for (const auto& [name, station] : stations_) {
    if (!station.occupied()) continue;
    const ObjectDescriptor* object = FindObject(station.occupant());
    if (object == nullptr || object->abstract_location() != AbstractLocation::At(name)) {
      return false;
    }
  }
  const bool hand_empty = hand_.grasp_state_ == GraspState::kEmpty;
  return hand_empty ? in_hand == 0 && hand_.grasp_object_.empty() : in_hand == 1;
}

}  // namespace mend::core
