// libFuzzer target for core/plan/plan_parser.cc (and core/plan/plan_lexer.cc), with the plans
// validated against an empty knowledge base (core/plan/plan_validator.cc: call cycles, depth).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/plan/plan_parser.h"
#include "core/plan/plan_validator.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<mend::core::Diagnostic> diagnostics;
  const mend::core::PlanLibrary plans =
      mend::core::ParsePlansPartially(text, "fuzz.plan", &diagnostics);
  mend::fuzz::CheckDiagnostics(!mend::core::HasErrors(diagnostics), diagnostics);
  const std::vector<mend::core::Diagnostic> checked =
      mend::core::ValidatePlans(plans, mend::core::KnowledgeBase());
  mend::fuzz::CheckDiagnostics(!mend::core::HasErrors(checked), checked);
  return 0;
}
