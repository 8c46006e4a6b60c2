// `mend discover --action move-hand-to-grasp --trials N [--seed S] [--jobs J] --out DIR`:
// outcome discovery (tools/campaign/discovery/outcome_discovery.h): the action run N times under
// sampled errors, the outcome model scored against physics; writes DIR/discovery.json,
// DIR/summary.md and DIR/snapshots/*.png.
#ifndef MEND_TOOLS_CLI_CMD_DISCOVER_H_
#define MEND_TOOLS_CLI_CMD_DISCOVER_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command's exit code goes to `exit_code`.
void AddDiscoverCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_DISCOVER_H_
