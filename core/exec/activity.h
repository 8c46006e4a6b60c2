// What MEND is doing (thesis Fig 3.3 and 3.4): one of its quiescent states (IDLE, EXECUTE,
// ACQUIRE), waiting for a message, or one of its computational processes.
#ifndef MEND_CORE_EXEC_ACTIVITY_H_
#define MEND_CORE_EXEC_ACTIVITY_H_

#include <string_view>

namespace mend::core {

enum class Activity {
  // states (circles in Fig 3.3)
  kIdle,     // no plan in execution
  kExecute,  // a primitive was sent to the operative system; waiting for its completion
  kAcquire,  // recovery asked for an information-gathering primitive (Fig 3.4)
  // processes (rectangles)
  kPlanInitiator,
  kActionInitiator,
  kActionInterpreter,
  kActionCompletor,
  kPlanCompletor,
  kPlanPatcher,  // achieving a false precondition (Fig 3.4)
  kRecovery,     // FRA -> DECIDER -> MOA -> PLAN-PATCHER, behind the RecoveryHandler
};

// "IDLE", "EXECUTE", "ACQUIRE", "PLAN-INITIATOR", ..., "PLAN-PATCHER", "RECOVERY".
std::string_view ActivityName(Activity activity);

}  // namespace mend::core

#endif  // MEND_CORE_EXEC_ACTIVITY_H_
