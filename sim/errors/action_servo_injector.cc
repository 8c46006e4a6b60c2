#include "sim/errors/action_servo_injector.h"

#include "core/exec/activity.h"

namespace mend::sim {

void ActionServoInjector::Close() {
  for (const Armed& armed : armed_) {
    if (errors_->moves() > armed.move) {
      fired_.push_back(armed.injection);
    } else {
      errors_->CancelServoErrorAtMove(armed.move);
    }
  }
  armed_.clear();
}

void ActionServoInjector::OnEvent(const core::TraceEvent& event) {
  if (event.kind != core::EventKind::kTransition) return;
  using core::Activity;
  // the armed action's primitives are sent from ACTION-INTERPRETER and answered in EXECUTE;
  // any other process means the action is over
  if (event.to != Activity::kActionInterpreter && event.to != Activity::kExecute) Close();
  if (event.to != Activity::kActionInitiator) return;
  // the text is the call, e.g. "MOVE-HAND-TO-GRASP(ROCK1)"
  const std::string action = event.text.substr(0, event.text.find('('));
  if (++started_[action] != 1) return;  // a transient error: the first execution only
  for (const ActionServoInjection& injection : injections_) {
    if (injection.action != action) continue;
    const int move = errors_->moves() + injection.motion;
    errors_->InjectServoErrorAtMove(move, injection.offset);
    armed_.push_back({{injection.name, injection.action, event.node}, move});
  }
}

}  // namespace mend::sim
