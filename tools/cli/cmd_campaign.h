// `mend campaign` (run, shard, resume, merge) and `mend report DIR`.
#ifndef MEND_TOOLS_CLI_CMD_CAMPAIGN_H_
#define MEND_TOOLS_CLI_CMD_CAMPAIGN_H_

#include <CLI/CLI.hpp>

#include "tools/cli/global_options.h"

namespace mend::tools {

// Adds the subcommands to `app`; a command's exit code goes to `exit_code`.
void AddCampaignCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);
void AddReportCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

inline constexpr int kExitInterrupted = 130;  // SIGINT: running trials finished, summary written

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_CAMPAIGN_H_
