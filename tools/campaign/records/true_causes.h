// The true causes of a campaign trial's failures, for scoring only: derived from the injected
// errors of the sampled world and from physics at the failure, never from what MEND believed.
// Every rule is in true_causes.cc and in the README ("How a diagnosis is scored"); a cause is
// written "REASON@ACTION", the leaf of an explanation chain without arguments, e.g.
// "SERVO-ERROR@MOVE-HAND-TO-GRASP", "INACCURACY@LOCATE", "MOVABLE@LIFT".
#ifndef MEND_TOOLS_CAMPAIGN_RECORDS_TRUE_CAUSES_H_
#define MEND_TOOLS_CAMPAIGN_RECORDS_TRUE_CAUSES_H_

#include <optional>
#include <string>
#include <vector>

#include "recovery/explanation.h"
#include "tools/campaign/trial/policy_run.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign {

// The physical thresholds the rules use (mjcf/README.md, "The numbers behind the model").
inline constexpr double kOpenHand = 0.13;      // m between the pads of the open hand
inline constexpr double kGripForce = 9.0;      // N each pad presses with
inline constexpr double kRockDensity = 2600;   // kg/m^3 of a rock without a given mass
inline constexpr double kMaxPayload = 3.0;     // kg the arm lifts (a 3 kg cube: 17.5 of 20 cm)
inline constexpr double kGraspMargin = 0.015;  // m of LOCATE error the open hand absorbs
// The stereo head's nominal position (mjcf/jpl_robot.xml, head_tilt): the rotation of a
// calibration error turns the lines of sight about it.
inline constexpr double kHeadPosition[3] = {0.05, 0.35, 1.2};

// "REASON@ACTION" of an explanation's leaf, e.g. "INACCURACY@LOCATE"; empty for none.
std::string CauseKey(const recovery::Explanation& explanation);

// How far the camera calibration error moves LOCATE's estimate of the rock, horizontally (m):
// the head's offset plus its rotation crossed with the line of sight (thesis 2.3.2).
double CalibrationDisplacement(const WorldSample& sample);

// The true causes of the failure of episode `index` of `run` in the world `sample` drew.
std::vector<std::string> TrueCauses(const WorldSample& sample, const PolicyRun& run, size_t index);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RECORDS_TRUE_CAUSES_H_
