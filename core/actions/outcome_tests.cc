#include "core/actions/outcome_tests.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"
#include "core/actions/outcome_probes.h"

namespace mend::core {
namespace {

// A reading with the numbers behind it.
std::string Numbers(const char* format, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

Vec3 Palm(const HandFrame& hand, const ActionTuning& tuning) {
  return hand.position - tuning.palm_behind_grasp * hand.approach;
}

// The ARM feedback of the failed move: the last ARM reply of the failed node.
const ArmFeedback* FailedArmFeedback(const MoaInput& input) {
  for (auto it = input.replies.rbegin(); it != input.replies.rend(); ++it) {
    if (!IsEyePrimitive(it->request.kind)) return &it->arm;
  }
  return nullptr;
}

// LEFT-BUMP-TEST (side +1) or RIGHT-BUMP-TEST (side -1).
TestReading BumpTest(int side, const MoaInput& input, const ObjectDescriptor& object,
                     InformationGatherer& gatherer, const WorldModel& world,
                     const ActionTuning& tuning) {
  const HandFrame& failure = input.failure_hand;
  const HandDescriptor& hand = world.hand();
  const double travel = std::max(hand.frame.position[2], failure.position[2]) + tuning.bump_lift;
  const double shift = hand.finger_separation + tuning.pad_thickness;
  Vec3 over = failure.position + (side * shift) * HorizontalSliding(failure);
  over[2] = travel;
  Vec3 up = hand.frame.position;
  up[2] = travel;
  Vec3 down = over;
  // fingertips 5 mm above the support level: only something on the ground stops them higher
  down[2] = object.support_level + 0.005 - tuning.fingertip_beyond_grasp * failure.approach[2];
  const HandFrame frame = failure;
  const PrimitiveReply lifted = gatherer.Acquire(Primitive::MoveTo(AtPosition(frame, up)));
  if (Saturated(lifted)) {
    return TestReading::NoReading("the hand could not be lifted: " + lifted.arm.detail);
  }
  const PrimitiveReply moved = gatherer.Acquire(Primitive::MoveTo(AtPosition(frame, over)));
  if (Saturated(moved)) {
    return TestReading::Read(
        true, "bumped into something while moving over, " +
                  Millimetres(Fingertips(moved.arm.hand, tuning)[2] - object.support_level) +
                  " above the support level");
  }
  const PrimitiveReply lowered = gatherer.Acquire(Primitive::MoveTo(AtPosition(frame, down)));
  const double height = Fingertips(lowered.arm.hand, tuning)[2] - object.support_level;
  const bool bump = Saturated(lowered) && height > tuning.bump_above_ground;
  // up again, so no pad stays pressed against the object (the fingers must open afterwards)
  gatherer.Acquire(Primitive::MoveTo(AtPosition(frame, over)));
  return TestReading::Read(bump, std::string(bump ? "bump" : "no bump") + ": the fingertips " +
                                     (Saturated(lowered) ? "stopped " : "came down to ") +
                                     Millimetres(height) + " above the support level, " +
                                     Millimetres(shift) + (side > 0 ? " left" : " right") +
                                     " of the failure");
}

// CENTRE-BUMP-TEST: up, close the fingers, down where the hand was: the closed fingertips come
// down on an object that spans the hand (DOUBLE-TOUCH), on the ground beside one under a single
// finger; then the fingers reopen.
TestReading CentreBumpTest(const MoaInput& input, const ObjectDescriptor& object,
                           InformationGatherer& gatherer, const WorldModel& world,
                           const ActionTuning& tuning) {
  const HandFrame& failure = input.failure_hand;
  Vec3 up = failure.position;
  up[2] = std::max(world.hand().frame.position[2], failure.position[2]) + tuning.bump_lift;
  gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, up)));
  gatherer.Acquire(Primitive::Separate(tuning.closed_separation));
  Vec3 down = up;
  down[2] = object.support_level + 0.005 - tuning.fingertip_beyond_grasp * failure.approach[2];
  const PrimitiveReply lowered = gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, down)));
  const double height = Fingertips(lowered.arm.hand, tuning)[2] - object.support_level;
  gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, up)));
  gatherer.Acquire(Primitive::Separate(world.hand().max_separation));
  const bool bump = Saturated(lowered) && height > tuning.bump_above_ground;
  return TestReading::Read(bump, std::string(bump ? "bump" : "no bump") +
                                     ": the closed fingertips " +
                                     (Saturated(lowered) ? "stopped " : "came down to ") +
                                     Millimetres(height) + " above the support level");
}

// VISION: LOCATE-RELATIVE-TO-HAND from the approach point of where the failure left the hand.
TestReading VisionTest(const MoaInput& input, const ObjectDescriptor& object,
                       InformationGatherer& gatherer, WorldModel* world,
                       const ActionTuning& tuning) {
  const HandFrame& failure = input.failure_hand;
  const double separation = world->hand().finger_separation;
  ObjectDescriptor at_failure = object;
  at_failure.location = failure.position;
  const HandFrame look = ApproachFrame(at_failure, tuning);
  Vec3 up = world->hand().frame.position;
  up[2] = std::max(up[2], look.position[2]);
  gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, up)));
  gatherer.Acquire(Primitive::MoveTo(look));
  const PrimitiveReply seen = gatherer.Acquire(Primitive::LocateRelativeToHand(object.name));
  if (seen.eye.completion != Completion::kCompleted) {
    return TestReading::NoReading("the EYE did not find " + object.name + ": " + seen.eye.detail);
  }
  world->RecordLocation(object.name, seen.eye, "LOCATE-RELATIVE-TO-HAND");
  const Vec3 offset = seen.eye.location - failure.position;
  const double along = std::fabs(Dot(offset, HorizontalSliding(failure)));
  const double across = std::fabs(Dot(offset, HorizontalPisv(failure)));
  const bool outside =
      along > separation / 2 || across > tuning.pad_half_width + seen.eye.width / 2;
  return TestReading::Read(
      outside, Numbers("the object is %.1f mm along and %.1f mm across the sliding vector from "
                       "the hand at the failure (fingers %.1f mm apart)",
                       along * 1000, across * 1000, separation * 1000));
}

// The hand back where the failure left it before a test (MoaInput::from_failure_hand): up
// clear of where it is and of the failure point, the fingers as they were, over the point, and
// down. Nothing when it is there already, so the first test runs exactly as from the failure.
void ReturnToFailureHand(const MoaInput& input, InformationGatherer& gatherer,
                         const WorldModel& world, const ActionTuning& tuning) {
  const HandFrame& failure = input.failure_hand;
  const HandDescriptor& hand = world.hand();
  const Vec3 offset = hand.frame.position - failure.position;
  const bool fingers_as_they_were =
      input.failure_separation < 0 ||
      std::fabs(hand.finger_separation - input.failure_separation) < 0.001;
  if (std::sqrt(Dot(offset, offset)) < 0.005 && fingers_as_they_were) return;  // within 5 mm
  const double travel = std::max(hand.frame.position[2], failure.position[2]) + tuning.bump_lift;
  Vec3 up = hand.frame.position;
  up[2] = travel;
  Vec3 over = failure.position;
  over[2] = travel;
  gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, up)));
  if (!fingers_as_they_were) gatherer.Acquire(Primitive::Separate(input.failure_separation));
  gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, over)));
  gatherer.Acquire(Primitive::MoveTo(failure));
}

}  // namespace

TestReading ReadHandToGraspFeedback(std::string_view test, const MoaInput& input,
                                    const WorldModel& world, const ActionTuning& tuning) {
  if (test != "HAND-ON-OBJECT" && test != "PALM-ON-OBJECT" && test != "HAND-ON-GROUND" &&
      test != "LEFT-TOUCH-SENSOR" && test != "RIGHT-TOUCH-SENSOR") {
    return TestReading::Unknown(test);
  }
  const ObjectDescriptor* object = world.FindObject(Arg(input.call, 0));
  const ArmFeedback* feedback = FailedArmFeedback(input);
  if (object == nullptr || !object->located || feedback == nullptr) {
    return TestReading::NoReading("no located object or no ARM feedback");
  }
  const double top = object->support_level + object->height;
  const double tip = Fingertips(feedback->hand, tuning)[2];
  const double palm = Palm(feedback->hand, tuning)[2];
  const double above_support = tip - object->support_level;
  if (test == "HAND-ON-OBJECT") {
    const bool on = std::fabs(tip - top) <= tuning.on_object_tolerance &&
                    above_support > tuning.on_ground_tolerance;
    return TestReading::Read(on, Numbers("fingertips %.1f mm from the object's top (%.1f mm "
                                         "above the support level)",
                                         (tip - top) * 1000, above_support * 1000));
  }
  if (test == "PALM-ON-OBJECT") {
    // the palm reaches the top of an object between the fingers before the fingertips reach
    // its support only when the object is taller than the fingers (5.2.1): the comparison of
    // heights does not depend on a vertical error of belief, which moves top and support alike
    const double span = tuning.fingertip_beyond_grasp + tuning.palm_behind_grasp;
    const bool on = std::fabs(palm - top) <= tuning.palm_on_object_tolerance &&
                    object->height >= span - tuning.finger_span_margin;
    return TestReading::Read(on, Numbers("palm %.1f mm from the object's top; object %.1f mm "
                                         "tall, the fingers %.1f mm",
                                         (palm - top) * 1000, object->height * 1000, span * 1000));
  }
  if (test == "HAND-ON-GROUND") {
    return TestReading::Read(
        std::fabs(above_support) <= tuning.on_ground_tolerance,
        Numbers("fingertips %.1f mm above the support level", above_support * 1000));
  }
  if (test == "LEFT-TOUCH-SENSOR" || test == "RIGHT-TOUCH-SENSOR") {
    const double force = test == "LEFT-TOUCH-SENSOR" ? feedback->left_touch : feedback->right_touch;
    return TestReading::Read(force > tuning.touch_threshold, Numbers("%.2f N", force));
  }
  return TestReading::Unknown(test);
}

TestReading RunHandToGraspInformationTest(std::string_view test, const MoaInput& input,
                                          InformationGatherer& gatherer, WorldModel* world,
                                          const ActionTuning& tuning) {
  const std::optional<ProbeSpec> probe = ParseProbe(test);
  if (test != "TOUCH-TEST" && test != "LEFT-BUMP-TEST" && test != "RIGHT-BUMP-TEST" &&
      test != "CENTRE-BUMP-TEST" && test != "VISION" && !probe) {
    return TestReading::Unknown(test);
  }
  const ObjectDescriptor* found = world->FindObject(Arg(input.call, 0));
  if (found == nullptr || !found->located) return TestReading::NoReading("no located object");
  const ObjectDescriptor object = *found;
  if (input.from_failure_hand) ReturnToFailureHand(input, gatherer, *world, tuning);
  if (test == "TOUCH-TEST") return TouchAfterLift(tuning.touch_test_lift, gatherer, *world, tuning);
  if (test == "LEFT-BUMP-TEST") return BumpTest(+1, input, object, gatherer, *world, tuning);
  if (test == "RIGHT-BUMP-TEST") return BumpTest(-1, input, object, gatherer, *world, tuning);
  if (test == "CENTRE-BUMP-TEST") return CentreBumpTest(input, object, gatherer, *world, tuning);
  if (test == "VISION") return VisionTest(input, object, gatherer, world, tuning);
  return RunHandToGraspProbe(*probe, input, object, gatherer, *world, tuning);
}

TestReading RunGraspInformationTest(std::string_view test, const MoaInput& input,
                                    InformationGatherer& gatherer, WorldModel* world,
                                    const ActionTuning& tuning) {
  if (test != "PISV-BUMP-TEST") return TestReading::Unknown(test);
  const ObjectDescriptor* found = world->FindObject(Arg(input.call, 0));
  if (found == nullptr || !found->located) return TestReading::NoReading("no located object");
  const HandFrame start = world->hand().frame;
  const Vec3 pisv = HorizontalPisv(start);
  const ObjectDescriptor object = *found;
  const double travel = object.support_level + object.height + tuning.bump_lift;
  const double down =
      object.support_level + 0.005 - tuning.fingertip_beyond_grasp * start.approach[2];
  const int probes = std::max(1, static_cast<int>(tuning.pisv_bump_distance / tuning.bump_step));
  Vec3 up = start.position;
  up[2] = std::max(up[2], travel);
  gatherer.Acquire(Primitive::MoveTo(AtPosition(start, up)));
  // fingers kept closed: probe beside the hand, nearest first, one side then the other; the
  // closed fingertips come down on the object's top where it lies (5.3, Fig 5.11)
  for (int side : {+1, -1}) {
    for (int k = 1; k <= probes; ++k) {
      Vec3 over = start.position + (side * k * tuning.bump_step) * pisv;
      over[2] = travel;
      gatherer.Acquire(Primitive::MoveTo(AtPosition(start, over)));
      Vec3 low = over;
      low[2] = down;
      const PrimitiveReply lowered = gatherer.Acquire(Primitive::MoveTo(AtPosition(start, low)));
      const double height = Fingertips(lowered.arm.hand, tuning)[2] - object.support_level;
      gatherer.Acquire(Primitive::MoveTo(AtPosition(start, over)));
      if (!Saturated(lowered) || height <= tuning.bump_above_ground) continue;
      // the fingertips came down on the near part of its top: its centre lies further out,
      // by about half its size
      Vec3 estimate = lowered.arm.hand.position + (side * object.width / 2) * pisv;
      estimate[2] = object.location[2];
      ObjectDescriptor& descriptor = world->Object(found->name);
      descriptor.location = estimate;
      descriptor.located_by = "PISV-BUMP-TEST";
      return TestReading::Read(
          side > 0, "bump " + Millimetres(height) + " above the support level, " +
                        Millimetres(k * tuning.bump_step) + " along " + (side > 0 ? "+" : "-") +
                        "PISV; the object's location corrected to " + FormatVec3(estimate));
    }
  }
  return TestReading::NoReading("no bump within " + Millimetres(tuning.pisv_bump_distance) +
                                " on either side");
}

}  // namespace mend::core
