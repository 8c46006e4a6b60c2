// Knowledge about actions (thesis 3.4, 4.5, Appendix 1): the declarative model of each action
// and its failure reason model, built from actions.kb. Read-only once built.
#ifndef MEND_CORE_KB_KNOWLEDGE_BASE_H_
#define MEND_CORE_KB_KNOWLEDGE_BASE_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"
#include "core/kb/proposition.h"

namespace mend::core {

//----------------------------------------------------------------------------------------------
// Vocabulary

// ACTION-TYPE: an EFFECTOR changes the world (ARM), a SENSOR only finds things out (EYE).
enum class ActionType { kEffector, kSensor };

// The four kinds of failure reason of thesis 4.2, with the relation that declares each.
enum class FailureKind {
  kOperational,   // OPERATIONAL-ERROR
  kInformation,   // NEEDED
  kPrecondition,  // PRECONDITION
  kConstraint,    // CONSTRAINT
};

// DECIDER's classes (thesis 5.5): SIMPLE goes straight to PLAN-PATCHER, COMPLEX to MOA.
enum class DeciderClass { kSimple, kComplex };

// "OPERATIONAL-ERROR", "NEEDED", "PRECONDITION", "CONSTRAINT".
std::string_view FailureKindRelation(FailureKind kind);
// "operational", "information", "precondition", "constraint" (thesis 4.2 wording).
std::string_view FailureKindName(FailureKind kind);
// "SIMPLE" or "COMPLEX".
std::string_view DeciderClassName(DeciderClass decider);

// The reserved step name meaning "no steps" in UNDO-STEPS and REDO-STEPS (thesis 4.6.2).
inline constexpr std::string_view kNullPlan = "NULL-PLAN";
// The trigger name saying a failure reason can go undetected (thesis 4.5).
inline constexpr std::string_view kNullTrigger = "NTRIG";

//----------------------------------------------------------------------------------------------
// Models

// One step of a corrective sequence: an action or a plan applied to symbols.
struct Step {
  std::string name;
  std::vector<std::string> args;
  SourceLocation location;
};

// A possible reason for failure of an action, with what the failure reason model says about
// it (thesis 4.5): how it can be triggered, how to correct it, how bad it is.
struct FailureReason {
  FailureKind kind = FailureKind::kOperational;
  Proposition what;  // SERVO-ERROR, LOCATION(rock), WITHIN-GRASP(rock), GRASPABLE(rock)
  SourceLocation location;
  std::vector<std::string> triggers;  // PTRIG: NTRIG, a completion name or FINISH-UP
  std::vector<Step> to_correct;       // TO-CORRECT (operational errors)
  std::vector<Step> undo_steps;       // UNDO-STEPS (precondition and information errors)
  std::vector<Step> redo_steps;       // REDO-STEPS
  int severity = 0;                   // SEVERITY: the larger, the more preferred explanation
  DeciderClass decider = DeciderClass::kComplex;  // DECIDER (COMPLEX when not given)

  // True when PTRIG lists NTRIG: the failure can go untriggered.
  bool CanGoUntriggered() const;
};

// The declarative model of one action (thesis Fig 3.6, Appendix 1).
struct ActionModel {
  std::string name;
  std::vector<std::string> params;  // formal parameters, lower case: (rock station)
  ActionType type = ActionType::kEffector;
  SourceLocation location;  // of its ACTION-TYPE triple
  std::vector<FailureReason>
      failure_reasons;                // OPERATIONAL-ERROR, NEEDED, PRECONDITION, CONSTRAINT
  std::vector<Proposition> results;   // RESULT: the intended effects
  std::vector<Proposition> finds;     // FINDS: information it finds out
  std::vector<Proposition> provides;  // PROVIDES: information it makes known as a side effect

  // The failure reasons of one kind, in file order.
  std::vector<const FailureReason*> ReasonsOfKind(FailureKind kind) const;
  // The failure reason of `kind` about `what`, or null.
  const FailureReason* FindReason(FailureKind kind, const Proposition& what) const;
  // Parameter name -> argument, for a call with `args` (extra args ignored, missing unbound).
  Bindings Bind(const std::vector<std::string>& args) const;
};

// Every action model, by name.
class KnowledgeBase {
 public:
  // Adds `model`; the parser guarantees names are unique.
  void Add(ActionModel model);

  // The model of `action`, or null when no such action is defined.
  const ActionModel* FindAction(std::string_view action) const;

  // All action names, sorted.
  std::vector<std::string> ActionNames() const;

  // The step references (TO-CORRECT, UNDO-STEPS, REDO-STEPS) that name no action: they must
  // name plans, which only a plan library can confirm (see core/check.h).
  const std::vector<Step>& UnresolvedSteps() const { return unresolved_steps_; }
  // Records a step that names no action (the parser and the loader call it).
  void AddUnresolvedStep(Step step) { unresolved_steps_.push_back(std::move(step)); }

 private:
  std::map<std::string, ActionModel, std::less<>> actions_;
  std::vector<Step> unresolved_steps_;
};

}  // namespace mend::core

#endif  // MEND_CORE_KB_KNOWLEDGE_BASE_H_
