#include "sim/errors/action_servo_injector.h"

#include "core/exec/activity.h"

namespace mend::sim {

void ActionServoInjector::OnEvent(const core::TraceEvent& event) {
  if (event.kind != core::EventKind::kTransition || event.to != core::Activity::kActionInitiator) {
    return;
  }
  // the text is the call, e.g. "MOVE-HAND-TO-GRASP(ROCK1)"
  const std::string action = event.text.substr(0, event.text.find('('));
  if (++started_[action] != 1) return;  // a transient error: the first execution only
  for (const ActionServoInjection& injection : injections_) {
    if (injection.action != action) continue;
    errors_->InjectServoErrorAtMove(errors_->moves() + injection.motion, injection.offset);
    fired_.push_back({injection.name, injection.action, event.node});
  }
}

}  // namespace mend::sim
