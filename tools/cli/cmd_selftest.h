// `mend selftest`: the physics self-test (a scripted pick without MEND).
#ifndef MEND_TOOLS_CLI_CMD_SELFTEST_H_
#define MEND_TOOLS_CLI_CMD_SELFTEST_H_

#include <CLI/CLI.hpp>
#include <functional>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; `run` receives the exit code of the command.
void AddSelftestCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_SELFTEST_H_
