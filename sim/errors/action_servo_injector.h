// Servo errors injected into one motion of one action (a campaign's `[[servo.injection]]`):
// an observer of the executive that, when the first execution of the named action begins,
// arms the ARM's error sources for that action's MOVETO number `motion`. It reads only which
// action runs (never belief), and drives physics only.
#ifndef MEND_SIM_ERRORS_ACTION_SERVO_INJECTOR_H_
#define MEND_SIM_ERRORS_ACTION_SERVO_INJECTOR_H_

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/exec/trace_event.h"
#include "sim/errors/error_sources.h"

namespace mend::sim {

struct ActionServoInjection {
  std::string name;    // e.g. "mhtg-lowering" (records)
  std::string action;  // e.g. "MOVE-HAND-TO-GRASP"
  int motion = 0;      // its MOVETO number, 0 = the first
  std::array<double, kArm> offset{};
};

// An injection that took effect: armed when its action began at trace node `node`.
struct FiredInjection {
  std::string name;
  std::string action;
  int node = -1;
};

class ActionServoInjector : public core::ExecutiveObserver {
 public:
  // Arms `errors` (not owned) with `injections`.
  ActionServoInjector(ErrorSources* errors, std::vector<ActionServoInjection> injections)
      : errors_(errors), injections_(std::move(injections)) {}

  // On ACTION-INITIATOR of an action's first execution: arms its injections.
  void OnEvent(const core::TraceEvent& event) override;

  const std::vector<FiredInjection>& fired() const { return fired_; }

 private:
  ErrorSources* errors_;
  std::vector<ActionServoInjection> injections_;
  std::map<std::string, int> started_;  // action -> executions begun
  std::vector<FiredInjection> fired_;
};

}  // namespace mend::sim

#endif  // MEND_SIM_ERRORS_ACTION_SERVO_INJECTOR_H_
