#include "tools/cli/policy_run_text.h"

#include <algorithm>

#include "core/suggest.h"
#include "tools/campaign/config/config_schema.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/campaign/pictures/failure_tree_files.h"
#include "tools/campaign/trial/campaign_policies.h"
#include "tools/cli/recovery_text.h"
#include "tools/cli/trace_text.h"

namespace mend::tools {

using campaign::PolicyRun;
using campaign::UsageError;

namespace {

[[noreturn]] void Unknown(const std::string& prefix, const std::string& name,
                          const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& p : names) known += (known.empty() ? "" : ", ") + p;
  throw UsageError(prefix + "unknown policy '" + name + "'" + core::DidYouMean(name, names) +
                   "; expected one of " + known);
}

}  // namespace

void CheckRegisteredPolicy(const std::string& name) {
  if (recovery::FindPolicy(name) != nullptr) return;
  if (name == campaign::kOraclePolicy) {
    throw UsageError(
        "--policy oracle: the upper bound is told a campaign trial's truth; run it "
        "with --config FILE --trial K");
  }
  Unknown("--policy " + name + ": ", name, recovery::PolicyNames());
}

void CheckCampaignPolicy(const std::string& name, const campaign::CampaignConfig& config,
                         const std::string& prefix) {
  const std::vector<std::string> names = campaign::CampaignPolicyNames(config);
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  Unknown(prefix.empty() ? "--policy " + name + ": " : prefix, name, names);
}

std::string RegisteredPoliciesHelp() {
  std::string text;
  for (const recovery::PolicyEntry* entry : recovery::RegisteredPolicies()) {
    text += (text.empty() ? "" : "; ") + entry->name + " (" + entry->help + ")";
  }
  return text;
}

std::string FormatPolicyRun(const PolicyRun& run) {
  const sim::TrialResult& result = run.result;
  std::string text;
  for (const recovery::RecoveryEpisode& episode : run.episodes) text += FormatEpisode(episode);
  text += FormatTrace(result.trace);
  text += result.run.report + "\n";
  char line[200];
  std::snprintf(line, sizeof line,
                "status: %s (policy %s; %d primitives, %d nodes, %.1f s simulated)\n",
                std::string(recovery::TrialStatusName(run.status)).c_str(), run.policy.c_str(),
                result.run.primitives_sent, result.run.nodes_executed, result.simulated_seconds);
  text += line;
  for (const recovery::RecoveryEpisode& episode : run.episodes) {
    if (!episode.outcome) continue;
    if (const sim::TrueOutcome* truth =
            sim::FindTrueOutcome(run.true_outcomes, episode.failed_node)) {
      text +=
          "true outcome at " + episode.failed_label + " (scoring only): " + truth->label.outcome +
          " (" + truth->label.description + "); MOA identified " +
          (episode.outcome->identified.empty() ? "nothing" : episode.outcome->identified) + "\n";
    }
  }
  if (!result.fault.empty()) text += "simulation fault: " + result.fault + "\n";
  if (result.score.scored) {
    text += "ground truth (scoring only): " + result.score.goal + ": " +
            (result.score.success ? "yes" : "no") + " (" + result.score.verdict + ")\n";
  }
  return text;
}

std::vector<std::string> WriteFailureTreeDot(const PolicyRun& run, const std::string& path) {
  if (run.episodes.empty()) {
    throw UsageError("--dot " + path + ": nothing failed, so there is no failure tree to draw");
  }
  const recovery::RecoveryEpisode& last = run.episodes.back();
  return campaign::WriteFailureTreeFiles(last.tree, last.chosen ? &*last.chosen : nullptr, path);
}

}  // namespace mend::tools
