// DECIDER (thesis 5.5, Fig 3.2): SIMPLE failure reasons go straight to the PLAN-PATCHER,
// COMPLEX ones to multiple outcome analysis. The classes are data: the kb's DECIDER triples
// (SERVO-ERROR simple, location errors complex; COMPLEX when a reason has none).
#ifndef MEND_RECOVERY_DECIDER_H_
#define MEND_RECOVERY_DECIDER_H_

#include <string>

#include "core/kb/knowledge_base.h"
#include "recovery/explanation.h"
#include "recovery/failure_tree.h"

namespace mend::recovery {

// The class DECIDER gives `explanation`: that of the failed action's reason (its chain[1]),
// looked up in `kb`. COMPLEX when the reason is not in the model.
core::DeciderClass ClassOf(const FailureTree& tree, const Explanation& explanation,
                           const core::KnowledgeBase& kb);

// The name of the failed action's reason in `explanation`, e.g. "LOCATION", "SLIDE-OUT" (for
// choosing an outcome model).
std::string FailedActionReason(const FailureTree& tree, const Explanation& explanation);

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_DECIDER_H_
