// The plan-file parser: text -> plans, or every diagnostic the file has. Checks what a plan
// file can check alone (syntax, case of names, declared parameters, duplicates); references to
// actions and other plans are checked by ValidatePlans (core/plan/plan_validator.h).
#ifndef MEND_CORE_PLAN_PLAN_PARSER_H_
#define MEND_CORE_PLAN_PLAN_PARSER_H_

#include <string>
#include <string_view>

#include "core/diagnostic.h"
#include "core/plan/plan.h"

namespace mend::core {

// Parses the plan file `text` (called `file` in diagnostics); plans only when error-free.
Parsed<PlanLibrary> ParsePlans(std::string_view text, const std::string& file);

// As ParsePlans, but returns the plans that parsed without error even when others did not
// (for checking those further); every diagnostic goes to `diagnostics`.
PlanLibrary ParsePlansPartially(std::string_view text, const std::string& file,
                                std::vector<Diagnostic>* diagnostics);

}  // namespace mend::core

#endif  // MEND_CORE_PLAN_PLAN_PARSER_H_
