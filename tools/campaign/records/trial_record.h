// One campaign record: a trial under one policy, scored against ground truth (the keys are
// listed in the README, "The campaign's files"). Everything in it is a function of (config,
// trial, policy): no wall time, no thread, no date.
#ifndef MEND_TOOLS_CAMPAIGN_RECORDS_TRIAL_RECORD_H_
#define MEND_TOOLS_CAMPAIGN_RECORDS_TRIAL_RECORD_H_

#include <nlohmann/json.hpp>
#include <string>

#include "core/exec/trace_event.h"
#include "tools/campaign/trial/policy_run.h"
#include "tools/campaign/trial/world_sampler.h"

namespace mend::campaign {

// Counts what a trial asked of the EYE: every EYE primitive is a vision call.
class VisionCounter : public core::ExecutiveObserver {
 public:
  void OnEvent(const core::TraceEvent& event) override;
  int calls() const { return calls_; }

 private:
  int calls_ = 0;
};

// The record of `run` in the world `sample` drew: trial, seed, policy, world, status, success
// (ground truth), believed_success (MEND's view), false_success, actions, info_actions,
// vision_calls, sim_time_s and failures (node, label, action, trigger, explanation,
// true_causes, diagnosis_correct, identified_outcome, true_outcome); `error` is set when the
// physics failed (status sim_error, with MuJoCo's warning) or a limit stopped the trial
// (status timeout).
nlohmann::json TrialRecord(const WorldSample& sample, const PolicyRun& run, int vision_calls);

// The record of a trial that could not run: `status` (sim_error, or policy_error and
// policy_timeout for an external policy that could not be started or reset) with `what`.
nlohmann::json ErrorRecord(const WorldSample& sample, const std::string& policy,
                           const std::string& what, const std::string& status = "sim_error");

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RECORDS_TRIAL_RECORD_H_
