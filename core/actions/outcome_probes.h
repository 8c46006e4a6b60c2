// A family of parametrised information-gathering probes for MOVE-HAND-TO-GRASP's failure
// states (ours, issue 21 section 3): outcome discovery runs each of them from the restored
// failure state to find one that separates states the tests of Fig 5.6 cannot (the thesis's
// Fig 5.8 from DOUBLE-TOUCH); an outcome model may then name one as an ACQUIRE test. Each is
// a real movement of the arm, read from feedback and belief only, never truth.
//
// Names carry the parameter, in millimetres with its sign, so a model can name a member:
//   ALONG-PROBE+6   up, fingers closed, the closed fingertips lowered on both sides of the
//                   failure along the sliding vector, their near edge 6 mm beyond where each
//                   pad's inner face was; true when both sides bump (the object reaches past
//                   both pads by that much: it spans the open hand)
//   ACROSS-PROBE+10 the same across the sliding vector (PISV), the near edge 10 mm beyond the
//                   pads' side edges
//   TOUCH-PROBE+20  TOUCH-TEST with the hand lifted 20 mm (not TOUCH-TEST's 10) before closing
#ifndef MEND_CORE_ACTIONS_OUTCOME_PROBES_H_
#define MEND_CORE_ACTIONS_OUTCOME_PROBES_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/actions/action_routines.h"
#include "core/actions/action_tuning.h"
#include "core/actions/information_gatherer.h"

namespace mend::core {

struct ProbeSpec {
  enum class Kind { kAlong, kAcross, kTouch };
  Kind kind = Kind::kAlong;
  int millimetres = 0;  // the offset (ALONG, ACROSS) or the lift (TOUCH)
};

// "ALONG-PROBE+6" -> {kAlong, 6}; nullopt when `name` is no member of the family (the sign is
// required; -99 to +99 mm, and a TOUCH-PROBE's lift is not negative).
std::optional<ProbeSpec> ParseProbe(std::string_view name);

// The name of `spec`: ProbeName(*ParseProbe(n)) == n for every member.
std::string ProbeName(const ProbeSpec& spec);

// The members outcome discovery tries by default (`mend discover --probes family`).
std::vector<std::string> ProbeFamily();

// Runs the probe `spec` after a failed MOVE-HAND-TO-GRASP of the object `object` (located in
// belief), from the hand where it is (the caller returns it to the failure first). The bumps
// end above the failure with the fingers reopened to the separation they had; TOUCH-PROBE
// ends as TOUCH-TEST does.
TestReading RunHandToGraspProbe(const ProbeSpec& spec, const MoaInput& input,
                                const ObjectDescriptor& object, InformationGatherer& gatherer,
                                const WorldModel& world, const ActionTuning& tuning);

// TOUCH-TEST's movement with a lift of `lift` (m): up, close and squeeze, read, reopen fully.
TestReading TouchAfterLift(double lift, InformationGatherer& gatherer, const WorldModel& world,
                           const ActionTuning& tuning);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_OUTCOME_PROBES_H_
