#include "core/actions/belief_checks.h"

#include <cmath>
#include <cstdio>

#include "core/actions/grasp_geometry.h"

namespace mend::core {
namespace {

std::string Mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
  return buffer;
}

Judgement True(std::string why) {
  return {Verdict::kTrue, std::move(why)};
}
Judgement False(std::string why) {
  return {Verdict::kFalse, std::move(why)};
}
Judgement Unverified(std::string why) {
  return {Verdict::kUnverified, std::move(why)};
}

}  // namespace

bool TouchActive(const HandDescriptor& hand, const ActionTuning& tuning) {
  return hand.left_touch > tuning.touch_threshold || hand.right_touch > tuning.touch_threshold;
}

Judgement JudgeOpenHand(const WorldModel& world, const ActionTuning& tuning) {
  const HandDescriptor& hand = world.hand();
  const std::string numbers =
      "finger separation " + Mm(hand.finger_separation) + ", maximum " + Mm(hand.max_separation);
  if (hand.finger_separation >= hand.max_separation - tuning.open_tolerance) return True(numbers);
  return False(numbers);
}

Judgement JudgeEmptyHand(const WorldModel& world, const ActionTuning& tuning) {
  const HandDescriptor& hand = world.hand();
  if (hand.grasp_state() != GraspState::kEmpty) {
    return False("GRASP-STATE " + std::string(GraspStateName(hand.grasp_state())) + " " +
                 hand.grasp_object());
  }
  if (TouchActive(hand, tuning)) return False("a touch sensor is activated");
  return True("GRASP-STATE EMPTY, no touch");
}

Judgement JudgeInHand(const WorldModel& world, const std::string& object,
                      const ActionTuning& tuning) {
  const ObjectDescriptor* descriptor = world.FindObject(object);
  if (descriptor == nullptr || descriptor->abstract_location().kind != PlaceKind::kInHand) {
    return False("ABSTRACT-LOCATION of " + object + " is " +
                 (descriptor ? ToString(descriptor->abstract_location()) : "UNKNOWN"));
  }
  if (!TouchActive(world.hand(), tuning)) return False("no touch sensor feels " + object);
  return True("IN-HAND and touch sensors active");
}

Judgement JudgeTouchingHand(const WorldModel& world, const std::string& object,
                            const ActionTuning& tuning) {
  if (world.hand().grasp_object() != object) return False("the hand is not at " + object);
  if (!TouchActive(world.hand(), tuning)) return False("no touch sensor is activated");
  return True("touch sensors active");
}

Judgement JudgeGraspable(const WorldModel& world, const std::string& object) {
  const ObjectDescriptor* descriptor = world.FindObject(object);
  if (descriptor == nullptr || !descriptor->located) return Unverified(object + " not located");
  if (descriptor->width > world.hand().max_separation) {
    return False("estimated width " + Mm(descriptor->width) + " exceeds the maximum separation " +
                 Mm(world.hand().max_separation));
  }
  if (descriptor->known_graspable) return True(object + " has been held before");
  return Unverified("estimated width " + Mm(descriptor->width) + " fits, but is an estimate");
}

Judgement JudgeMovable(const WorldModel& world, const std::string& object) {
  const ObjectDescriptor* descriptor = world.FindObject(object);
  if (descriptor != nullptr && descriptor->known_movable) return True(object + " has been carried");
  return Unverified("nothing has shown that " + object + " can be moved");
}

Judgement JudgeLocationKnown(const WorldModel& world, const std::string& object) {
  const ObjectDescriptor* descriptor = world.FindObject(object);
  if (descriptor == nullptr || !descriptor->located) return False("no LOCATION of " + object);
  return True("LOCATION from " + descriptor->located_by);
}

Judgement JudgeWithinGrasp(const WorldModel& world, const std::string& object,
                           const ActionTuning& tuning) {
  const ObjectDescriptor* descriptor = world.FindObject(object);
  if (descriptor == nullptr || !descriptor->located) return False("no LOCATION of " + object);
  const HandDescriptor& hand = world.hand();
  const HandFrame grasp = GraspFrame(*descriptor, tuning);
  const Vec3 offset = hand.frame.position - grasp.position;
  const Vec3 sliding = HorizontalUnit(hand.frame.sliding, grasp.sliding);
  const Vec3 across = Cross({0, 0, 1}, sliding);
  const double play = std::max(0.0, (hand.finger_separation - descriptor->width) / 2);
  const double along_error = std::fabs(Dot(offset, sliding));
  const double across_error = std::fabs(Dot(offset, across));
  const double vertical_error = std::fabs(offset[2]);
  const std::string numbers = "hand off the grasp point by " + Mm(along_error) +
                              " along the sliding vector (play " + Mm(play) + "), " +
                              Mm(across_error) + " across, " + Mm(vertical_error) + " vertically";
  if (along_error > play + tuning.within_grasp_tolerance / 4 ||
      across_error > tuning.within_grasp_tolerance ||
      vertical_error > tuning.within_grasp_tolerance) {
    return False(numbers);
  }
  if (TouchActive(hand, tuning)) return True(numbers + "; touch sensors active");
  return Unverified(numbers + "; LOCATION may be inaccurate and no touch sensor confirms it");
}

Judgement JudgeHandAtApproachPoint(const WorldModel& world, const std::string& object,
                                   const ActionTuning& tuning) {
  const ObjectDescriptor* descriptor = world.FindObject(object);
  if (descriptor == nullptr || !descriptor->located) return False("no LOCATION of " + object);
  const double error =
      Norm(world.hand().frame.position - ApproachFrame(*descriptor, tuning).position);
  const std::string numbers = "hand " + Mm(error) + " from the approach point";
  return error <= tuning.at_point_tolerance ? True(numbers) : False(numbers);
}

Judgement JudgeStationFree(const WorldModel& world, const std::string& station) {
  const StationDescriptor* descriptor = world.FindStation(station);
  if (descriptor == nullptr) return False(station + " is not a known station");
  if (descriptor->occupied()) return False(station + " is occupied by " + descriptor->occupant());
  return True(station + " is unoccupied");
}

Judgement JudgeInContact(const WorldModel& world, const std::string& object,
                         const std::string& station, const ActionTuning& tuning) {
  const ObjectDescriptor* descriptor = world.FindObject(object);
  const StationDescriptor* at = world.FindStation(station);
  if (descriptor == nullptr || at == nullptr ||
      descriptor->abstract_location().kind != PlaceKind::kInHand) {
    return False(object + " is not in the hand");
  }
  const HandFrame place = PlaceFrame(*at, world.hand(), *descriptor, tuning);
  const double error = Norm(world.hand().frame.position - place.position);
  const std::string numbers = "hand " + Mm(error) + " from the placing frame over " + station;
  if (error > tuning.at_point_tolerance) return False(numbers);
  return Unverified(numbers + "; no sensor feels the station");
}

}  // namespace mend::core
