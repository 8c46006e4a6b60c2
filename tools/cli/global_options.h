// Options every mend subcommand shares, and its exit codes.
#ifndef MEND_TOOLS_CLI_GLOBAL_OPTIONS_H_
#define MEND_TOOLS_CLI_GLOBAL_OPTIONS_H_

#include <string>

namespace mend::tools {

// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;           // done; the task was achieved
inline constexpr int kExitInternal = 1;     // a bug or an unexpected failure
inline constexpr int kExitBadInput = 2;     // bad command line, file or model
inline constexpr int kExitNotAchieved = 3;  // ran, but the task was not achieved / aborted
inline constexpr int kExitWaiting = 75;     // not done: it waits for other work (EX_TEMPFAIL)

struct GlobalOptions {
  std::string data_dir;  // --data-dir; empty: search (tools/campaign/io/data_dir.h)
};

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_GLOBAL_OPTIONS_H_
