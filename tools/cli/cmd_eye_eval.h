// `mend eye-eval`: the EYE's accuracy on random rock placements (LOCATE and
// LOCATE-RELATIVE-TO-HAND against ground truth).
#ifndef MEND_TOOLS_CLI_CMD_EYE_EVAL_H_
#define MEND_TOOLS_CLI_CMD_EYE_EVAL_H_

#include <CLI/CLI.hpp>

namespace mend::tools {

struct GlobalOptions;

// Adds the subcommand to `app`; the command writes its exit code to `exit_code`.
void AddEyeEvalCommand(CLI::App* app, const GlobalOptions* global, int* exit_code);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CMD_EYE_EVAL_H_
