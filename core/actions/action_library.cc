#include "core/actions/action_library.h"

#include "core/actions/jpl_actions.h"

namespace mend::core {

ActionLibrary ActionLibrary::Jpl(const ActionTuning& tuning) {
  ActionLibrary library;
  for (auto make : {MakeLocate, MakeLocateRelativeToHand, MakeMoveHandTo, MakeMoveObjectTo,
                    MakeApproach, MakeMoveHandToGrasp, MakeTransport, MakeLift, MakeCloseUntilTouch,
                    MakeGrasp, MakeOpen, MakeLetgo, MakeSearchLeft, MakeSearchRight,
                    MakeMoveHandToGraspPerpendicular, MakeMoveHandToGraspOtherPerpendicular}) {
    library.Add(make(tuning));
  }
  return library;
}

void ActionLibrary::Add(std::unique_ptr<ActionRoutines> routines) {
  std::string name = routines->name();
  routines_.insert_or_assign(std::move(name),
                             std::shared_ptr<const ActionRoutines>(std::move(routines)));
}

const ActionRoutines* ActionLibrary::Find(std::string_view action) const {
  const auto it = routines_.find(action);
  return it == routines_.end() ? nullptr : it->second.get();
}

std::vector<std::string> ActionLibrary::Names() const {
  std::vector<std::string> names;
  for (const auto& [name, routines] : routines_) names.push_back(name);
  return names;
}

std::vector<std::string> ActionLibrary::Mismatches(const KnowledgeBase& kb) const {
  std::vector<std::string> problems;
  for (const std::string& name : kb.ActionNames()) {
    const ActionRoutines* routines = Find(name);
    const ActionModel& model = *kb.FindAction(name);
    if (routines == nullptr) {
      problems.push_back("action " + name + " has a model but no routines");
    } else if (routines->param_kinds().size() != model.params.size()) {
      problems.push_back("action " + name + " has " + std::to_string(model.params.size()) +
                         " parameter(s) in the knowledge base but its routines take " +
                         std::to_string(routines->param_kinds().size()));
    }
  }
  for (const auto& [name, routines] : routines_) {
    if (kb.FindAction(name) == nullptr) problems.push_back("routines " + name + " have no model");
  }
  return problems;
}

}  // namespace mend::core
