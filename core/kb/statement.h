// One triple of a knowledge file as written, after its shape is checked (relation known, right
// number and kind of arguments) and before its names are resolved against the other triples.
#ifndef MEND_CORE_KB_STATEMENT_H_
#define MEND_CORE_KB_STATEMENT_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"
#include "core/kb/knowledge_base.h"
#include "core/kb/sexpr.h"

namespace mend::core {

enum class Relation {
  kActionType,
  kPrecondition,
  kConstraint,
  kNeeded,
  kResult,
  kFinds,
  kProvides,
  kOperationalError,
  kPtrig,
  kToCorrect,
  kUndoSteps,
  kRedoSteps,
  kSeverity,
  kDecider,
};

// The spelling of `relation` in knowledge files, e.g. "TO-CORRECT".
std::string_view RelationName(Relation relation);
// The relation spelled `name`, or nothing.
std::optional<Relation> RelationFromName(std::string_view name);
// Every relation name, in declaration order (for suggestions and documentation).
std::vector<std::string> RelationNames();
// The failure kind a relation declares (OPERATIONAL-ERROR, NEEDED, PRECONDITION, CONSTRAINT).
std::optional<FailureKind> FailureKindOf(Relation relation);

// A symbol and where it was written.
struct Symbol {
  std::string text;
  SourceLocation location;
};

struct LocatedProposition {
  Symbol name;
  std::vector<Symbol> args;
};

struct LocatedStep {
  Symbol name;
  std::vector<Symbol> args;
};

// A failure reason written inside another triple: (NEEDED MHTG (rock) LOCATION (rock)).
struct ReasonRef {
  FailureKind kind = FailureKind::kOperational;
  SourceLocation location;
  Symbol action;
  std::vector<Symbol> params;
  SourceLocation params_location;
  LocatedProposition what;
};

struct Statement {
  Relation relation = Relation::kActionType;
  SourceLocation location;
  // ACTION-TYPE and the fact relations (PRECONDITION ... OPERATIONAL-ERROR)
  Symbol action;
  std::vector<Symbol> params;
  SourceLocation params_location;
  LocatedProposition proposition;
  // PTRIG, TO-CORRECT, UNDO-STEPS, REDO-STEPS, SEVERITY, DECIDER
  ReasonRef reason;
  Symbol value;                    // ACTION-TYPE class, trigger, severity or DECIDER class
  std::vector<LocatedStep> steps;  // TO-CORRECT, UNDO-STEPS, REDO-STEPS
};

// Checks the shape of one top-level form and returns it as a statement, or reports why not.
std::optional<Statement> ReadStatement(const SExpr& form, const std::string& file,
                                       DiagnosticSink* sink);

}  // namespace mend::core

#endif  // MEND_CORE_KB_STATEMENT_H_
