#include "recovery/failure_tree.h"

#include <algorithm>

namespace mend::recovery {

std::string_view FailureTypeName(FailureType type) {
  switch (type) {
    case FailureType::kGoal:
      return "goal";
    case FailureType::kOperational:
      return "operational";
    case FailureType::kInformation:
      return "information";
    case FailureType::kPrecondition:
      return "precondition";
    case FailureType::kConstraint:
      return "constraint";
    case FailureType::kInitialInformation:
      return "initial-information";
    case FailureType::kInitialCondition:
      return "initial-condition";
  }
  return "goal";
}

FailureType FailureTypeOf(core::FailureKind kind) {
  switch (kind) {
    case core::FailureKind::kOperational:
      return FailureType::kOperational;
    case core::FailureKind::kInformation:
      return FailureType::kInformation;
    case core::FailureKind::kPrecondition:
      return FailureType::kPrecondition;
    case core::FailureKind::kConstraint:
      return FailureType::kConstraint;
  }
  return FailureType::kOperational;
}

std::string_view LinkKindName(LinkKind kind) {
  switch (kind) {
    case LinkKind::kNab:
      return "NAB";
    case LinkKind::kIpb:
      return "IPB";
    case LinkKind::kPrff:
      return "PRFF";
  }
  return "PRFF";
}

int FailureTree::AddFailure(FailureNode node) {
  node.id = static_cast<int>(failures.size());
  failures.push_back(std::move(node));
  return failures.back().id;
}

int FailureTree::AddAction(ActionNode node) {
  node.id = static_cast<int>(actions.size());
  actions.push_back(std::move(node));
  return actions.back().id;
}

std::vector<int> FailureTree::ReasonsOf(int action) const {
  std::vector<int> reasons;
  for (const TreeLink& link : links) {
    if (link.kind == LinkKind::kPrff && link.action == action) reasons.push_back(link.failure);
  }
  return reasons;
}

std::optional<int> FailureTree::LinkedAction(int failure) const {
  for (const TreeLink& link : links) {
    if (link.kind != LinkKind::kPrff && link.failure == failure) return link.action;
  }
  return std::nullopt;
}

int FailureTree::LiveFailureCount() const {
  return static_cast<int>(std::count_if(failures.begin(), failures.end(),
                                        [](const FailureNode& node) { return !node.pruned; }));
}

}  // namespace mend::recovery
