// `mend falsify`: search a config's worlds for those where a policy's recovery fails
// (tools/campaign/falsify/), and replay any trial of a search.
#ifndef MEND_TOOLS_CLI_CMD_FALSIFY_H_
#define MEND_TOOLS_CLI_CMD_FALSIFY_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

void AddFalsifyCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_FALSIFY_H_
