// Recovery's record as text, for `mend run` and `mend scenario`.
#ifndef MEND_TOOLS_CLI_RECOVERY_TEXT_H_
#define MEND_TOOLS_CLI_RECOVERY_TEXT_H_

#include <string>

#include "recovery/recovery_episode.h"

namespace mend::tools {

// The failure, the failure tree (nodes and NAB/IPB/PRFF links, eliminated reasons), the
// explanation chosen and the others, the patch and the decision.
std::string FormatEpisode(const recovery::RecoveryEpisode& episode);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_RECOVERY_TEXT_H_
