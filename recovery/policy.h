// Recovery policies, chosen by name with `--policy`, from a registry that every policy joins
// with one MEND_REGISTER_POLICY in its own file (recovery/policies/, README.md there): the
// built-ins are `none` (abort at the first failure), `retry` and `replan` (the baselines of
// thesis 1.3, no failure analysis), `fra` (failure reason analysis with PLAN-PATCHER, chapter
// 4), `moa` (multiple outcome analysis alone, chapter 5), `mend` (both, joined by DECIDER, 5.5)
// and `moa-bayes`, `mend-bayes` (the last two with the probabilistic MOA, issue 21). --help,
// "did you mean", the config check, the summary and the report read the names from here.
#ifndef MEND_RECOVERY_POLICY_H_
#define MEND_RECOVERY_POLICY_H_

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "recovery/bayes_outcome_analysis.h"
#include "recovery/fra_recovery_handler.h"
#include "recovery/outcome_model.h"
#include "recovery/recording_recovery_handler.h"

namespace mend::recovery {

struct PolicyOptions {
  FraOptions fra;  // the recovery budget (every policy but none)
  // retry: how many times the same failed action is repeated per trial.
  int retry_limit = 2;
  // The outcome models for the policies that run MOA (not owned; must outlive the handler).
  // None: no action has a model, so MOA never applies.
  const OutcomeModels* outcome_models = nullptr;
  // moa-bayes and mend-bayes: the probabilistic MOA's options.
  BayesOptions bayes;

  // The outcome models, or an empty set when none were given.
  const OutcomeModels& models() const;
};

// A new handler for one trial (or Reset between trials); its episodes() say what it did.
using PolicyFactory =
    std::function<std::unique_ptr<RecordingRecoveryHandler>(const PolicyOptions& options)>;

struct PolicyEntry {
  std::string name;                  // as `--policy` spells it: lower case, e.g. "mend-bayes"
  std::string help;                  // one line for --help: what it does on a failure
  int rank = 100;                    // the order of the lists (then the name): built-ins 0-99
  bool uses_outcome_models = false;  // it runs multiple outcome analysis
  PolicyFactory make;
};

// Adds `entry` to the registry (at static initialisation, through MEND_REGISTER_POLICY). A
// second policy of the same name, an empty name or no factory is a programming error: it is
// reported on stderr and the program aborts.
bool RegisterPolicy(PolicyEntry entry);

// The policy registered as `name` (exact spelling), or null.
const PolicyEntry* FindPolicy(std::string_view name);

// Every registered policy, by rank and then name (for --help and "did you mean").
std::vector<const PolicyEntry*> RegisteredPolicies();
std::vector<std::string> PolicyNames();

// Whether policy `name` runs multiple outcome analysis (and so needs the outcome models);
// false for a name not registered.
bool UsesOutcomeModels(std::string_view name);

// A new handler for policy `name`. Throws std::invalid_argument for a name not registered.
std::unique_ptr<RecordingRecoveryHandler> MakeRecoveryHandler(std::string_view name,
                                                              const PolicyOptions& options = {});

}  // namespace mend::recovery

// Registers a policy from its own .cc file in recovery/policies/: `id` is a C++ identifier
// unique to the file, the rest a PolicyEntry's initialiser, e.g.
//   MEND_REGISTER_POLICY(kRetryFra, {"retry-fra", "repeat once, then FRA", 100, false,
//                                    [](const PolicyOptions& o) { return ...; }});
#define MEND_REGISTER_POLICY(id, ...)                                              \
  namespace {                                                                      \
  [[maybe_unused]] const bool id =                                                 \
      ::mend::recovery::RegisterPolicy(::mend::recovery::PolicyEntry __VA_ARGS__); \
  }

#endif  // MEND_RECOVERY_POLICY_H_
