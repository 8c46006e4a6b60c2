#include "core/exec/activity.h"

namespace mend::core {

std::string_view ActivityName(Activity activity) {
  switch (activity) {
    case Activity::kIdle:
      return "IDLE";
    case Activity::kExecute:
      return "EXECUTE";
    case Activity::kAcquire:
      return "ACQUIRE";
    case Activity::kPlanInitiator:
      return "PLAN-INITIATOR";
    case Activity::kActionInitiator:
      return "ACTION-INITIATOR";
    case Activity::kActionInterpreter:
      return "ACTION-INTERPRETER";
    case Activity::kActionCompletor:
      return "ACTION-COMPLETOR";
    case Activity::kPlanCompletor:
      return "PLAN-COMPLETOR";
    case Activity::kPlanPatcher:
      return "PLAN-PATCHER";
    case Activity::kRecovery:
      return "RECOVERY";
  }
  return "IDLE";
}

}  // namespace mend::core
