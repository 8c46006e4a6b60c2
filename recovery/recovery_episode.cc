#include "recovery/recovery_episode.h"

namespace mend::recovery {

std::string_view DecisionName(RecoveryEpisode::Decision decision) {
  switch (decision) {
    case RecoveryEpisode::Decision::kPatched:
      return "patched";
    case RecoveryEpisode::Decision::kHumanAid:
      return "human_aid";
    case RecoveryEpisode::Decision::kBudgetExhausted:
      return "budget_exhausted";
    case RecoveryEpisode::Decision::kAborted:
      return "aborted";
    case RecoveryEpisode::Decision::kPolicyError:
      return "policy_error";
    case RecoveryEpisode::Decision::kPolicyTimeout:
      return "policy_timeout";
  }
  return "aborted";
}

std::string_view TrialStatusName(TrialStatus status) {
  switch (status) {
    case TrialStatus::kSuccess:
      return "success";
    case TrialStatus::kHumanAid:
      return "human_aid";
    case TrialStatus::kAborted:
      return "aborted";
    case TrialStatus::kBudgetExhausted:
      return "budget_exhausted";
    case TrialStatus::kPolicyError:
      return "policy_error";
    case TrialStatus::kPolicyTimeout:
      return "policy_timeout";
  }
  return "aborted";
}

TrialStatus StatusOf(const core::RunResult& result, const std::vector<RecoveryEpisode>& episodes) {
  if (result.status == core::RunStatus::kAchieved) return TrialStatus::kSuccess;
  if (episodes.empty() || !result.failed_node ||
      episodes.back().failed_node != *result.failed_node) {
    return TrialStatus::kAborted;
  }
  switch (episodes.back().decision) {
    case RecoveryEpisode::Decision::kHumanAid:
      return TrialStatus::kHumanAid;
    case RecoveryEpisode::Decision::kBudgetExhausted:
      return TrialStatus::kBudgetExhausted;
    case RecoveryEpisode::Decision::kPolicyError:
      return TrialStatus::kPolicyError;
    case RecoveryEpisode::Decision::kPolicyTimeout:
      return TrialStatus::kPolicyTimeout;
    case RecoveryEpisode::Decision::kPatched:
    case RecoveryEpisode::Decision::kAborted:
      return TrialStatus::kAborted;
  }
  return TrialStatus::kAborted;
}

}  // namespace mend::recovery
