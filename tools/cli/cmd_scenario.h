// `mend scenario NAME`: one of the thesis's failure-reason scenarios (4.6.1-4.6.5) in physics.
#ifndef MEND_TOOLS_CLI_CMD_SCENARIO_H_
#define MEND_TOOLS_CLI_CMD_SCENARIO_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command's exit code goes to `exit_code`.
void AddScenarioCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_SCENARIO_H_
