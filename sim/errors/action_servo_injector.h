// Servo errors injected into one motion of one action (a campaign's `[[servo.injection]]`):
// an observer of the executive that, when the first execution of the named action begins,
// arms the ARM's error sources for that action's MOVETO number `motion`, and disarms it when
// the action ends (completes, fails into recovery, or another action begins) before sending
// that many MOVETOs, so that an error never lands on another action's or a test's motion. An
// injection is reported fired only when its MOVETO ran. It reads only which action runs (never
// belief), and drives physics only.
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

// An injection that took effect: armed when its action began at trace node `node`, and its
// MOVETO ran within that action.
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

  // On ACTION-INITIATOR of an action's first execution: arms its injections; on the end of
  // the action armed: keeps those whose MOVETO ran, disarms the rest.
  void OnEvent(const core::TraceEvent& event) override;

  // Closes the action still armed (the trial ended inside it).
  void Finish() { Close(); }

  // The injections whose MOVETO ran, in the order they were armed.
  const std::vector<FiredInjection>& fired() const { return fired_; }

 private:
  struct Armed {
    FiredInjection injection;
    int move = 0;  // the trial's MOVETO number it replaces
  };
  void Close();

  ErrorSources* errors_;
  std::vector<ActionServoInjection> injections_;
  std::map<std::string, int> started_;  // action -> executions begun
  std::vector<Armed> armed_;            // of the action running now
  std::vector<FiredInjection> fired_;
};

}  // namespace mend::sim

#endif  // MEND_SIM_ERRORS_ACTION_SERVO_INJECTOR_H_
