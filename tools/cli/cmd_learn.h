// `mend learn [--config FILE] [--seeds A-B] [--trials N] [--jobs J] --out FILE.kb`: an outcome
// model of MOVE-HAND-TO-GRASP fitted to physics (tools/campaign/learning/outcome_learning.h):
// outcome discovery on training seeds, every cell's Beta posterior, the entries its credible
// interval gives; writes the model with each entry's counts and prints its diff against the
// shipped one.
#ifndef MEND_TOOLS_CLI_CMD_LEARN_H_
#define MEND_TOOLS_CLI_CMD_LEARN_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command's exit code goes to `exit_code`.
void AddLearnCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_LEARN_H_
