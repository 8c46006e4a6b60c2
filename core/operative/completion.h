// The completion message an operative module sends back with each primitive (thesis 2.5.3).
#ifndef MEND_CORE_OPERATIVE_COMPLETION_H_
#define MEND_CORE_OPERATIVE_COMPLETION_H_

#include <optional>
#include <string_view>

namespace mend::core {

enum class Completion {
  kCompleted,          // COMPLETED: the primitive ran and its own checks passed
  kToleranceExceeded,  // TOLERANCE-EXCEEDED: the move ended too far from its destination
  kSaturation,         // SATURATION: a motor sat at its force limit; the move was stopped
  kNotReachable,       // NOT-REACHABLE: no joint configuration reaches the frame
  kNotFound,           // NOT-FOUND: the EYE could not see the object
  kSimulationFault,    // SIMULATION-FAULT: the physics became invalid; the trial is void
};

// The thesis's spelling of a completion message, e.g. "TOLERANCE-EXCEEDED".
std::string_view CompletionName(Completion completion);

// The completion named `name` (thesis spelling), or nothing for an unknown name.
std::optional<Completion> CompletionFromName(std::string_view name);

}  // namespace mend::core

#endif  // MEND_CORE_OPERATIVE_COMPLETION_H_
