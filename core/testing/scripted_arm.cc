#include "core/testing/scripted_arm.h"

#include <algorithm>
#include <cmath>

namespace mend::core::testing {
namespace {

constexpr double kPadThickness = 0.005;  // m, each finger pad
constexpr double kPadBreadth = 0.01;     // m, half the pad's extent across the sliding vector
constexpr double kFingerLength = 0.02;   // m, fingertips below the grasp centre
constexpr double kHoldForce = 5.0;       // N, touch reading while squeezing
constexpr double kTouchForce = 1.0;      // N, touch reading after CLOSE-UNTIL-TOUCH

struct HandCoordinates {
  double along;   // along the sliding vector (+ = left finger side)
  double across;  // horizontal, perpendicular to it
};

HandCoordinates InHand(const HandFrame& hand, const Vec3& point) {
  const Vec3 d = point - hand.position;
  const Vec3 sliding{hand.sliding[0], hand.sliding[1], 0};
  const Vec3 across = Cross({0, 0, 1}, sliding);
  return {Dot(d, sliding), Dot(d, across)};
}

}  // namespace

ScriptedArm::ScriptedArm(ScriptedWorld* world, const HandFrame& start, double separation,
                         double max_separation)
    : world_(world),
      hand_(start),
      planned_(start),
      separation_(separation),
      max_separation_(max_separation) {}

ArmFeedback ScriptedArm::Feedback(Completion completion, std::string detail) const {
  ArmFeedback feedback;
  feedback.completion = completion;
  const Vec3& p = hand_.position;
  feedback.joint_angles = {p[0], p[1], p[2], std::atan2(hand_.sliding[1], hand_.sliding[0]), 0, 0};
  feedback.hand = hand_;
  feedback.planned = planned_;
  feedback.left_touch = left_touch_;
  feedback.right_touch = right_touch_;
  feedback.finger_separation = separation_;
  if (completion == Completion::kSaturation) feedback.saturated = {"shoulder_pitch"};
  feedback.detail = std::move(detail);
  return feedback;
}

ScriptedObject* ScriptedArm::HeldObject() {
  for (ScriptedObject& object : world_->objects()) {
    if (object.held) return &object;
  }
  return nullptr;
}

ScriptedObject* ScriptedArm::ObjectBetweenFingers() {
  for (ScriptedObject& object : world_->objects()) {
    if (object.held) continue;
    const HandCoordinates at = InHand(hand_, object.position);
    const bool inside = std::fabs(at.along) + object.width / 2 <= separation_ / 2 + 0.002;
    const bool under_pads = std::fabs(at.across) <= object.width / 2 + kPadBreadth;
    const double z = hand_.position[2];
    if (inside && under_pads && z >= object.bottom() - 0.005 && z <= object.top() + 0.005) {
      return &object;
    }
  }
  return nullptr;
}

bool ScriptedArm::Bumps(const HandFrame& target, double* stop_z, double* left, double* right) {
  for (const ScriptedObject& object : world_->objects()) {
    if (object.held || target.position[2] - kFingerLength >= object.top()) continue;
    const HandCoordinates at = InHand(target, object.position);
    if (std::fabs(at.across) > object.width / 2 + kPadBreadth) continue;
    const double low = at.along - object.width / 2;
    const double high = at.along + object.width / 2;
    const bool left_hit = low < separation_ / 2 + kPadThickness && high > separation_ / 2;
    const bool right_hit = high > -separation_ / 2 - kPadThickness && low < -separation_ / 2;
    if (!left_hit && !right_hit) continue;
    *stop_z = object.top() + kFingerLength;
    *left = 0;  // a fingertip lands on the object: the inner pads feel nothing
    *right = 0;
    return true;
  }
  return false;
}

ArmFeedback ScriptedArm::MoveTo(const HandFrame& target) {
  ++moves_;
  planned_ = target;
  HandFrame reached = target;
  Completion completion = Completion::kCompleted;
  std::string detail;
  if (next_move_fault_) {
    reached.position = reached.position + next_move_fault_->second;
    completion = next_move_fault_->first;
    detail = "scripted fault";
    next_move_fault_.reset();
  }
  ScriptedObject* held = HeldObject();
  if (held != nullptr && !held->movable) {
    return Feedback(Completion::kSaturation, "the held " + held->name + " does not move");
  }
  double stop_z = 0;
  if (held == nullptr && Bumps(reached, &stop_z, &left_touch_, &right_touch_)) {
    reached.position[2] = stop_z;
    hand_ = reached;
    return Feedback(Completion::kSaturation, "the hand bumped onto an object");
  }
  hand_ = reached;
  if (held != nullptr) held->position = hand_.position + held_offset_;
  if (held != nullptr && drop_on_next_carry_) {
    drop_on_next_carry_ = false;
    Release();
    separation_ = 0;
  }
  if (held == nullptr && ObjectBetweenFingers() == nullptr) left_touch_ = right_touch_ = 0;
  return Feedback(completion, detail);
}

void ScriptedArm::CloseOn(double touch_force, bool hold) {
  ScriptedObject* object = ObjectBetweenFingers();
  if (object == nullptr) {
    separation_ = 0;
    left_touch_ = right_touch_ = 0;
    return;
  }
  // closing fingers centre the object between them
  const HandCoordinates at = InHand(hand_, object->position);
  object->position = object->position - at.along * Vec3{hand_.sliding[0], hand_.sliding[1], 0};
  separation_ = object->width;
  left_touch_ = right_touch_ = touch_force;
  if (hold) {
    object->held = true;
    held_offset_ = object->position - hand_.position;
  }
}

void ScriptedArm::Release() {
  if (ScriptedObject* held = HeldObject()) {
    held->held = false;
    held->position[2] = world_->SupportBelow(held->position) + held->height / 2;
  }
  left_touch_ = right_touch_ = 0;
}

ArmFeedback ScriptedArm::Separate(double width) {
  const double target = std::clamp(width, 0.0, max_separation_);
  if (target >= separation_) {
    Release();
    separation_ = target;
    return Feedback(Completion::kCompleted);
  }
  separation_ = std::max(separation_, target);
  ScriptedObject* object = ObjectBetweenFingers();
  if (object != nullptr && target < object->width) {
    CloseOn(kTouchForce, false);
  } else {
    separation_ = target;
  }
  return Feedback(Completion::kCompleted);
}

ArmFeedback ScriptedArm::CloseUntilTouch() {
  CloseOn(kTouchForce, false);
  return Feedback(Completion::kCompleted);
}

ArmFeedback ScriptedArm::Grasp() {
  if (slip_next_grasp_) {
    slip_next_grasp_ = false;
    if (ScriptedObject* object = ObjectBetweenFingers()) {
      const Vec3 across = Cross({0, 0, 1}, hand_.sliding);
      object->position = object->position + (object->width + 0.01) * across;
    }
  }
  CloseOn(kHoldForce, true);
  if (edge_touch_ >= 0 && left_touch_ > 0) {
    right_touch_ = edge_touch_;
    edge_touch_ = -1;
  }
  return Feedback(Completion::kCompleted);
}

ArmFeedback ScriptedArm::Sense() {
  return Feedback(Completion::kCompleted);
}

void ScriptedArm::FailNextMove(Completion completion, const Vec3& offset) {
  next_move_fault_ = std::make_pair(completion, offset);
}

}  // namespace mend::core::testing
