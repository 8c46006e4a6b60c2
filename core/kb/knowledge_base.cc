#include "core/kb/knowledge_base.h"

#include <algorithm>

namespace mend::core {

std::string_view FailureKindRelation(FailureKind kind) {
  switch (kind) {
    case FailureKind::kOperational:
      return "OPERATIONAL-ERROR";
    case FailureKind::kInformation:
      return "NEEDED";
    case FailureKind::kPrecondition:
      return "PRECONDITION";
    case FailureKind::kConstraint:
      return "CONSTRAINT";
  }
  return "OPERATIONAL-ERROR";
}

std::string_view FailureKindName(FailureKind kind) {
  switch (kind) {
    case FailureKind::kOperational:
      return "operational";
    case FailureKind::kInformation:
      return "information";
    case FailureKind::kPrecondition:
      return "precondition";
    case FailureKind::kConstraint:
      return "constraint";
  }
  return "operational";
}

std::string_view DeciderClassName(DeciderClass decider) {
  return decider == DeciderClass::kSimple ? "SIMPLE" : "COMPLEX";
}

bool FailureReason::CanGoUntriggered() const {
  return std::find(triggers.begin(), triggers.end(), kNullTrigger) != triggers.end();
}

std::vector<const FailureReason*> ActionModel::ReasonsOfKind(FailureKind kind) const {
  std::vector<const FailureReason*> reasons;
  for (const FailureReason& reason : failure_reasons) {
    if (reason.kind == kind) reasons.push_back(&reason);
  }
  return reasons;
}

const FailureReason* ActionModel::FindReason(FailureKind kind, const Proposition& what) const {
  for (const FailureReason& reason : failure_reasons) {
    if (reason.kind == kind && reason.what == what) return &reason;
  }
  return nullptr;
}

Bindings ActionModel::Bind(const std::vector<std::string>& args) const {
  Bindings bindings;
  for (std::size_t i = 0; i < params.size() && i < args.size(); ++i) bindings[params[i]] = args[i];
  return bindings;
}

void KnowledgeBase::Add(ActionModel model) {
  std::string name = model.name;
  actions_.insert_or_assign(std::move(name), std::move(model));
}

const ActionModel* KnowledgeBase::FindAction(std::string_view action) const {
  const auto it = actions_.find(action);
  return it == actions_.end() ? nullptr : &it->second;
}

std::vector<std::string> KnowledgeBase::ActionNames() const {
  std::vector<std::string> names;
  for (const auto& [name, model] : actions_) names.push_back(name);
  return names;
}

}  // namespace mend::core
