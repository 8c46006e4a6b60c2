#include "core/kb/kb_parser.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string_view>

#include "core/kb/sexpr.h"
#include "core/kb/statement.h"
#include "core/kb/symbol.h"
#include "core/number_text.h"
#include "core/operative/completion.h"
#include "core/suggest.h"
#include "core/text_file.h"

namespace mend::core {
namespace {

// SEVERITY orders explanations; a bound far beyond any use keeps sums of them in an int.
constexpr std::int64_t kMaxSeverity = 1000000;

Proposition Plain(const LocatedProposition& located) {
  Proposition p{located.name.text, {}};
  for (const Symbol& arg : located.args) p.args.push_back(arg.text);
  return p;
}

std::string ParamText(const std::vector<Symbol>& params) {
  std::string text = "(";
  for (std::size_t i = 0; i < params.size(); ++i) text += (i ? " " : "") + params[i].text;
  return text + ")";
}

std::string ParamText(const std::vector<std::string>& params) {
  std::vector<Symbol> symbols;
  for (const std::string& p : params) symbols.push_back(Symbol{p, {}});
  return ParamText(symbols);
}

std::string AtLine(const SourceLocation& at) {
  return "line " + std::to_string(at.line) + ":" + std::to_string(at.column);
}

// Resolves shape-checked statements into action models, reporting every semantic error.
class Builder {
 public:
  explicit Builder(DiagnosticSink* sink) : sink_(sink) {}

  void Define(const Statement& s) {
    const auto found = models_.find(s.action.text);
    if (found != models_.end()) {
      Error(s.action.location, "action " + QuoteInput(s.action.text) +
                                   " is defined twice; first defined at " +
                                   AtLine(found->second.location));
      return;
    }
    ActionModel model;
    model.name = s.action.text;
    model.location = s.location;
    for (const Symbol& p : s.params) model.params.push_back(p.text);
    CheckUniqueParams(s.params);
    if (s.value.text == "EFFECTOR" || s.value.text == "SENSOR") {
      model.type = s.value.text == "EFFECTOR" ? ActionType::kEffector : ActionType::kSensor;
    } else {
      Error(s.value.location, "ACTION-TYPE is EFFECTOR or SENSOR, not " + QuoteInput(s.value.text) +
                                  DidYouMean(s.value.text, {"EFFECTOR", "SENSOR"}));
    }
    models_.emplace(model.name, std::move(model));
  }

  void AddFact(const Statement& s) {
    ActionModel* model = Resolve(s.action, s.params, s.params_location);
    if (model == nullptr || !CheckDeclared(*model, s.proposition.args)) return;
    const Proposition what = Plain(s.proposition);
    const std::string key = std::string(RelationName(s.relation)) + " " + ToString(what);
    const auto [first, inserted] = facts_.try_emplace(model->name + " " + key, s.location);
    if (!inserted) {
      Error(s.location, "(" + std::string(RelationName(s.relation)) + " " + model->name + " " +
                            ToString(what) + ") is given twice; first at " + AtLine(first->second));
      return;
    }
    if (const std::optional<FailureKind> kind = FailureKindOf(s.relation)) {
      FailureReason reason;
      reason.kind = *kind;
      reason.what = what;
      reason.location = s.location;
      model->failure_reasons.push_back(std::move(reason));
    } else if (s.relation == Relation::kResult) {
      model->results.push_back(what);
    } else if (s.relation == Relation::kFinds) {
      model->finds.push_back(what);
    } else {
      model->provides.push_back(what);
    }
  }

  void Annotate(const Statement& s) {
    ActionModel* model = nullptr;
    FailureReason* reason = ResolveReason(s.reason, &model);
    if (reason == nullptr) return;
    const std::string label = std::string(RelationName(s.relation)) + " of " + Describe(s.reason);
    const auto [first, inserted] = annotations_.try_emplace(label, s.location);
    if (!inserted && s.relation != Relation::kPtrig) {
      Error(s.location, label + " is defined twice; first defined at " + AtLine(first->second));
      return;
    }
    switch (s.relation) {
      case Relation::kPtrig:
        AddTrigger(s, reason);
        break;
      case Relation::kSeverity:
        SetSeverity(s.value, reason);
        break;
      case Relation::kDecider:
        if (s.value.text != "SIMPLE" && s.value.text != "COMPLEX") {
          Error(s.value.location, "DECIDER class is SIMPLE or COMPLEX, not " +
                                      QuoteInput(s.value.text) +
                                      DidYouMean(s.value.text, {"SIMPLE", "COMPLEX"}));
        } else {
          reason->decider =
              s.value.text == "SIMPLE" ? DeciderClass::kSimple : DeciderClass::kComplex;
        }
        break;
      default:
        AddSteps(s, *model, reason);
        break;
    }
  }

  // Step names that are not actions; checked against plans later.
  std::vector<Step> TakeUnresolved() { return std::move(unresolved_); }
  std::map<std::string, ActionModel> TakeModels() { return std::move(models_); }

 private:
  void Error(const SourceLocation& at, std::string message) {
    sink_->Error(at, std::move(message));
  }

  void SetSeverity(const Symbol& value, FailureReason* reason) {
    if (ClassifySymbol(value.text) != SymbolKind::kInteger) {
      Error(value.location, "SEVERITY is an integer, not " + QuoteInput(value.text));
      return;
    }
    const Converted<std::int64_t> severity = ToInteger(value.text, -kMaxSeverity, kMaxSeverity);
    if (!severity.ok()) {
      Error(value.location, "SEVERITY " + QuoteInput(value.text) + " " + severity.problem);
      return;
    }
    reason->severity = static_cast<int>(*severity.value);
  }

  std::vector<std::string> ActionNames() const {
    std::vector<std::string> names;
    for (const auto& [name, model] : models_) names.push_back(name);
    return names;
  }

  void CheckUniqueParams(const std::vector<Symbol>& params) {
    std::set<std::string_view> seen;  // not a scan per parameter: a list may be long
    for (const Symbol& param : params) {
      if (!seen.insert(param.text).second) {
        Error(param.location, "parameter " + QuoteInput(param.text) + " is declared twice");
      }
    }
  }

  ActionModel* Resolve(const Symbol& action, const std::vector<Symbol>& params,
                       const SourceLocation& params_at) {
    const auto it = models_.find(action.text);
    if (it == models_.end()) {
      Error(action.location, "action " + QuoteInput(action.text) +
                                 " is not defined (no ACTION-TYPE)" +
                                 DidYouMean(action.text, ActionNames()));
      return nullptr;
    }
    std::vector<std::string> written;
    for (const Symbol& p : params) written.push_back(p.text);
    if (written != it->second.params) {
      Error(params_at, "parameter list " + ParamText(params) + " of " + action.text +
                           " does not match its declaration " + ParamText(it->second.params) +
                           " at " + AtLine(it->second.location));
      return nullptr;
    }
    return &it->second;
  }

  // Every lower-case argument must be a parameter of `model`.
  bool CheckDeclared(const ActionModel& model, const std::vector<Symbol>& args) {
    bool ok = true;
    for (const Symbol& arg : args) {
      if (ClassifySymbol(arg.text) != SymbolKind::kParameter) continue;
      if (std::find(model.params.begin(), model.params.end(), arg.text) != model.params.end()) {
        continue;
      }
      Error(arg.location, "parameter " + QuoteInput(arg.text) + " is not declared by " +
                              model.name + " " + ParamText(model.params) +
                              DidYouMean(arg.text, model.params));
      ok = false;
    }
    return ok;
  }

  std::string Describe(const ReasonRef& ref) const {
    return "(" + std::string(FailureKindRelation(ref.kind)) + " " + ref.action.text + " " +
           ParamText(ref.params) + " " + ToString(Plain(ref.what)) + ")";
  }

  FailureReason* ResolveReason(const ReasonRef& ref, ActionModel** model_out) {
    ActionModel* model = Resolve(ref.action, ref.params, ref.params_location);
    if (model == nullptr || !CheckDeclared(*model, ref.what.args)) return nullptr;
    const Proposition what = Plain(ref.what);
    std::vector<std::string> names;
    for (FailureReason& reason : model->failure_reasons) {
      if (reason.kind != ref.kind) continue;
      if (reason.what == what) {
        *model_out = model;
        return &reason;
      }
      names.push_back(ToString(reason.what));
    }
    Error(ref.location, "failure reason " + Describe(ref) + " is not declared" +
                            DidYouMean(ToString(what), names));
    return nullptr;
  }

  void AddTrigger(const Statement& s, FailureReason* reason) {
    const std::vector<std::string>& known = KnownTriggers();
    if (std::find(known.begin(), known.end(), s.value.text) == known.end()) {
      Error(s.value.location,
            "unknown trigger " + QuoteInput(s.value.text) + DidYouMean(s.value.text, known));
      return;
    }
    if (std::find(reason->triggers.begin(), reason->triggers.end(), s.value.text) !=
        reason->triggers.end()) {
      Error(s.location, "PTRIG " + s.value.text + " of " + Describe(s.reason) + " is given twice");
      return;
    }
    reason->triggers.push_back(s.value.text);
  }

  void AddSteps(const Statement& s, const ActionModel& model, FailureReason* reason) {
    const bool operational = reason->kind == FailureKind::kOperational;
    if (reason->kind == FailureKind::kConstraint) {
      Error(s.location, std::string(RelationName(s.relation)) +
                            " cannot apply to a constraint: MEND cannot correct a constraint "
                            "error and asks for human aid (thesis 4.5)");
      return;
    }
    if ((s.relation == Relation::kToCorrect) != operational) {
      Error(s.location, operational ? "an operational error is corrected by TO-CORRECT, not " +
                                          std::string(RelationName(s.relation))
                                    : "precondition and information errors take UNDO-STEPS and "
                                      "REDO-STEPS, not TO-CORRECT");
      return;
    }
    std::vector<Step> steps;
    for (const LocatedStep& located : s.steps) {
      if (located.name.text == kNullPlan && s.steps.size() > 1) {
        Error(located.name.location, "NULL-PLAN stands alone: it means no steps");
        return;
      }
      if (located.name.text == kNullPlan) continue;
      Step step{located.name.text, {}, located.name.location};
      for (const Symbol& arg : located.args) step.args.push_back(arg.text);
      if (!CheckDeclared(model, located.args) || !CheckStepArity(located)) return;
      if (models_.find(step.name) == models_.end()) unresolved_.push_back(step);
      steps.push_back(std::move(step));
    }
    std::vector<Step>& target = s.relation == Relation::kToCorrect   ? reason->to_correct
                                : s.relation == Relation::kUndoSteps ? reason->undo_steps
                                                                     : reason->redo_steps;
    target = std::move(steps);
  }

  bool CheckStepArity(const LocatedStep& step) {
    const auto it = models_.find(step.name.text);
    if (it == models_.end() || it->second.params.size() == step.args.size()) return true;
    Error(step.name.location,
          step.name.text + " takes " + std::to_string(it->second.params.size()) + " argument(s) " +
              ParamText(it->second.params) + ", got " + std::to_string(step.args.size()));
    return false;
  }

  DiagnosticSink* sink_;
  std::map<std::string, ActionModel> models_;
  std::map<std::string, SourceLocation> facts_;
  std::map<std::string, SourceLocation> annotations_;
  std::vector<Step> unresolved_;
};

bool IsAnnotation(Relation r) {
  return r == Relation::kPtrig || r == Relation::kToCorrect || r == Relation::kUndoSteps ||
         r == Relation::kRedoSteps || r == Relation::kSeverity || r == Relation::kDecider;
}

}  // namespace

const std::vector<std::string>& KnownTriggers() {
  static const std::vector<std::string> triggers = [] {
    std::vector<std::string> names{std::string(kNullTrigger), "FINISH-UP"};
    for (Completion c : {Completion::kToleranceExceeded, Completion::kSaturation,
                         Completion::kNotReachable, Completion::kNotFound}) {
      names.emplace_back(CompletionName(c));
    }
    return names;
  }();
  return triggers;
}

Parsed<KnowledgeBase> ParseKnowledgeBase(std::string_view text, const std::string& file) {
  Parsed<KnowledgeBase> parsed;
  DiagnosticSink sink(&parsed.diagnostics, file);
  std::string storage;
  std::vector<Statement> statements;
  if (CheckTextSize(text, kMaxKnowledgeFileBytes, file, &sink)) {
    for (const SExpr& form : ReadSExprs(PrepareText(text, &storage), file, &sink)) {
      if (sink.full()) break;
      if (std::optional<Statement> s = ReadStatement(form, file, &sink)) {
        statements.push_back(std::move(*s));
      }
    }
  }
  // definitions first, then facts, then what is said about failure reasons: order-free files
  Builder builder(&sink);
  for (const Statement& s : statements) {
    if (s.relation == Relation::kActionType && !sink.full()) builder.Define(s);
  }
  for (const Statement& s : statements) {
    if (s.relation != Relation::kActionType && !IsAnnotation(s.relation) && !sink.full()) {
      builder.AddFact(s);
    }
  }
  for (const Statement& s : statements) {
    if (IsAnnotation(s.relation) && !sink.full()) builder.Annotate(s);
  }
  sink.Finish();
  if (HasErrors(parsed.diagnostics)) return parsed;
  KnowledgeBase kb;
  for (auto& [name, model] : builder.TakeModels()) kb.Add(std::move(model));
  for (Step& step : builder.TakeUnresolved()) kb.AddUnresolvedStep(std::move(step));
  parsed.value = std::move(kb);
  return parsed;
}

Parsed<KnowledgeBase> LoadKnowledgeBaseFile(const std::string& path) {
  Parsed<std::string> text = ReadTextFile(path, kMaxKnowledgeFileBytes);
  if (!text.ok()) {
    Parsed<KnowledgeBase> parsed;
    parsed.diagnostics = std::move(text.diagnostics);
    return parsed;
  }
  return ParseKnowledgeBase(*text.value, path);
}

}  // namespace mend::core
