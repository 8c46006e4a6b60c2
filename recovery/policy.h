// Recovery policies, chosen with `--policy` (issue 5): `none` aborts at the first failure;
// `fra` is failure reason analysis with PLAN-PATCHER (chapter 4). Issue 6 adds `moa` and `mend`.
#ifndef MEND_RECOVERY_POLICY_H_
#define MEND_RECOVERY_POLICY_H_

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "recovery/fra_recovery_handler.h"
#include "recovery/recording_recovery_handler.h"

namespace mend::recovery {

enum class Policy {
  kNone,  // abort at the first failure, asking for human aid
  kFra,   // failure reason analysis + PLAN-PATCHER
};

// "none", "fra".
std::string_view PolicyName(Policy policy);

// The policy spelled `name` ("none", "fra"), or nothing.
std::optional<Policy> ParsePolicy(std::string_view name);

// Every policy name, in declaration order (for --help and "did you mean").
std::vector<std::string> PolicyNames();

struct PolicyOptions {
  FraOptions fra;  // for kFra: the recovery budget
};

// A new handler for `policy`, one per trial (or Reset between trials); its episodes() say
// what it did.
std::unique_ptr<RecordingRecoveryHandler> MakeRecoveryHandler(Policy policy,
                                                              const PolicyOptions& options = {});

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_POLICY_H_
