#include "core/trace/execution_trace.h"

#include <algorithm>
#include <stdexcept>

namespace mend::core {

std::string_view NodeStatusName(NodeStatus status) {
  switch (status) {
    case NodeStatus::kPending:
      return "PENDING";
    case NodeStatus::kExecuting:
      return "EXECUTING";
    case NodeStatus::kCompleted:
      return "COMPLETED";
    case NodeStatus::kFailed:
      return "FAILED";
  }
  return "PENDING";
}

std::string_view NodeOriginName(NodeOrigin origin) {
  switch (origin) {
    case NodeOrigin::kPlan:
      return "PLAN";
    case NodeOrigin::kPrecondition:
      return "PRECONDITION";
    case NodeOrigin::kRecovery:
      return "RECOVERY";
  }
  return "PLAN";
}

std::string_view FailureSourceName(FailureSource source) {
  switch (source) {
    case FailureSource::kCompletionMessage:
      return "COMPLETION-MESSAGE";
    case FailureSource::kPostcondition:
      return "POSTCONDITION";
    case FailureSource::kPrecondition:
      return "PRECONDITION";
    case FailureSource::kConstraint:
      return "CONSTRAINT";
    case FailureSource::kParameter:
      return "PARAMETER";
    case FailureSource::kInterpretation:
      return "INTERPRETATION";
  }
  return "COMPLETION-MESSAGE";
}

std::string ToString(const NodeFailure& failure) {
  std::string text;
  switch (failure.source) {
    case FailureSource::kCompletionMessage:
      text = "completion message " + std::string(CompletionName(failure.completion));
      break;
    case FailureSource::kPostcondition:
      text = "postcondition " + failure.what + " not achieved";
      break;
    case FailureSource::kPrecondition:
      text = "precondition " + failure.what + " is false and cannot be achieved";
      break;
    case FailureSource::kConstraint:
      text = "constraint " + failure.what + " is false";
      break;
    case FailureSource::kParameter:
      text = "bad parameter " + failure.what;
      break;
    case FailureSource::kInterpretation:
      text = "cannot interpret: " + failure.what;
      break;
  }
  return failure.detail.empty() ? text : text + " (" + failure.detail + ")";
}

std::string NodeLabel(int index) {
  std::string letters;
  for (int n = index + 1; n > 0; n = (n - 1) / 26) {
    letters.insert(letters.begin(), static_cast<char>('A' + (n - 1) % 26));
  }
  return "NODE-" + letters;
}

void ExecutionTrace::Build(std::string plan_text, const std::vector<ActionCall>& calls) {
  plan_ = std::move(plan_text);
  nodes_.clear();
  created_ = 0;
  InsertAt(0, calls, NodeOrigin::kPlan, -1, "");
  next_ = nodes_.empty() ? std::nullopt : std::optional<int>(nodes_.front().id);
}

const TraceNode* ExecutionTrace::Find(int id) const {
  for (const TraceNode& node : nodes_) {
    if (node.id == id) return &node;
  }
  return nullptr;
}

TraceNode* ExecutionTrace::Find(int id) {
  return const_cast<TraceNode*>(static_cast<const ExecutionTrace*>(this)->Find(id));
}

std::size_t ExecutionTrace::PositionOf(int id) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].id == id) return i;
  }
  throw std::out_of_range("no trace node " + std::to_string(id));
}

void ExecutionTrace::AdvancePast(int id) {
  const std::size_t position = PositionOf(id) + 1;
  next_ = position < nodes_.size() ? std::optional<int>(nodes_[position].id) : std::nullopt;
}

std::vector<int> ExecutionTrace::InsertAt(std::size_t position,
                                          const std::vector<ActionCall>& calls, NodeOrigin origin,
                                          int origin_node, const std::string& note) {
  std::vector<TraceNode> added;
  std::vector<int> ids;
  for (const ActionCall& call : calls) {
    TraceNode node;
    node.id = created_;
    node.label = NodeLabel(created_++);
    node.call = call;
    node.origin = origin;
    node.origin_node = origin_node;
    node.note = note;
    ids.push_back(node.id);
    added.push_back(std::move(node));
  }
  nodes_.insert(nodes_.begin() + static_cast<std::ptrdiff_t>(position), added.begin(), added.end());
  return ids;
}

std::vector<int> ExecutionTrace::InsertBefore(int id, const std::vector<ActionCall>& calls,
                                              NodeOrigin origin, const std::string& note) {
  std::vector<int> ids = InsertAt(PositionOf(id), calls, origin, id, note);
  if (!ids.empty()) next_ = ids.front();
  return ids;
}

std::vector<int> ExecutionTrace::SpliceAfter(int id, const std::vector<ActionCall>& calls,
                                             NodeOrigin origin, const std::string& note) {
  std::vector<int> ids = InsertAt(PositionOf(id) + 1, calls, origin, id, note);
  if (ids.empty()) {
    AdvancePast(id);
  } else {
    next_ = ids.front();
  }
  return ids;
}

void ExecutionTrace::MarkUnverified(int id, const UnverifiedMark& mark) {
  TraceNode* node = Find(id);
  if (node == nullptr) throw std::out_of_range("no trace node " + std::to_string(id));
  for (const UnverifiedMark& m : node->unverified) {
    if (m.condition == mark.condition) return;
  }
  node->unverified.push_back(mark);
}

void ExecutionTrace::RecordFailure(int id, const NodeFailure& failure) {
  TraceNode* node = Find(id);
  if (node == nullptr) throw std::out_of_range("no trace node " + std::to_string(id));
  node->failure = failure;
  node->status = NodeStatus::kFailed;
}

template <typename Select>
std::optional<int> ExecutionTrace::FindBefore(int before, Select select) const {
  for (std::size_t i = PositionOf(before); i-- > 0;) {
    if (select(nodes_[i])) return nodes_[i].id;
  }
  return std::nullopt;
}

namespace {

bool AnyMatches(const std::vector<Proposition>& patterns, const Bindings& bindings,
                const Proposition& ground) {
  return std::any_of(patterns.begin(), patterns.end(), [&](const Proposition& pattern) {
    return Matches(Substitute(pattern, bindings), ground);
  });
}

}  // namespace

std::optional<int> ExecutionTrace::FindInformationSource(int before, const Proposition& information,
                                                         const KnowledgeBase& kb) const {
  return FindBefore(before, [&](const TraceNode& node) {
    const ActionModel* model = kb.FindAction(node.call.action);
    if (model == nullptr || node.status != NodeStatus::kCompleted) return false;
    const Bindings bindings = model->Bind(node.call.args);
    return AnyMatches(model->finds, bindings, information) ||
           AnyMatches(model->provides, bindings, information);
  });
}

std::optional<int> ExecutionTrace::FindAchiever(int before, const Proposition& condition,
                                                const KnowledgeBase& kb) const {
  return FindBefore(before, [&](const TraceNode& node) {
    const ActionModel* model = kb.FindAction(node.call.action);
    const bool executed =
        node.status == NodeStatus::kCompleted || node.status == NodeStatus::kFailed;
    return model != nullptr && executed &&
           AnyMatches(model->results, model->Bind(node.call.args), condition);
  });
}

bool ExecutionTrace::IsUnverified(int id, const Proposition& condition) const {
  const TraceNode* node = Find(id);
  if (node == nullptr) return false;
  return std::any_of(node->unverified.begin(), node->unverified.end(),
                     [&](const UnverifiedMark& m) { return m.condition == condition; });
}

}  // namespace mend::core
