#include "recovery/outcome_model_parser.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string_view>

#include "core/kb/sexpr.h"
#include "core/kb/symbol.h"
#include "core/number_text.h"
#include "core/suggest.h"
#include "core/text_file.h"

namespace mend::recovery {
namespace {

using core::SExpr;
using core::SourceLocation;

const std::vector<std::string>& ClauseNames() {
  static const std::vector<std::string> names = {
      "ACTION",      "APPLIES-TO",        "OUTCOMES",          "FEEDBACK",
      "ACQUIRE",     "ACQUIRE-WHEN",      "RECOVERY",          "READINGS",
      "FREQUENCIES", "ANOMALY-THRESHOLD", "ANOMALY-THRESHOLDS"};
  return names;
}

std::string AtLine(const SourceLocation& at) {
  return "line " + std::to_string(at.line) + ":" + std::to_string(at.column);
}

std::string ParamText(const std::vector<std::string>& params) {
  std::string text = "(";
  for (std::size_t i = 0; i < params.size(); ++i) text += (i ? " " : "") + params[i];
  return text + ")";
}

bool IsName(const SExpr& e) {
  return e.is_atom() && core::ClassifySymbol(e.atom) == core::SymbolKind::kName;
}

bool Contains(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Reads one (OUTCOME-MODEL NAME clause...) form, reporting every error it has.
class ModelReader {
 public:
  ModelReader(const std::string& file, core::DiagnosticSink* sink) : file_(file), sink_(sink) {}

  // The model, or nothing when the form has an error; `*named` is set when it had a name.
  std::optional<OutcomeModel> Read(const SExpr& form, bool* named) {
    *named = false;
    const std::size_t before = sink_->errors();
    if (!ReadHead(form)) return std::nullopt;
    *named = true;
    std::map<std::string, std::vector<const SExpr*>> clauses;
    for (std::size_t i = 2; i < form.items.size(); ++i) {
      const SExpr& clause = form.items[i];
      if (!clause.is_list() || clause.items.empty() || !clause.items.front().is_atom()) {
        Error(clause,
              "expected a clause such as (OUTCOMES O1 O2 ...), found " + core::QuoteForm(clause));
      } else if (!Contains(ClauseNames(), clause.items.front().atom)) {
        const std::string& head = clause.items.front().atom;
        Error(clause.items.front(),
              "unknown clause " + core::QuoteInput(head) + core::DidYouMean(head, ClauseNames()));
      } else {
        clauses[clause.items.front().atom].push_back(&clause);
      }
    }
    const SExpr* action = Once(clauses["ACTION"]);
    if (action != nullptr) action_ok_ = ReadAction(*action);
    if (const SExpr* applies = Once(clauses["APPLIES-TO"])) {
      ReadNames(*applies, "a failure reason name", "reason", &model_.applies_to,
                &model_.applies_to_where);
    }
    const SExpr* outcomes = Once(clauses["OUTCOMES"]);
    if (outcomes != nullptr) {
      outcomes_ok_ =
          ReadNames(*outcomes, "an outcome name", "outcome", &model_.outcomes, &outcome_where_);
    }
    if (action == nullptr) Error(model_.where, "outcome model '" + model_.name + "' has no ACTION");
    if (outcomes == nullptr) {
      Error(model_.where, "outcome model '" + model_.name + "' has no OUTCOMES");
    }
    for (std::size_t i = 2; i < form.items.size(); ++i) {  // tests in file order
      const SExpr& clause = form.items[i];
      if (!clause.is_list() || clause.items.empty()) continue;
      const std::string& head = clause.items.front().atom;
      if (head == "FEEDBACK") ReadTest(clause, OutcomeTest::Kind::kFeedback);
      if (head == "ACQUIRE") ReadTest(clause, OutcomeTest::Kind::kAcquire);
    }
    for (const SExpr* clause : clauses["ACQUIRE-WHEN"]) ReadRule(*clause);
    for (const SExpr* clause : clauses["RECOVERY"]) ReadRecovery(*clause);
    for (const SExpr* clause : clauses["READINGS"]) ReadReadings(*clause);
    if (const SExpr* frequencies = Once(clauses["FREQUENCIES"])) ReadFrequencies(*frequencies);
    if (const SExpr* threshold = Once(clauses["ANOMALY-THRESHOLD"])) ReadThreshold(*threshold);
    if (const SExpr* thresholds = Once(clauses["ANOMALY-THRESHOLDS"])) {
      if (model_.anomaly_threshold) {
        Error(thresholds->items.front(),
              "give ANOMALY-THRESHOLD (one for the readings) or ANOMALY-THRESHOLDS (one per "
              "outcome), not both");
      } else {
        ReadThresholds(*thresholds);
      }
    }
    for (std::size_t i = 0; i < model_.outcomes.size(); ++i) {
      if (model_.RecoveryOf(model_.outcomes[i]) != nullptr) continue;
      Error(outcome_where_[i], "outcome '" + model_.outcomes[i] +
                                   "' has no RECOVERY (write (RECOVERY " + model_.outcomes[i] +
                                   " NULL-PLAN) for none)");
    }
    if (sink_->errors() != before) return std::nullopt;
    return model_;
  }

  const OutcomeModel& model() const { return model_; }

 private:
  void Error(const SourceLocation& at, std::string message) {
    sink_->Error(at, std::move(message));
  }
  void Error(const SExpr& at, std::string message) {
    Error(core::LocationOf(at, file_), std::move(message));
  }

  bool ReadHead(const SExpr& form) {
    const std::string shape = "a top-level form is (OUTCOME-MODEL NAME clause...)";
    if (form.items.empty() || !form.items.front().is_atom()) {
      Error(form, shape);
      return false;
    }
    const SExpr& head = form.items.front();
    if (head.atom != "OUTCOME-MODEL") {
      Error(head, shape + ", not " + core::QuoteInput(head.atom) +
                      core::DidYouMean(head.atom, {"OUTCOME-MODEL"}));
      return false;
    }
    if (form.items.size() < 2) {
      Error(head, "OUTCOME-MODEL needs a name and its clauses");
      return false;
    }
    if (!IsName(form.items[1])) {
      Error(form.items[1],
            "expected a model name (an upper-case name), found " + core::QuoteForm(form.items[1]));
      return false;
    }
    model_.name = form.items[1].atom;
    model_.where = core::LocationOf(form.items[1], file_);
    return true;
  }

  // The first of `clauses` (null when none); the others are reported as given twice.
  const SExpr* Once(const std::vector<const SExpr*>& clauses) {
    for (std::size_t i = 1; i < clauses.size(); ++i) {
      Error(*clauses[i], clauses[i]->items.front().atom + " is given twice; first at " +
                             AtLine(core::LocationOf(*clauses[0], file_)));
    }
    return clauses.empty() ? nullptr : clauses.front();
  }

  bool ReadAction(const SExpr& clause) {
    const std::vector<SExpr>& items = clause.items;
    if (items.size() != 3) {
      Error(items.front(),
            "ACTION takes an action name and a parameter list, e.g. (ACTION "
            "MOVE-HAND-TO-GRASP (rock)); got " +
                std::to_string(items.size() - 1) + " element(s)");
      return false;
    }
    bool ok = true;
    if (!IsName(items[1])) {
      Error(items[1],
            "expected an action name (an upper-case name), found " + core::QuoteForm(items[1]));
      ok = false;
    }
    model_.action = items[1].atom;
    model_.action_where = core::LocationOf(items[1], file_);
    if (!items[2].is_list()) {
      Error(items[2], "expected a parenthesised parameter list such as (rock), found " +
                          core::QuoteInput(items[2].atom));
      return false;
    }
    std::set<std::string_view> seen;  // not a scan per parameter: a list may be long
    for (const SExpr& param : items[2].items) {
      if (!param.is_atom() || core::ClassifySymbol(param.atom) != core::SymbolKind::kParameter) {
        Error(param, "parameter " + core::QuoteForm(param) + " must be a lower-case name");
        ok = false;
      } else if (!seen.insert(param.atom).second) {
        Error(param, "parameter " + core::QuoteInput(param.atom) + " is declared twice");
        ok = false;
      } else {
        model_.params.push_back(param.atom);
      }
    }
    return ok;
  }

  // The names of an OUTCOMES or APPLIES-TO clause: at least one, each once.
  bool ReadNames(const SExpr& clause, std::string_view what, std::string_view noun,
                 std::vector<std::string>* names, std::vector<SourceLocation>* where) {
    const std::string& head = clause.items.front().atom;
    if (clause.items.size() < 2) {
      Error(clause.items.front(), head + " needs at least one " + std::string(noun) + " name");
      return false;
    }
    bool ok = true;
    std::set<std::string> seen(names->begin(), names->end());
    for (std::size_t i = 1; i < clause.items.size(); ++i) {
      const SExpr& item = clause.items[i];
      if (!IsName(item)) {
        Error(item, "expected " + std::string(what) + " (an upper-case name), found " +
                        core::QuoteForm(item));
        ok = false;
      } else if (!seen.insert(item.atom).second) {
        Error(item, std::string(noun) + " " + core::QuoteInput(item.atom) + " is listed twice");
        ok = false;
      } else {
        names->push_back(item.atom);
        where->push_back(core::LocationOf(item, file_));
      }
    }
    return ok;
  }

  void ReadTest(const SExpr& clause, OutcomeTest::Kind kind) {
    const bool acquire = kind == OutcomeTest::Kind::kAcquire;
    const std::vector<SExpr>& items = clause.items;
    const std::size_t first_entry = acquire ? 3 : 2;
    if (items.size() < first_entry) {
      Error(items.front(), items.front().atom + " needs a test name, " +
                               (acquire ? "a cost " : "") + "and one entry per outcome");
      return;
    }
    if (!IsName(items[1])) {
      Error(items[1],
            "expected a test name (an upper-case name), found " + core::QuoteForm(items[1]));
      return;
    }
    OutcomeTest test;
    test.name = items[1].atom;
    test.kind = kind;
    test.where = core::LocationOf(items[1], file_);
    if (acquire) ReadCost(items[2], &test.cost);
    for (std::size_t i = first_entry; i < items.size(); ++i) {
      const std::string& text = items[i].is_atom() ? items[i].atom : std::string();
      const bool ok = text == "1" || text == "-1" || text == "0";
      test.entries.push_back(text == "1" ? 1 : text == "-1" ? -1 : 0);
      if (!ok) Error(items[i], "expected an entry 1, -1 or 0, found " + core::QuoteForm(items[i]));
    }
    const std::size_t wanted = model_.outcomes.size();
    if (outcomes_ok_ && test.entries.size() != wanted) {
      const std::string message = "expected " + std::to_string(wanted) +
                                  " entries (one per outcome), found " +
                                  std::to_string(test.entries.size());
      if (test.entries.size() < wanted) Error(items[1], message);
      if (test.entries.size() > wanted) Error(items[first_entry + wanted], message);
    }
    const int previous = model_.TestIndex(test.name);
    if (previous >= 0) {
      Error(items[1], "test '" + test.name + "' is defined twice; first defined at " +
                          AtLine(model_.tests[previous].where));
      return;
    }
    model_.tests.push_back(std::move(test));
  }

  void ReadCost(const SExpr& item, double* cost) {
    const core::Converted<double> value =
        item.is_atom() ? core::ToNumber(item.atom, 0, HUGE_VAL, /*open_lo=*/true)
                       : core::Converted<double>{std::nullopt, "is a list"};
    if (!value.ok()) {
      Error(item, "expected a cost (a positive number), found " + core::QuoteForm(item));
      return;
    }
    *cost = *value.value;
  }

  // Reports `item` unless it names an outcome of the model.
  bool CheckOutcome(const SExpr& item) {
    if (!IsName(item)) {
      Error(item, "expected an outcome name (an upper-case name), found " + core::QuoteForm(item));
      return false;
    }
    if (model_.OutcomeIndex(item.atom) >= 0) return true;
    if (!model_.outcomes.empty()) {  // else: no OUTCOMES, reported once
      Error(item, core::QuoteInput(item.atom) + " is not an outcome of " + model_.name +
                      core::DidYouMean(item.atom, model_.outcomes));
    }
    return false;
  }

  void ReadRule(const SExpr& clause) {
    const std::vector<SExpr>& items = clause.items;
    if (items.size() < 3) {
      Error(items.front(), "ACQUIRE-WHEN needs an ACQUIRE test and at least one outcome");
      return;
    }
    AcquireRule rule;
    rule.test = core::ToString(items[1]);
    rule.where = core::LocationOf(items[1], file_);
    const int index = model_.TestIndex(rule.test);
    if (index >= 0 && model_.tests[index].kind == OutcomeTest::Kind::kFeedback) {
      Error(items[1], core::QuoteInput(rule.test) +
                          " is a FEEDBACK test: ACQUIRE-WHEN names an ACQUIRE " +
                          "test (feedback is read without acting)");
    } else if (index < 0) {
      std::vector<std::string> acquired;
      for (const OutcomeTest& test : model_.tests) {
        if (test.kind == OutcomeTest::Kind::kAcquire) acquired.push_back(test.name);
      }
      Error(items[1], core::QuoteInput(rule.test) + " is not an ACQUIRE test of " + model_.name +
                          core::DidYouMean(rule.test, acquired));
    }
    for (std::size_t i = 2; i < items.size(); ++i) {
      if (CheckOutcome(items[i])) rule.if_any.push_back(items[i].atom);
    }
    model_.rules.push_back(std::move(rule));
  }

  void ReadRecovery(const SExpr& clause) {
    const std::vector<SExpr>& items = clause.items;
    if (items.size() < 2) {
      Error(items.front(), "RECOVERY needs an outcome and its steps (NULL-PLAN for none)");
      return;
    }
    if (!CheckOutcome(items[1])) return;
    OutcomeRecovery recovery;
    recovery.outcome = items[1].atom;
    recovery.where = core::LocationOf(items[1], file_);
    if (const OutcomeRecovery* first = model_.RecoveryOf(recovery.outcome)) {
      Error(items[1], "RECOVERY of " + recovery.outcome + " is given twice; first at " +
                          AtLine(first->where));
      return;
    }
    if (items.size() == 2) {
      Error(clause, "RECOVERY of " + recovery.outcome + " needs steps, or NULL-PLAN for none");
    }
    for (std::size_t i = 2; i < items.size(); ++i) {
      const SExpr& name = items[i];
      if (!IsName(name)) {
        Error(name, "expected a step (an action or plan name), found " + core::QuoteForm(name));
        continue;
      }
      if (name.atom == core::kNullPlan) {
        if (items.size() > 3) Error(name, "NULL-PLAN stands alone: it means no steps");
        continue;
      }
      if (name.atom == kHumanAidRecovery) {
        if (items.size() > 3) Error(name, "HUMAN-AID stands alone: it means ask a person");
        recovery.human_aid = true;
        continue;
      }
      core::Step step{name.atom, {}, core::LocationOf(name, file_)};
      if (i + 1 < items.size() && items[i + 1].is_list()) {
        for (const SExpr& arg : items[++i].items) {
          if (CheckArgument(step.name, arg)) step.args.push_back(arg.atom);
        }
      }
      recovery.steps.push_back(std::move(step));
    }
    model_.recoveries.push_back(std::move(recovery));
  }

  // A count of the failures learned from: a whole number from 0.
  static std::optional<int> Count(std::string_view text) {
    const core::Converted<std::int64_t> value = core::ToInteger(text, 0, 1'000'000'000);
    if (!value.ok()) return std::nullopt;
    return static_cast<int>(*value.value);
  }

  // Reports a clause with the wrong number of per-outcome items.
  bool OnePerOutcome(const SExpr& clause, std::size_t first, const std::string& what) {
    const std::size_t wanted = model_.outcomes.size();
    const std::size_t found = clause.items.size() - first;
    if (!outcomes_ok_ || found == wanted) return outcomes_ok_;
    Error(found < wanted ? clause.items.front() : clause.items[first + wanted],
          "expected " + std::to_string(wanted) + " " + what + " (one per outcome), found " +
              std::to_string(found));
    return false;
  }

  // (READINGS TEST k/n ...): the test read true in k of the n failures of each outcome.
  void ReadReadings(const SExpr& clause) {
    const std::vector<SExpr>& items = clause.items;
    if (items.size() < 2) {
      Error(items.front(), "READINGS needs a test name and one count k/n per outcome");
      return;
    }
    const int index = model_.TestIndex(core::ToString(items[1]));
    if (index < 0) {
      std::vector<std::string> names;
      for (const OutcomeTest& test : model_.tests) names.push_back(test.name);
      Error(items[1], core::QuoteForm(items[1]) + " is not a test of " + model_.name +
                          core::DidYouMean(core::ToString(items[1]), names));
      return;
    }
    OutcomeTest& test = model_.tests[index];
    if (!test.readings.empty()) {
      Error(items[1], "READINGS of " + test.name + " are given twice");
      return;
    }
    std::vector<ReadingCount> readings;
    bool ok = OnePerOutcome(clause, 2, "counts");
    for (std::size_t i = 2; i < items.size(); ++i) {
      const std::string text = items[i].is_atom() ? items[i].atom : "";
      const std::size_t slash = text.find('/');
      const std::optional<int> k =
          slash == std::string::npos ? std::nullopt : Count(text.substr(0, slash));
      const std::optional<int> n =
          slash == std::string::npos ? std::nullopt : Count(text.substr(slash + 1));
      if (!k || !n || *k > *n) {
        Error(items[i], "expected a count k/n (k true readings of n, 0 <= k <= n), found " +
                            core::QuoteForm(items[i]));
        ok = false;
        continue;
      }
      readings.push_back({*k, *n});
    }
    if (ok) test.readings = std::move(readings);
  }

  // (FREQUENCIES n ...): how many failures of each outcome the model was learned from.
  void ReadFrequencies(const SExpr& clause) {
    bool ok = OnePerOutcome(clause, 1, "counts");
    std::vector<int> frequencies;
    for (std::size_t i = 1; i < clause.items.size(); ++i) {
      const std::optional<int> n =
          clause.items[i].is_atom() ? Count(clause.items[i].atom) : std::nullopt;
      if (!n) {
        Error(clause.items[i], "expected a count (a whole number from 0), found " +
                                   core::QuoteForm(clause.items[i]));
        ok = false;
        continue;
      }
      frequencies.push_back(*n);
    }
    if (ok) model_.frequencies = std::move(frequencies);
  }

  // (ANOMALY-THRESHOLD x): a natural log of a likelihood, at most 0.
  void ReadThreshold(const SExpr& clause) {
    const std::vector<SExpr>& items = clause.items;
    const core::Converted<double> value =
        items.size() == 2 && items[1].is_atom()
            ? core::ToNumber(items[1].atom, -HUGE_VAL, 0)
            : core::Converted<double>{std::nullopt, "not one number"};
    if (!value.ok()) {
      Error(items.size() == 2 ? items[1] : items.front(),
            "ANOMALY-THRESHOLD takes one log-likelihood (a number at most 0), e.g. "
            "(ANOMALY-THRESHOLD -6.5)");
      return;
    }
    model_.anomaly_threshold = *value.value;
  }

  // (ANOMALY-THRESHOLDS x ...): one log-likelihood (at most 0) or NONE per outcome.
  void ReadThresholds(const SExpr& clause) {
    bool ok = OnePerOutcome(clause, 1, "thresholds");
    std::vector<std::optional<double>> thresholds;
    for (std::size_t i = 1; i < clause.items.size(); ++i) {
      const SExpr& item = clause.items[i];
      if (item.is_atom() && item.atom == "NONE") {
        thresholds.push_back(std::nullopt);
        continue;
      }
      const core::Converted<double> value =
          item.is_atom() ? core::ToNumber(item.atom, -HUGE_VAL, 0)
                         : core::Converted<double>{std::nullopt, "not a number"};
      if (!value.ok()) {
        Error(item, "expected a log-likelihood (a number at most 0) or NONE, found " +
                        core::QuoteForm(item));
        ok = false;
        continue;
      }
      thresholds.push_back(*value.value);
    }
    if (ok) model_.anomaly_thresholds = std::move(thresholds);
  }

  // A step argument: one of the ACTION's parameters or FAILURE-HAND.
  bool CheckArgument(const std::string& step, const SExpr& arg) {
    if (!arg.is_atom()) {
      Error(arg, "expected a symbol, found the list " + core::QuoteForm(arg));
      return false;
    }
    if (arg.atom == kFailureHand || Contains(model_.params, arg.atom)) return true;
    if (!action_ok_) return false;
    std::vector<std::string> allowed = model_.params;
    allowed.emplace_back(kFailureHand);
    Error(arg, "argument " + core::QuoteInput(arg.atom) + " of " + step +
                   " is neither a parameter of " + model_.action + " " + ParamText(model_.params) +
                   " nor FAILURE-HAND" + core::DidYouMean(arg.atom, allowed));
    return false;
  }

  const std::string& file_;
  core::DiagnosticSink* sink_;
  OutcomeModel model_;
  std::vector<SourceLocation> outcome_where_;
  bool action_ok_ = false;
  bool outcomes_ok_ = false;
};

}  // namespace

core::Parsed<OutcomeModels> ParseOutcomeModels(std::string_view text, const std::string& file) {
  core::Parsed<OutcomeModels> parsed;
  core::DiagnosticSink sink(&parsed.diagnostics, file);
  OutcomeModels models;
  std::map<std::string, SourceLocation> names;
  std::string storage;
  std::vector<SExpr> forms;
  if (core::CheckTextSize(text, core::kMaxKnowledgeFileBytes, file, &sink)) {
    forms = core::ReadSExprs(core::PrepareText(text, &storage), file, &sink);
  }
  for (const SExpr& form : forms) {
    if (sink.full()) break;
    ModelReader reader(file, &sink);
    bool named = false;
    std::optional<OutcomeModel> model = reader.Read(form, &named);
    if (!named) continue;
    const auto [first, inserted] = names.try_emplace(reader.model().name, reader.model().where);
    if (!inserted) {
      sink.Error(reader.model().where, "outcome model " + core::QuoteInput(reader.model().name) +
                                           " is defined twice; first defined at " +
                                           AtLine(first->second));
    } else if (model) {
      models.models.push_back(std::move(*model));
    }
  }
  sink.Finish();
  if (!core::HasErrors(parsed.diagnostics)) parsed.value = std::move(models);
  return parsed;
}

}  // namespace mend::recovery
