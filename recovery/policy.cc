#include "recovery/policy.h"

#include <utility>

#include "recovery/mend_recovery_handler.h"
#include "recovery/moa_recovery_handler.h"
#include "recovery/replan_recovery_handler.h"
#include "recovery/retry_recovery_handler.h"

namespace mend::recovery {
namespace {

// Policy `none`: achieves false preconditions as core does, aborts at the first failure.
class NoneRecoveryHandler : public RecordingRecoveryHandler {
 public:
  core::RecoveryDecision Recover(core::RecoveryContext& context) override {
    RecoveryEpisode episode = StartEpisode(context);
    episode.decision = RecoveryEpisode::Decision::kAborted;
    episode.why = "policy none: abort at the first failure";
    Record(episode);
    return core::RecoveryDecision::Abort(
        core::AbortReport(context, "Policy none: no recovery attempted; human aid requested."));
  }
};

constexpr std::pair<Policy, std::string_view> kPolicies[] = {{Policy::kNone, "none"},
                                                             {Policy::kRetry, "retry"},
                                                             {Policy::kReplan, "replan"},
                                                             {Policy::kFra, "fra"},
                                                             {Policy::kMoa, "moa"},
                                                             {Policy::kMend, "mend"},
                                                             {Policy::kMoaBayes, "moa-bayes"},
                                                             {Policy::kMendBayes, "mend-bayes"}};

const OutcomeModels& ModelsOf(const PolicyOptions& options) {
  static const OutcomeModels kNoModels;
  return options.outcome_models != nullptr ? *options.outcome_models : kNoModels;
}

}  // namespace

std::string_view PolicyName(Policy policy) {
  for (const auto& [value, name] : kPolicies) {
    if (value == policy) return name;
  }
  return "none";
}

std::optional<Policy> ParsePolicy(std::string_view name) {
  for (const auto& [value, spelled] : kPolicies) {
    if (spelled == name) return value;
  }
  return std::nullopt;
}

bool UsesOutcomeModels(Policy policy) {
  return policy == Policy::kMoa || policy == Policy::kMend || policy == Policy::kMoaBayes ||
         policy == Policy::kMendBayes;
}

std::vector<std::string> PolicyNames() {
  std::vector<std::string> names;
  for (const auto& [value, name] : kPolicies) names.emplace_back(name);
  return names;
}

std::unique_ptr<RecordingRecoveryHandler> MakeRecoveryHandler(Policy policy,
                                                              const PolicyOptions& options) {
  switch (policy) {
    case Policy::kNone:
      return std::make_unique<NoneRecoveryHandler>();
    case Policy::kRetry:
      return std::make_unique<RetryRecoveryHandler>(options.retry_limit, options.fra);
    case Policy::kReplan:
      return std::make_unique<ReplanRecoveryHandler>(options.fra);
    case Policy::kFra:
      return std::make_unique<FraRecoveryHandler>(options.fra);
    case Policy::kMoa:
      return std::make_unique<MoaRecoveryHandler>(ModelsOf(options), options.fra);
    case Policy::kMend:
      return std::make_unique<MendRecoveryHandler>(ModelsOf(options), options.fra);
    case Policy::kMoaBayes:
      return std::make_unique<MoaRecoveryHandler>(ModelsOf(options), options.fra, options.bayes);
    case Policy::kMendBayes:
      return std::make_unique<MendRecoveryHandler>(ModelsOf(options), options.fra, options.bayes);
  }
  return std::make_unique<NoneRecoveryHandler>();
}

}  // namespace mend::recovery
