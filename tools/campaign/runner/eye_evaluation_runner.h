// The EYE's evaluation (`mend eye-eval`) on the indexed parallel runner: placement i of the
// measurement program (sim/truth/eye_evaluation.h) on a worker thread with its own World; the
// numbers do not depend on the number of workers.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_EYE_EVALUATION_RUNNER_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_EYE_EVALUATION_RUNNER_H_

#include <string>

#include "sim/truth/eye_evaluation.h"

namespace mend::campaign {

// Every placement of `config` in scene `scene` on `jobs` worker threads. Throws ModelError for
// a scene that does not load or lacks the rock.
sim::EyeEvalSummary RunEyeEvaluation(const std::string& scene, const sim::EyeEvalConfig& config,
                                     int jobs);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_EYE_EVALUATION_RUNNER_H_
