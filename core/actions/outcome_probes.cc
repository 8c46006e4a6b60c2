#include "core/actions/outcome_probes.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "core/actions/fra_tests.h"
#include "core/actions/grasp_geometry.h"

namespace mend::core {
namespace {

struct KindName {
  ProbeSpec::Kind kind;
  const char* prefix;
};
constexpr KindName kKinds[] = {{ProbeSpec::Kind::kAlong, "ALONG-PROBE"},
                               {ProbeSpec::Kind::kAcross, "ACROSS-PROBE"},
                               {ProbeSpec::Kind::kTouch, "TOUCH-PROBE"}};

// One side of a two-sided bump: where the closed fingertips came down.
struct SideBump {
  bool bump = false;
  std::string text;
};

// The closed fingertips over `centre` (at `travel`), down to just above the support level, and
// up again: a stop well above the ground is a bump; so is a stop on the way over.
SideBump BumpAt(const Vec3& centre, double travel, const HandFrame& failure,
                const ObjectDescriptor& object, InformationGatherer& gatherer,
                const ActionTuning& tuning) {
  Vec3 over = centre;
  over[2] = travel;
  const PrimitiveReply moved = gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, over)));
  if (Saturated(moved)) {
    return {true, "stopped on the way over, " +
                      Millimetres(Fingertips(moved.arm.hand, tuning)[2] - object.support_level) +
                      " above the support level"};
  }
  Vec3 down = over;
  down[2] = object.support_level + 0.005 - tuning.fingertip_beyond_grasp * failure.approach[2];
  const PrimitiveReply lowered = gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, down)));
  const double height = Fingertips(lowered.arm.hand, tuning)[2] - object.support_level;
  gatherer.Acquire(Primitive::MoveTo(AtPosition(failure, over)));
  const bool bump = Saturated(lowered) && height > tuning.bump_above_ground;
  return {bump, std::string(bump ? "bump at " : (Saturated(lowered) ? "stopped at " : "down to ")) +
                    Millimetres(height)};
}

// ALONG- / ACROSS-PROBE: both sides of the failure along `axis`, the closed fingertips' near
// edge `reach` from the hand's centre.
TestReading TwoSidedBump(const ProbeSpec& spec, const MoaInput& input,
                         const ObjectDescriptor& object, InformationGatherer& gatherer,
                         const WorldModel& world, const ActionTuning& tuning) {
  const HandFrame& failure = input.failure_hand;
  const double separation = world.hand().finger_separation;
  const double offset = spec.millimetres / 1000.0;
  const bool along = spec.kind == ProbeSpec::Kind::kAlong;
  const Vec3 axis = along ? HorizontalSliding(failure) : HorizontalPisv(failure);
  // the closed fingers' half-extent along the axis, and their near edge from the centre
  const double half =
      along ? tuning.closed_separation / 2 + tuning.pad_thickness : tuning.pad_half_width;
  const double reach = (along ? separation / 2 : tuning.pad_half_width) + offset;
  const double travel =
      std::max(world.hand().frame.position[2], failure.position[2]) + tuning.bump_lift;
  gatherer.Acquire(Primitive::MoveTo(AtHeight(failure, travel)));
  gatherer.Acquire(Primitive::Separate(tuning.closed_separation));
  SideBump sides[2];
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? 1 : -1;
    sides[i] = BumpAt(failure.position + (side * (reach + half)) * axis, travel, failure, object,
                      gatherer, tuning);
  }
  gatherer.Acquire(Primitive::MoveTo(AtHeight(failure, travel)));
  gatherer.Acquire(Primitive::Separate(separation));
  const bool spans = sides[0].bump && sides[1].bump;
  const char* name = along ? "sliding vector" : "PISV";
  return TestReading::Read(
      spans, std::string(spans ? "spans" : "does not span") + ": the closed fingertips " +
                 Millimetres(offset) + " beyond the pads along +/- the " + name + ": + side " +
                 sides[0].text + ", - side " + sides[1].text + " above the support level");
}

}  // namespace

std::optional<ProbeSpec> ParseProbe(std::string_view name) {
  for (const KindName& kind : kKinds) {
    const std::string_view prefix = kind.prefix;
    if (name.substr(0, prefix.size()) != prefix) continue;
    const std::string_view number = name.substr(prefix.size());
    if (number.size() < 2 || number.size() > 3 || (number[0] != '+' && number[0] != '-')) {
      return std::nullopt;
    }
    if (!std::all_of(number.begin() + 1, number.end(),
                     [](char c) { return c >= '0' && c <= '9'; })) {
      return std::nullopt;
    }
    if (number.size() == 3 && number[1] == '0') return std::nullopt;  // "+07": spelled "+7"
    const int value = std::atoi(std::string(number.substr(1)).c_str());
    ProbeSpec spec{kind.kind, number[0] == '-' ? -value : value};
    if (spec.kind == ProbeSpec::Kind::kTouch && spec.millimetres < 0) return std::nullopt;
    // one spelling per member: "+0", never "-0"
    if (value == 0 && number[0] == '-') return std::nullopt;
    return spec;
  }
  return std::nullopt;
}

std::string ProbeName(const ProbeSpec& spec) {
  for (const KindName& kind : kKinds) {
    if (kind.kind != spec.kind) continue;
    char text[48];
    std::snprintf(text, sizeof text, "%s%+d", kind.prefix, spec.millimetres);
    return text;
  }
  return "";
}

std::vector<std::string> ProbeFamily() {
  std::vector<std::string> names;
  for (int mm : {-9, -7, -6, -5, -4, -3, -2, -1, 2})
    names.push_back(ProbeName({ProbeSpec::Kind::kAlong, mm}));
  for (int mm : {0, 10}) names.push_back(ProbeName({ProbeSpec::Kind::kAcross, mm}));
  for (int mm : {0, 20, 40}) names.push_back(ProbeName({ProbeSpec::Kind::kTouch, mm}));
  return names;
}

TestReading TouchAfterLift(double lift, InformationGatherer& gatherer, const WorldModel& world,
                           const ActionTuning& tuning) {
  // pads pressed on the ground stall on its friction (outcome discovery: a third of IN-GRASP
  // read false without the lift)
  HandFrame lifted = world.hand().frame;
  lifted.position[2] += lift;
  gatherer.Acquire(Primitive::MoveTo(lifted));
  // closing until the first touch stops at the threshold's force, which a grazing contact can
  // lose again (outcome discovery): close and squeeze, as GRASP does
  const PrimitiveReply closed = gatherer.Acquire(Primitive::Grasp());
  const bool touch =
      TouchFelt(closed.arm, tuning) && closed.arm.finger_separation >= tuning.closed_separation;
  gatherer.Acquire(Primitive::Separate(world.hand().max_separation));
  char text[160];
  std::snprintf(text, sizeof text,
                "touch L %.1f N R %.1f N at a separation of %.1f mm; fingers reopened",
                closed.arm.left_touch, closed.arm.right_touch, closed.arm.finger_separation * 1000);
  return TestReading::Read(touch, text);
}

TestReading RunHandToGraspProbe(const ProbeSpec& spec, const MoaInput& input,
                                const ObjectDescriptor& object, InformationGatherer& gatherer,
                                const WorldModel& world, const ActionTuning& tuning) {
  if (spec.kind == ProbeSpec::Kind::kTouch) {
    TestReading reading = TouchAfterLift(spec.millimetres / 1000.0, gatherer, world, tuning);
    reading.detail += " (lifted " + Millimetres(spec.millimetres / 1000.0) + " first)";
    return reading;
  }
  return TwoSidedBump(spec, input, object, gatherer, world, tuning);
}

}  // namespace mend::core
