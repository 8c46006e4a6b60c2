#include "core/plan/plan.h"

namespace mend::core {

void PlanLibrary::Add(PlanDefinition plan) {
  std::string name = plan.name;
  plans_.insert_or_assign(std::move(name), std::move(plan));
}

const PlanDefinition* PlanLibrary::Find(std::string_view name) const {
  const auto it = plans_.find(name);
  return it == plans_.end() ? nullptr : &it->second;
}

std::vector<std::string> PlanLibrary::Names() const {
  std::vector<std::string> names;
  for (const auto& [name, plan] : plans_) names.push_back(name);
  return names;
}

void PlanLibrary::Merge(const PlanLibrary& other) {
  for (const auto& [name, plan] : other.plans_) Add(plan);
}

std::string CallText(std::string_view name, const std::vector<std::string>& args) {
  std::string text(name);
  if (args.empty()) return text;
  text += "(";
  for (std::size_t i = 0; i < args.size(); ++i) text += (i ? ", " : "") + args[i];
  return text + ")";
}

}  // namespace mend::core
