// `mend snapshot --outcomes`: every outcome case of MOVE-HAND-TO-GRASP and GRASP set up in
// physics and rendered (overview and stereo pair), with an index.html.
#ifndef MEND_TOOLS_CLI_CMD_SNAPSHOT_H_
#define MEND_TOOLS_CLI_CMD_SNAPSHOT_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command writes its exit code to `exit_code`.
void AddSnapshotCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_SNAPSHOT_H_
