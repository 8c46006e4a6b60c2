// Printing and drawing one trial under a recovery policy for the subcommands: the policy
// flag, the text of a run, and its failure tree as DOT/SVG.
#ifndef MEND_TOOLS_CLI_POLICY_RUN_TEXT_H_
#define MEND_TOOLS_CLI_POLICY_RUN_TEXT_H_

#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/trial/policy_run.h"

namespace mend::tools {

// Checks that `name` is a registered policy (recovery/policy.h); throws campaign::UsageError
// with "did you mean" and the list when it is not (and for oracle, which needs a campaign
// trial's truth).
void CheckRegisteredPolicy(const std::string& name);

// Checks that `name` is a policy of campaigns of `config` (registered, oracle, or one of its
// [policies.NAME]); throws campaign::UsageError starting with `prefix` ("--policy NAME: " when
// empty), with "did you mean" and the list, when it is not.
void CheckCampaignPolicy(const std::string& name, const campaign::CampaignConfig& config,
                         const std::string& prefix = "");

// The registered policies for --help: "none (abort at the first failure ...), retry (...)".
std::string RegisteredPoliciesHelp();

// The final trace, every recovery episode, MEND's report, the status and ground truth.
std::string FormatPolicyRun(const campaign::PolicyRun& run);

// Writes the last episode's failure tree as DOT to `path` (and `path` with .svg, when
// graphviz's `dot` is on PATH). Throws campaign::UsageError when it cannot write; returns what it
// wrote.
std::vector<std::string> WriteFailureTreeDot(const campaign::PolicyRun& run,
                                             const std::string& path);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_POLICY_RUN_TEXT_H_
