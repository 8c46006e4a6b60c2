// libFuzzer target for recovery/outcome_model_parser.cc.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/fuzz_check.h"
#include "recovery/outcome_model_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const mend::core::Parsed<mend::recovery::OutcomeModels> parsed =
      mend::recovery::ParseOutcomeModels(text, "fuzz.kb");
  mend::fuzz::CheckDiagnostics(parsed.ok(), parsed.diagnostics);
  if (parsed.ok()) {
    for (const mend::recovery::OutcomeModel& model : parsed.value->models) model.Matrix();
  }
  return 0;
}
