// `mend tests-min FILE [--costs] [--priors] [--greedy] [--json FILE]`: minimal test selection
// (Appendix 2) for a test-by-outcome matrix in CSV.
#ifndef MEND_TOOLS_CLI_CMD_TESTS_MIN_H_
#define MEND_TOOLS_CLI_CMD_TESTS_MIN_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command's exit code goes to `exit_code`.
void AddTestsMinCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_TESTS_MIN_H_
