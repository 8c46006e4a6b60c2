// The outcome models MEND's multiple outcome analysis reads, loaded for a trial.
#ifndef MEND_TOOLS_CAMPAIGN_TRIAL_OUTCOME_MODELS_H_
#define MEND_TOOLS_CAMPAIGN_TRIAL_OUTCOME_MODELS_H_

#include <optional>
#include <string>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model.h"

namespace mend::campaign {

// The shipped outcome models (core/knowledge/outcomes/*.kb under `data_dir`) checked against
// `knowledge`; their diagnostics go to stderr and nothing is returned when any is an error.
std::optional<recovery::OutcomeModels> LoadOutcomeModels(const std::string& data_dir,
                                                         const core::Knowledge& knowledge);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_TRIAL_OUTCOME_MODELS_H_
