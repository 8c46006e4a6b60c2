#include "tools/campaign/trial/outcome_models.h"

#include <iostream>

#include "core/diagnostic.h"
#include "recovery/outcome_model_parser.h"

namespace mend::campaign {

std::optional<recovery::OutcomeModels> LoadOutcomeModels(const std::string& data_dir,
                                                         const core::Knowledge& knowledge) {
  core::Parsed<recovery::OutcomeModels> models =
      recovery::LoadOutcomeModelFiles(recovery::DefaultOutcomeModelFiles(data_dir), knowledge);
  for (const core::Diagnostic& d : models.diagnostics) std::cerr << FormatDiagnostic(d) << "\n";
  if (!models.ok()) return std::nullopt;
  return std::move(*models.value);
}

}  // namespace mend::campaign
