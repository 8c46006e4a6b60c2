// A failure tree as files: DOT, and SVG beside it when graphviz's `dot` is installed. Shared by
// `mend run/scenario --dot` and a campaign's trees/.
#ifndef MEND_TOOLS_CAMPAIGN_PICTURES_FAILURE_TREE_FILES_H_
#define MEND_TOOLS_CAMPAIGN_PICTURES_FAILURE_TREE_FILES_H_

#include <string>
#include <vector>

#include "recovery/explanation.h"
#include "recovery/failure_tree.h"

namespace mend::campaign {

// Writes `tree` (with `chosen` marked; may be null) as DOT to `dot_path`, whole or not at all,
// and `dot_path` with .svg when `dot` is on PATH (a failed conversion leaves no SVG). Returns
// the paths written; throws UsageError when the DOT cannot be written.
std::vector<std::string> WriteFailureTreeFiles(const recovery::FailureTree& tree,
                                               const recovery::Explanation* chosen,
                                               const std::string& dot_path);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_PICTURES_FAILURE_TREE_FILES_H_
