// The true causes of a campaign trial's failures, for scoring only: derived from the injected
// errors of the sampled world and from physics at the failure, never from what MEND believed.
// Every rule is in true_causes.cc and in the README ("How a diagnosis is scored"); a cause is
// written "REASON@ACTION", the leaf of an explanation chain without arguments, e.g.
// "SERVO-ERROR@MOVE-HAND-TO-GRASP", "INACCURACY@LOCATE", "MOVABLE@LIFT".
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_TRUE_CAUSES_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_TRUE_CAUSES_H_

#include <optional>
#include <string>
#include <vector>

#include "core/world/descriptors.h"
#include "recovery/explanation.h"
#include "sim/truth/ground_truth.h"
#include "tools/campaign/trial/policy_run.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign {

// The physical thresholds the rules use (mjcf/README.md, "The numbers behind the model").
inline constexpr double kOpenHand = 0.13;      // m between the pads of the open hand
inline constexpr double kGripForce = 9.0;      // N each pad presses with
inline constexpr double kRockDensity = 2600;   // kg/m^3 of a rock without a given mass
inline constexpr double kMaxPayload = 3.0;     // kg the arm lifts (a 3 kg cube: 17.5 of 20 cm)
inline constexpr double kGraspMargin = 0.015;  // m of LOCATE error the open hand absorbs
// m from the grasp point up to the palm's face (mjcf/jpl_robot.xml: grasp_site 0.12 along the
// approach, the palm's face 0.065), and the MOVETO tolerance beyond which a hand the palm stopped
// short reports TOLERANCE-EXCEEDED (sim::ArmConfig::position_tolerance).
inline constexpr double kPalmAboveGrasp = 0.055;
inline constexpr double kMoveToTolerance = 0.01;
// A look that did not find the rock failed because it was occluded when the robot's own body
// hid at least this fraction of it from one camera (rule 10; sim/truth/rock_visibility.h).
inline constexpr double kOccludedFraction = 0.1;

// "REASON@ACTION" of an explanation's leaf, e.g. "INACCURACY@LOCATE"; empty for none.
std::string CauseKey(const recovery::Explanation& explanation);

// Why `estimate` (MEND's descriptor of a rock) misplaces the grasp of the rock as `rock` was
// when the estimate was made: its centre more than kGraspMargin off horizontally, the
// fingertips of its grasp frame below the rock's bottom or within kReachPast of its top, the
// palm's face sent more than kMoveToTolerance into the rock's top (of a rock the palm clears
// when the estimate is right; seed 1 trial 7: an 11 cm rock's centre seen 12 mm low), or the
// rock longer than the open hand across the believed grasp direction while its narrower
// footprint fits (`narrow_footprint`, m). Empty when the estimate is good enough.
std::string LocateInaccuracy(const core::ObjectDescriptor& estimate, const sim::GeomShape& rock,
                             double narrow_footprint);

// Why `estimate` makes GRASP's IN-HAND check (core/actions/grasp.cc) fail on a rock held
// between the pads: its width more than ActionTuning::in_hand_width_tolerance wider than the
// rock's narrower footprint (`narrow_footprint`, m), the width the squeezing pads turn it to
// (seed 47 trial 2: fingers closed to 42.6 mm on a 41.3 mm side, a 60 mm width believed).
// Empty when it is not.
std::string WidthInaccuracy(const core::ObjectDescriptor& estimate, double narrow_footprint);

// The true causes of the failure of episode `index` of `run` in the world `sample` drew.
std::vector<std::string> TrueCauses(const WorldSample& sample, const PolicyRun& run, size_t index);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_TRUE_CAUSES_H_
