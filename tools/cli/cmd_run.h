// `mend run`: execute one plan with MEND in physics and print the execution trace.
#ifndef MEND_TOOLS_CLI_CMD_RUN_H_
#define MEND_TOOLS_CLI_CMD_RUN_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command's exit code goes to `exit_code`.
void AddRunCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_RUN_H_
