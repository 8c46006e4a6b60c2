// MEND's world model (thesis 3.3): the hand, object, station and frame descriptors, with the
// thesis's redundancies (ABSTRACT-LOCATION, GRASP-STATE, OCCUPANCY) kept consistent by a single
// mutator.
#ifndef MEND_CORE_WORLD_WORLD_MODEL_H_
#define MEND_CORE_WORLD_WORLD_MODEL_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/operative/arm_feedback.h"
#include "core/operative/eye_unit.h"
#include "core/world/descriptors.h"

namespace mend::core {

class WorldModel {
 public:
  // Forgets everything: hand empty, no objects, stations or frames.
  void Reset();

  //--------------------------------------------------------------------------------------------
  // Hand

  const HandDescriptor& hand() const { return hand_; }

  // Records an ARM primitive's feedback: joints, frame, touch, finger separation (3.3.1).
  void UpdateHand(const ArmFeedback& feedback);

  // The widest separation the fingers open to (ArmUnit::MaxSeparation).
  void SetMaxSeparation(double separation) { hand_.max_separation = separation; }

  // GRASP-HEIGHT: the hand's z when the object was grasped.
  void SetGraspHeight(double z) { hand_.grasp_height = z; }

  // The touch sensors' readings when the object was grasped (N).
  void SetGraspTouch(double left, double right) {
    hand_.grasp_left_touch = left;
    hand_.grasp_right_touch = right;
  }

  //--------------------------------------------------------------------------------------------
  // Objects

  // The descriptor of `name`, or null when MEND has never heard of it.
  const ObjectDescriptor* FindObject(std::string_view name) const;

  // The descriptor of `name`, created (unlocated, UNKNOWN) when new. Its abstract location
  // cannot be changed through it.
  ObjectDescriptor& Object(const std::string& name);

  // Enters what LOCATE or LOCATE-RELATIVE-TO-HAND found; `by` names the action. An object not
  // in the hand or at a station becomes ON-GROUND.
  void RecordLocation(const std::string& name, const LocateResult& found, const std::string& by);

  // Where the object is: from the hand position when IN-HAND (3.3.2), else its LOCATION.
  Vec3 ObjectLocation(std::string_view name) const;

  // Sets ABSTRACT-LOCATION of `object` and, with it, the hand's GRASP-STATE and the stations'
  // OCCUPANCY: the one mutator of all three, so they cannot disagree. An object that was in
  // the hand, or at the station, it displaces becomes UNKNOWN. Throws std::invalid_argument
  // for a station that is not known.
  void SetAbstractLocation(const std::string& object, const AbstractLocation& location);

  //--------------------------------------------------------------------------------------------
  // Stations and frames

  // Adds (or replaces) a station, unoccupied; occupy it with SetAbstractLocation.
  void AddStation(const StationDescriptor& station);
  // The station named `name`, or null.
  const StationDescriptor* FindStation(std::string_view name) const;

  // Adds (or replaces) a named frame (3.3.4).
  void AddFrame(const FrameDescriptor& frame);
  // The frame named `name`, or null.
  const FrameDescriptor* FindFrame(std::string_view name) const;

  // Every descriptor, by name (for reports and JSON).
  const std::map<std::string, ObjectDescriptor, std::less<>>& objects() const { return objects_; }
  const std::map<std::string, StationDescriptor, std::less<>>& stations() const {
    return stations_;
  }
  const std::map<std::string, FrameDescriptor, std::less<>>& frames() const { return frames_; }

  // True when GRASP-STATE, ABSTRACT-LOCATION and OCCUPANCY agree (an invariant; for tests).
  bool IsConsistent() const;

 private:
  void Vacate(std::string object);  // by value: callers pass members it clears

  HandDescriptor hand_;
  std::map<std::string, ObjectDescriptor, std::less<>> objects_;
  std::map<std::string, StationDescriptor, std::less<>> stations_;
  std::map<std::string, FrameDescriptor, std::less<>> frames_;
};

}  // namespace mend::core

#endif  // MEND_CORE_WORLD_WORLD_MODEL_H_
