// A campaign config's servo injections checked against the actions its trials run: an
// injection must name an action of the JPL library (core/actions/jpl_actions.h) that sends
// MOVETOs, and one of the motions that action sends, else it would be sampled, listed and
// scored as a SERVO-ERROR that never happens.
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_INJECTION_TARGETS_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_INJECTION_TARGETS_H_

#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// One error per injection of `config` whose `action` is no action of the library or sends no
// MOVETO, or whose `motion` is not below the action's core::ActionRoutines::MaxMoves(); each
// "FILE:LINE: error: servo.injection[I].KEY: ...". Empty when every injection can happen.
std::vector<ConfigError> CheckInjectionTargets(const CampaignConfig& config);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_INJECTION_TARGETS_H_
