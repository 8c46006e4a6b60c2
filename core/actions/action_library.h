// The procedural components of all actions, by name: the JPL library of thesis 3.4, checked
// against the declarative models of the knowledge base.
#ifndef MEND_CORE_ACTIONS_ACTION_LIBRARY_H_
#define MEND_CORE_ACTIONS_ACTION_LIBRARY_H_

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/actions/action_routines.h"
#include "core/actions/action_tuning.h"
#include "core/kb/knowledge_base.h"

namespace mend::core {

class ActionLibrary {
 public:
  // The eleven JPL actions (LOCATE ... LETGO), sharing `tuning`.
  static ActionLibrary Jpl(const ActionTuning& tuning = {});

  // Adds `routines` under its name, replacing any of the same name (e.g. a recovery issue
  // installing an action with its FRA-ROUTINE filled in).
  void Add(std::unique_ptr<ActionRoutines> routines);

  // The routines of `action`, or null.
  const ActionRoutines* Find(std::string_view action) const;

  // All action names, sorted.
  std::vector<std::string> Names() const;

  // What does not match between this library and `kb`: an action with a model but no
  // routines, routines with no model, or a different number of parameters. Empty when they
  // agree.
  std::vector<std::string> Mismatches(const KnowledgeBase& kb) const;

 private:
  std::map<std::string, std::shared_ptr<const ActionRoutines>, std::less<>> routines_;
};

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_ACTION_LIBRARY_H_
