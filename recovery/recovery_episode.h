// What a recovery policy did about one failure: the failure tree, the explanation chosen and
// the others that survived, DECIDER's class, the multiple outcome analysis, the patch and the
// decision (for reports, JSON and pictures); and the status a trial ends with.
#ifndef MEND_RECOVERY_RECOVERY_EPISODE_H_
#define MEND_RECOVERY_RECOVERY_EPISODE_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/exec/executive.h"
#include "recovery/explanation.h"
#include "recovery/failure_tree.h"
#include "recovery/multiple_outcome_analysis.h"

namespace mend::recovery {

struct RecoveryEpisode {
  enum class Decision {
    kPatched,          // recovery steps spliced in after the failed node
    kHumanAid,         // a constraint error, or no explanation, or no patch: abort, ask
    kBudgetExhausted,  // a patch was found but the trial's recovery budget is spent
    kAborted,          // policy `none`: no recovery attempted
    // An external policy's fault (tools/campaign/external/): a reply that breaks the protocol,
    // a process that died, or no reply in time. `why` says which.
    kPolicyError,
    kPolicyTimeout,
  };

  int failed_node = -1;
  std::string failed_label;   // NODE-C
  std::string failed_action;  // "MOVE-HAND-TO-GRASP(ROCK1)"
  std::string failure;        // core::ToString(NodeFailure)
  FailureTree tree;
  std::optional<Explanation> chosen;
  std::vector<Explanation> alternatives;
  std::string decider;                     // DECIDER's class of the chosen reason (policy mend)
  std::optional<OutcomeAnalysis> outcome;  // multiple outcome analysis, when it ran
  std::vector<std::string> patch;  // the spliced actions, in order: "MOVE-HAND-TO-GRASP(ROCK1)"
  Decision decision = Decision::kHumanAid;
  std::string why;
};

// "patched", "human_aid", "budget_exhausted", "aborted", "policy_error", "policy_timeout".
std::string_view DecisionName(RecoveryEpisode::Decision decision);

// How a trial ended, as the scenario and campaign records spell it.
enum class TrialStatus {
  kSuccess,
  kHumanAid,
  kAborted,
  kBudgetExhausted,
  kPolicyError,    // an external policy's fault ended the trial
  kPolicyTimeout,  // an external policy did not answer in time
};

// "success", "human_aid", "aborted", "budget_exhausted", "policy_error", "policy_timeout".
std::string_view TrialStatusName(TrialStatus status);

// The status of a run: success when achieved; otherwise what the episode of the node that
// ended the run decided (human aid, budget exhausted), or aborted (policy none, or the
// executive gave up by itself: node limit, simulation fault, a step that cannot be run).
TrialStatus StatusOf(const core::RunResult& result, const std::vector<RecoveryEpisode>& episodes);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_RECOVERY_EPISODE_H_
