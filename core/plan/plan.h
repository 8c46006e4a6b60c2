// Plans as written (thesis 2.6): a name, formal parameters and a sequence of steps, each an
// action of the knowledge base or another plan.
#ifndef MEND_CORE_PLAN_PLAN_H_
#define MEND_CORE_PLAN_PLAN_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"
#include "core/kb/knowledge_base.h"

namespace mend::core {

struct PlanDefinition {
  std::string name;
  std::vector<std::string> params;  // lower case
  std::vector<Step> steps;          // action or plan calls; args are params or constants
  SourceLocation location;          // of the name
};

// All plans that were loaded, by name.
class PlanLibrary {
 public:
  // Adds `plan`, replacing one of the same name (the parser reports duplicates first).
  void Add(PlanDefinition plan);

  // The plan named `name`, or null.
  const PlanDefinition* Find(std::string_view name) const;

  // All plan names, sorted.
  std::vector<std::string> Names() const;

  // Adds every plan of `other` (for loading several files).
  void Merge(const PlanLibrary& other);

 private:
  std::map<std::string, PlanDefinition, std::less<>> plans_;
};

// "PICKUP(ROCK1)" or "OPEN".
std::string CallText(std::string_view name, const std::vector<std::string>& args);

}  // namespace mend::core

#endif  // MEND_CORE_PLAN_PLAN_H_
