// Recovery policies, chosen with `--policy`: `none` aborts at the first failure; `retry`
// repeats the failed action and `replan` locates again and re-enters the plan (the baselines of
// thesis 1.3, no failure analysis); `fra` is failure reason analysis with PLAN-PATCHER (chapter
// 4); `moa` multiple outcome analysis alone (chapter 5); `mend` both, joined by DECIDER (5.5);
// `moa-bayes` and `mend-bayes` the last two with the probabilistic MOA (issue 21).
#ifndef MEND_RECOVERY_POLICY_H_
#define MEND_RECOVERY_POLICY_H_

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "recovery/bayes_outcome_analysis.h"
#include "recovery/fra_recovery_handler.h"
#include "recovery/outcome_model.h"
#include "recovery/recording_recovery_handler.h"

namespace mend::recovery {

enum class Policy {
  kNone,    // abort at the first failure, asking for human aid
  kRetry,   // repeat the failed action, at most retry_limit times each
  kReplan,  // discard the failed action's beliefs, LOCATE again, re-enter the plan (PLANEX)
  kFra,     // failure reason analysis + PLAN-PATCHER
  kMoa,     // multiple outcome analysis + the outcome's recovery
  kMend,    // FRA, DECIDER, MOA for COMPLEX reasons, PLAN-PATCHER
  // issue 21: the same, with the probabilistic MOA (recovery/bayes_outcome_analysis.h)
  kMoaBayes,   // kMoa with it
  kMendBayes,  // kMend with it
};

// "none", "retry", "replan", "fra", "moa", "mend", "moa-bayes", "mend-bayes".
std::string_view PolicyName(Policy policy);

// The policy spelled `name`, or nothing.
std::optional<Policy> ParsePolicy(std::string_view name);

// Whether `policy` runs multiple outcome analysis (and so needs the outcome models).
bool UsesOutcomeModels(Policy policy);

// Every policy name, in declaration order (for --help and "did you mean").
std::vector<std::string> PolicyNames();

struct PolicyOptions {
  FraOptions fra;  // the recovery budget (every policy but none)
  // kRetry: how many times the same failed action is repeated per trial.
  int retry_limit = 2;
  // The outcome models for kMoa and kMend (not owned; must outlive the handler). None: no
  // action has a model, so MOA never applies.
  const OutcomeModels* outcome_models = nullptr;
  // kMoaBayes and kMendBayes: the probabilistic MOA's options.
  BayesOptions bayes;
};

// A new handler for `policy`, one per trial (or Reset between trials); its episodes() say
// what it did.
std::unique_ptr<RecordingRecoveryHandler> MakeRecoveryHandler(Policy policy,
                                                              const PolicyOptions& options = {});

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_POLICY_H_
