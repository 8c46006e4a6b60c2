#include "core/kb/statement.h"

#include <utility>

#include "core/kb/symbol.h"
#include "core/suggest.h"

namespace mend::core {
namespace {

enum class Slot { kAction, kParams, kProposition, kValue, kReason, kSteps };

struct RelationSpec {
  Relation relation;
  std::string_view name;
  std::vector<Slot> slots;
  std::string_view signature;  // for arity messages
};

const std::vector<RelationSpec>& Specs() {
  using S = Slot;
  static const std::vector<RelationSpec> specs = {
      {Relation::kActionType,
       "ACTION-TYPE",
       {S::kAction, S::kParams, S::kValue},
       "action, parameter list, EFFECTOR or SENSOR"},
      {Relation::kPrecondition,
       "PRECONDITION",
       {S::kAction, S::kParams, S::kProposition},
       "action, parameter list, condition"},
      {Relation::kConstraint,
       "CONSTRAINT",
       {S::kAction, S::kParams, S::kProposition},
       "action, parameter list, condition"},
      {Relation::kNeeded,
       "NEEDED",
       {S::kAction, S::kParams, S::kProposition},
       "action, parameter list, information"},
      {Relation::kResult,
       "RESULT",
       {S::kAction, S::kParams, S::kProposition},
       "action, parameter list, condition"},
      {Relation::kFinds,
       "FINDS",
       {S::kAction, S::kParams, S::kProposition},
       "action, parameter list, information"},
      {Relation::kProvides,
       "PROVIDES",
       {S::kAction, S::kParams, S::kProposition},
       "action, parameter list, information"},
      {Relation::kOperationalError,
       "OPERATIONAL-ERROR",
       {S::kAction, S::kParams, S::kProposition},
       "action, parameter list, error"},
      {Relation::kPtrig, "PTRIG", {S::kReason, S::kValue}, "failure reason, trigger"},
      {Relation::kToCorrect, "TO-CORRECT", {S::kReason, S::kSteps}, "failure reason, steps"},
      {Relation::kUndoSteps, "UNDO-STEPS", {S::kReason, S::kSteps}, "failure reason, steps"},
      {Relation::kRedoSteps, "REDO-STEPS", {S::kReason, S::kSteps}, "failure reason, steps"},
      {Relation::kSeverity, "SEVERITY", {S::kReason, S::kValue}, "failure reason, integer"},
      {Relation::kDecider, "DECIDER", {S::kReason, S::kValue}, "failure reason, SIMPLE or COMPLEX"},
  };
  return specs;
}

const RelationSpec& SpecOf(Relation relation) {
  for (const RelationSpec& spec : Specs()) {
    if (spec.relation == relation) return spec;
  }
  return Specs().front();
}

// Reads the slots of one form from its items, reporting what does not fit.
class SlotReader {
 public:
  SlotReader(const std::vector<SExpr>& items, std::size_t first, const std::string& file,
             DiagnosticSink* sink)
      : items_(items), next_(first), file_(file), sink_(sink) {}

  bool at_end() const { return next_ >= items_.size(); }
  std::size_t remaining() const { return items_.size() - next_; }
  const SExpr& peek() const { return items_[next_]; }

  bool Error(const SExpr& at, std::string message) {
    sink_->Error(LocationOf(at, file_), std::move(message));
    return false;
  }

  // An atom that is a NAME (upper case); `what` names the expected thing in messages.
  bool ReadName(std::string_view what, Symbol* out) {
    const SExpr& item = items_[next_++];
    if (!item.is_list() && ClassifySymbol(item.atom) == SymbolKind::kName) {
      *out = Symbol{item.atom, LocationOf(item, file_)};
      return true;
    }
    return Error(
        item, "expected " + std::string(what) + " (an upper-case name), found " + QuoteForm(item));
  }

  // A list of symbols; `parameters_only` demands lower-case parameters (a declaration).
  bool ReadSymbolList(bool parameters_only, std::vector<Symbol>* out, SourceLocation* where) {
    const SExpr& item = items_[next_++];
    if (!item.is_list()) {
      return Error(item, "expected a parenthesised parameter list such as (rock), found " +
                             QuoteInput(item.atom));
    }
    *where = LocationOf(item, file_);
    bool ok = true;
    for (const SExpr& element : item.items) ok = ReadArgument(element, parameters_only, out) && ok;
    return ok;
  }

  bool ReadProposition(LocatedProposition* out) {
    const SExpr& item = peek();
    if (item.is_list()) {  // (NAME arg ...)
      ++next_;
      if (item.items.empty() || item.items.front().is_list()) {
        return Error(item, "expected a condition such as (EMPTY-HAND) or WITHIN-GRASP (rock)");
      }
      SlotReader inner(item.items, 0, file_, sink_);
      if (!inner.ReadName("a condition name", &out->name)) return false;
      bool ok = true;
      while (!inner.at_end())
        ok = ReadArgument(inner.items_[inner.next_++], false, &out->args) && ok;
      return ok;
    }
    if (!ReadName("a condition name", &out->name)) return false;
    if (!at_end() && peek().is_list()) {  // NAME (arg ...)
      SourceLocation unused;
      return ReadSymbolList(false, &out->args, &unused);
    }
    return true;
  }

  bool ReadSteps(std::vector<LocatedStep>* out) {
    bool ok = true;
    while (!at_end()) {
      LocatedStep step;
      if (!ReadName("a step (an action or plan name)", &step.name)) {
        ok = false;
        continue;
      }
      if (!at_end() && peek().is_list()) {
        SourceLocation unused;
        ok = ReadSymbolList(false, &step.args, &unused) && ok;
      }
      out->push_back(std::move(step));
    }
    return ok;
  }

  bool ReadReason(ReasonRef* out);

  bool ReadValue(Symbol* out) {
    const SExpr& item = items_[next_++];
    if (item.is_list()) return Error(item, "expected a single value, found " + QuoteForm(item));
    *out = Symbol{item.atom, LocationOf(item, file_)};
    return true;
  }

 private:
  bool ReadArgument(const SExpr& element, bool parameters_only, std::vector<Symbol>* out) {
    if (element.is_list()) {
      return Error(element, "expected a symbol, found the list " + QuoteForm(element));
    }
    const SymbolKind kind = ClassifySymbol(element.atom);
    if (kind == SymbolKind::kMixedCase) {
      return Error(element, "symbol " + QuoteInput(element.atom) +
                                " mixes upper and lower case: parameters are lower case, "
                                "constants upper case");
    }
    if (parameters_only && kind != SymbolKind::kParameter) {
      return Error(element, "parameter " + QuoteInput(element.atom) + " must be a lower-case name");
    }
    if (kind == SymbolKind::kInvalid || kind == SymbolKind::kInteger) {
      return Error(element,
                   QuoteInput(element.atom) + " is not a parameter, constant or ?variable");
    }
    out->push_back(Symbol{element.atom, LocationOf(element, file_)});
    return true;
  }

  const std::vector<SExpr>& items_;
  std::size_t next_;
  const std::string& file_;
  DiagnosticSink* sink_;
};

bool SlotReader::ReadReason(ReasonRef* out) {
  const SExpr& item = items_[next_++];
  const std::string expected =
      "expected a failure reason such as (OPERATIONAL-ERROR LOCATE (rock) INACCURACY)";
  if (!item.is_list() || item.items.empty() || item.items.front().is_list()) {
    return Error(item, expected + ", found " + QuoteForm(item));
  }
  const std::optional<Relation> relation = RelationFromName(item.items.front().atom);
  const std::optional<FailureKind> kind = relation ? FailureKindOf(*relation) : std::nullopt;
  if (!kind) {
    return Error(item.items.front(),
                 "a failure reason is an OPERATIONAL-ERROR, NEEDED, PRECONDITION or CONSTRAINT "
                 "triple, not " +
                     QuoteInput(item.items.front().atom) +
                     DidYouMean(item.items.front().atom,
                                {"OPERATIONAL-ERROR", "NEEDED", "PRECONDITION", "CONSTRAINT"}));
  }
  out->kind = *kind;
  out->location = LocationOf(item, file_);
  SlotReader inner(item.items, 1, file_, sink_);
  if (inner.remaining() < 3) {
    return Error(item, "failure reason " + QuoteForm(item) +
                           " needs an action, a parameter list and what failed");
  }
  if (!inner.ReadName("an action name", &out->action)) return false;
  if (!inner.ReadSymbolList(true, &out->params, &out->params_location)) return false;
  if (!inner.ReadProposition(&out->what)) return false;
  if (!inner.at_end())
    return Error(inner.peek(),
                 "unexpected " + QuoteForm(inner.peek()) + " after the failure reason");
  return true;
}

bool ReadSlot(Slot slot, SlotReader& reader, Statement* out) {
  switch (slot) {
    case Slot::kAction:
      return reader.ReadName("an action name", &out->action);
    case Slot::kParams:
      return reader.ReadSymbolList(true, &out->params, &out->params_location);
    case Slot::kProposition:
      return reader.ReadProposition(&out->proposition);
    case Slot::kValue:
      return reader.ReadValue(&out->value);
    case Slot::kReason:
      return reader.ReadReason(&out->reason);
    case Slot::kSteps:
      return reader.ReadSteps(&out->steps);
  }
  return false;
}

}  // namespace

std::string_view RelationName(Relation relation) {
  return SpecOf(relation).name;
}

std::optional<Relation> RelationFromName(std::string_view name) {
  for (const RelationSpec& spec : Specs()) {
    if (spec.name == name) return spec.relation;
  }
  return std::nullopt;
}

std::vector<std::string> RelationNames() {
  std::vector<std::string> names;
  for (const RelationSpec& spec : Specs()) names.emplace_back(spec.name);
  return names;
}

std::optional<FailureKind> FailureKindOf(Relation relation) {
  switch (relation) {
    case Relation::kOperationalError:
      return FailureKind::kOperational;
    case Relation::kNeeded:
      return FailureKind::kInformation;
    case Relation::kPrecondition:
      return FailureKind::kPrecondition;
    case Relation::kConstraint:
      return FailureKind::kConstraint;
    default:
      return std::nullopt;
  }
}

std::optional<Statement> ReadStatement(const SExpr& form, const std::string& file,
                                       DiagnosticSink* sink) {
  if (form.items.empty() || form.items.front().is_list()) {
    sink->Error(LocationOf(form, file),
                "a triple starts with a relation name, e.g. "
                "(PRECONDITION GRASP (rock) WITHIN-GRASP (rock))");
    return std::nullopt;
  }
  const SExpr& head = form.items.front();
  const std::optional<Relation> relation = RelationFromName(head.atom);
  if (!relation) {
    sink->Error(LocationOf(head, file), "unknown relation " + QuoteInput(head.atom) +
                                            DidYouMean(head.atom, RelationNames()));
    return std::nullopt;
  }
  const RelationSpec& spec = SpecOf(*relation);
  Statement statement;
  statement.relation = *relation;
  statement.location = LocationOf(form, file);
  SlotReader reader(form.items, 1, file, sink);
  std::size_t groups = 0;
  for (Slot slot : spec.slots) {
    if (reader.at_end()) break;
    if (!ReadSlot(slot, reader, &statement)) return std::nullopt;
    ++groups;
  }
  const std::size_t written = groups + reader.remaining();
  if (written != spec.slots.size()) {
    sink->Error(LocationOf(head, file), "wrong number of arguments: " + head.atom + " takes " +
                                            std::to_string(spec.slots.size()) + " (" +
                                            std::string(spec.signature) + "), got " +
                                            std::to_string(written));
    return std::nullopt;
  }
  return statement;
}

}  // namespace mend::core
