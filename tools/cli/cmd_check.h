// `mend check FILE...`: validate knowledge (.kb) and plan (.plan) files without running.
#ifndef MEND_TOOLS_CLI_CMD_CHECK_H_
#define MEND_TOOLS_CLI_CMD_CHECK_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command's exit code goes to `exit_code`.
void AddCheckCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_CHECK_H_
