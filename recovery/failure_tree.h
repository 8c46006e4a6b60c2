// The failure tree (thesis 4.3, Fig 4.1): failure nodes (circles) and action nodes (boxes).
// The goal failure at the root was never achieved by (NAB) the failed action; an action node
// points to its possible reasons for failure (PRFF); a precondition node points up to the
// action meant to achieve it (NAB), an information node to the action that provided the
// information (IPB). Plain data, so it can be printed, drawn and written as JSON.
#ifndef MEND_RECOVERY_FAILURE_TREE_H_
#define MEND_RECOVERY_FAILURE_TREE_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/kb/knowledge_base.h"
#include "core/kb/proposition.h"
#include "core/plan/instantiate.h"

namespace mend::recovery {

//----------------------------------------------------------------------------------------------
// Vocabulary (thesis 4.2, 4.3)

enum class FailureType {
  kGoal,                // GOAL-FAILURE: only at the root
  kOperational,         // local to the action
  kInformation,         // needed information, incorrectly provided by an earlier action
  kPrecondition,        // never achieved by an earlier action
  kConstraint,          // MEND cannot make it true: human aid
  kInitialInformation,  // information no earlier action provided
  kInitialCondition,    // a precondition no earlier action was meant to achieve
};

// "goal", "operational", "information", "precondition", "constraint", "initial-information",
// "initial-condition".
std::string_view FailureTypeName(FailureType type);

// The failure type of a failure reason of the knowledge base.
FailureType FailureTypeOf(core::FailureKind kind);

enum class LinkKind {
  kNab,   // NEVER-ACHIEVED-BY: failure node -> action node
  kIpb,   // INCORRECTLY-PROVIDED-BY: failure node -> action node
  kPrff,  // POSSIBLE-REASON-FOR-FAILURE: action node -> failure node
};

// "NAB", "IPB", "PRFF".
std::string_view LinkKindName(LinkKind kind);

//----------------------------------------------------------------------------------------------
// Nodes and links

struct FailureNode {
  int id = 0;  // index in FailureTree::failures
  FailureType type = FailureType::kGoal;
  core::FailureKind kind = core::FailureKind::kOperational;  // the kb's kind (not for the goal)
  core::Proposition what;  // instantiated: SERVO-ERROR, LOCATION(ROCK1), WITHIN-GRASP(ROCK1)
  std::string reason;      // ToString(what)
  int action = -1;         // the action node it is a reason of; the failed action for the goal
  int severity = 0;        // SEVERITY of the reason (4.6.4); 0 for the goal
  bool pruned = false;     // removed by the history (step 7, Fig 4.2); kept to be drawn
  std::string pruned_why;
};

struct ActionNode {
  int id = 0;          // index in FailureTree::actions
  int trace_node = 0;  // the execution-trace node (the plan link of 4.3)
  std::string label;   // NODE-C
  core::ActionCall call;
  std::string call_text;  // "MOVE-HAND-TO-GRASP(ROCK1)"
};

// NAB and IPB lead from `failure` to `action`; PRFF from `action` to `failure`.
struct TreeLink {
  LinkKind kind = LinkKind::kPrff;
  int failure = 0;
  int action = 0;
};

// A possible reason that got no failure node, and which step of 4.4 removed it.
struct Elimination {
  int action = 0;  // the action node it is a reason of
  FailureType type = FailureType::kOperational;
  std::string reason;
  std::string why;  // "verified ...", "ruled out by the FRA-ROUTINE: ...", "unlikely: ..."
};

struct FailureTree {
  std::vector<FailureNode> failures;  // failures[0] is the goal failure (the root)
  std::vector<ActionNode> actions;    // actions[0] is the failed action
  std::vector<TreeLink> links;
  std::vector<Elimination> eliminated;
  std::string fra_rationale;  // what the failed action's FRA-ROUTINE concluded

  // Appends a node (its id set to its index) and returns the id.
  int AddFailure(FailureNode node);
  int AddAction(ActionNode node);
  // Appends a link.
  void Link(LinkKind kind, int failure, int action) { links.push_back({kind, failure, action}); }

  // The root, the goal failure. The tree must not be empty.
  const FailureNode& root() const { return failures.front(); }
  // The failure nodes `action` points to through PRFF, in order.
  std::vector<int> ReasonsOf(int action) const;
  // The action node a failure node points up to (NAB or IPB), if any.
  std::optional<int> LinkedAction(int failure) const;
  // The failure nodes not pruned.
  int LiveFailureCount() const;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_FAILURE_TREE_H_
