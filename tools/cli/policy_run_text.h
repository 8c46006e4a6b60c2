// Printing and drawing one trial under a recovery policy for the subcommands: the policy
// flag, the text of a run, and its failure tree as DOT/SVG.
#ifndef MEND_TOOLS_CLI_POLICY_RUN_TEXT_H_
#define MEND_TOOLS_CLI_POLICY_RUN_TEXT_H_

#include <string>
#include <vector>

#include "tools/campaign/trial/policy_run.h"

namespace mend::tools {

// The policy named `name`; throws campaign::UsageError listing the policies when there is none.
recovery::Policy PolicyFromFlag(const std::string& name);

// Checks that `name` is a campaign's policy (campaign::PolicyNames: recovery's and oracle);
// throws campaign::UsageError listing them when it is not.
void CheckCampaignPolicy(const std::string& name);

// The final trace, every recovery episode, MEND's report, the status and ground truth.
std::string FormatPolicyRun(const campaign::PolicyRun& run);

// Writes the last episode's failure tree as DOT to `path` (and `path` with .svg, when
// graphviz's `dot` is on PATH). Throws campaign::UsageError when it cannot write; returns what it
// wrote.
std::vector<std::string> WriteFailureTreeDot(const campaign::PolicyRun& run,
                                             const std::string& path);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_POLICY_RUN_TEXT_H_
