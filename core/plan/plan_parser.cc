#include "core/plan/plan_parser.h"

#include <algorithm>
#include <set>

#include "core/kb/symbol.h"
#include "core/plan/plan_lexer.h"
#include "core/suggest.h"
#include "core/text_file.h"

namespace mend::core {
namespace {

std::string AtLine(const SourceLocation& at) {
  return "line " + std::to_string(at.line) + ":" + std::to_string(at.column);
}

class PlanParser {
 public:
  PlanParser(std::vector<PlanToken> tokens, const std::string& file, DiagnosticSink* sink)
      : tokens_(std::move(tokens)), file_(file), sink_(sink) {}

  PlanLibrary ParseFile() {
    PlanLibrary library;
    while (Peek().kind != PlanTokenKind::kEnd && !sink_->full()) {
      const std::size_t errors_before = sink_->errors();
      PlanDefinition plan;
      if (ParsePlan(&plan)) {
        if (const PlanDefinition* first = library.Find(plan.name)) {
          Error(plan.location, "plan " + QuoteInput(plan.name) +
                                   " is defined twice; first defined at " +
                                   AtLine(first->location));
        } else if (sink_->errors() == errors_before) {
          library.Add(std::move(plan));
        }
      } else {
        SkipToNextPlan();
      }
    }
    return library;
  }

 private:
  const PlanToken& Peek(std::size_t ahead = 0) const {
    return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)];
  }
  const PlanToken& Take() {
    const PlanToken& token = tokens_[pos_];
    if (pos_ + 1 < tokens_.size()) ++pos_;
    return token;
  }
  SourceLocation At(const PlanToken& token) const {
    return SourceLocation{file_, token.line, token.column};
  }
  bool Error(const SourceLocation& at, std::string message) {
    sink_->Error(at, std::move(message));
    return false;
  }
  std::string Found(const PlanToken& token) const {
    return token.kind == PlanTokenKind::kIdentifier ? QuoteInput(token.text)
                                                    : PlanTokenKindName(token.kind);
  }
  bool IsKeyword(const PlanToken& token, std::string_view word) const {
    return token.kind == PlanTokenKind::kIdentifier && token.text == word;
  }
  bool Expect(PlanTokenKind kind, std::string_view context) {
    if (Peek().kind == kind) {
      Take();
      return true;
    }
    return Error(At(Peek()), "expected " + PlanTokenKindName(kind) + " " + std::string(context) +
                                 ", found " + Found(Peek()));
  }
  // A plan header `NAME =` starts here.
  bool AtPlanHeader() const {
    return Peek().kind == PlanTokenKind::kIdentifier && Peek(1).kind == PlanTokenKind::kEquals;
  }
  void SkipToNextPlan() {
    while (Peek().kind != PlanTokenKind::kEnd) {
      if (IsKeyword(Take(), "END")) return;
      if (AtPlanHeader()) return;
    }
  }

  bool ReadSymbol(SymbolKind wanted, std::string_view what, std::string* out) {
    const PlanToken& token = Peek();
    if (token.kind != PlanTokenKind::kIdentifier) {
      return Error(At(token), "expected " + std::string(what) + ", found " + Found(token));
    }
    const SymbolKind kind = ClassifySymbol(token.text);
    if (kind == SymbolKind::kMixedCase) {
      return Error(At(Take()), "name " + QuoteInput(token.text) +
                                   " mixes upper and lower case: parameters are lower case, "
                                   "constants upper case");
    }
    if (wanted == SymbolKind::kName && kind != SymbolKind::kName) {
      return Error(At(Take()),
                   std::string(what) + " must be upper case, not " + QuoteInput(token.text));
    }
    if (wanted == SymbolKind::kParameter && kind != SymbolKind::kParameter) {
      return Error(At(Take()), "parameter " + QuoteInput(token.text) + " must be lower case");
    }
    *out = Take().text;
    return true;
  }

  bool ParseParams(PlanDefinition* plan) {
    if (Peek().kind != PlanTokenKind::kLParen) return true;  // "OPENING = BEGIN ... END"
    Take();
    std::set<std::string> seen;  // not a scan per parameter: a list may be long
    while (Peek().kind != PlanTokenKind::kRParen) {
      const PlanToken& token = Peek();
      std::string param;
      if (!ReadSymbol(SymbolKind::kParameter, "a parameter", &param)) return false;
      if (!seen.insert(param).second) {
        return Error(At(token), "parameter " + QuoteInput(param) + " is declared twice");
      }
      plan->params.push_back(param);
      if (Peek().kind != PlanTokenKind::kComma) break;
      Take();
    }
    return Expect(PlanTokenKind::kRParen, "after the parameters");
  }

  bool ParseStep(const PlanDefinition& plan, Step* step) {
    const PlanToken& name = Peek();
    step->location = At(name);
    if (!ReadSymbol(SymbolKind::kName, "a step (an action or plan name)", &step->name))
      return false;
    if (Peek().kind != PlanTokenKind::kLParen) return true;
    const PlanToken open = Take();
    while (Peek().kind == PlanTokenKind::kIdentifier) {
      const PlanToken& arg = Peek();
      const SymbolKind kind = ClassifySymbol(arg.text);
      if (kind == SymbolKind::kParameter &&
          std::find(plan.params.begin(), plan.params.end(), arg.text) == plan.params.end()) {
        Error(At(arg), "parameter " + QuoteInput(arg.text) + " is not declared by plan " +
                           plan.name + DidYouMean(arg.text, plan.params));
      } else if (kind != SymbolKind::kParameter && kind != SymbolKind::kName) {
        Error(At(arg),
              "argument " + QuoteInput(arg.text) + " is neither a parameter nor a constant");
      }
      step->args.push_back(Take().text);
      if (Peek().kind != PlanTokenKind::kComma) break;
      Take();
    }
    if (Peek().kind != PlanTokenKind::kRParen) {
      return Error(At(Peek()), "unbalanced parentheses: expected ')' to close the '(' at " +
                                   AtLine(At(open)) + ", found " + Found(Peek()));
    }
    Take();
    return true;
  }

  bool ParseBody(PlanDefinition* plan, const PlanToken& begin) {
    auto unterminated = [&]() { return Peek().kind == PlanTokenKind::kEnd || AtPlanHeader(); };
    while (!IsKeyword(Peek(), "END")) {
      if (unterminated()) {
        return Error(At(begin), "plan " + QuoteInput(plan->name) + ": BEGIN has no matching END");
      }
      Step step;
      if (!ParseStep(*plan, &step)) return false;
      plan->steps.push_back(std::move(step));
      if (Peek().kind == PlanTokenKind::kSemicolon) {
        Take();
      } else if (unterminated()) {
        return Error(At(begin), "plan " + QuoteInput(plan->name) + ": BEGIN has no matching END");
      } else if (!IsKeyword(Peek(), "END")) {
        return Error(At(Peek()), "expected ';' or END after step " + plan->steps.back().name +
                                     ", found " + Found(Peek()));
      }
    }
    Take();  // END
    if (plan->steps.empty()) {
      return Error(At(begin), "plan " + QuoteInput(plan->name) + " has no steps");
    }
    return true;
  }

  bool ParsePlan(PlanDefinition* plan) {
    const PlanToken& name = Peek();
    plan->location = At(name);
    if (!ReadSymbol(SymbolKind::kName, "a plan name", &plan->name)) return false;
    if (!Expect(PlanTokenKind::kEquals, "after the plan name " + plan->name)) return false;
    if (!ParseParams(plan)) return false;
    const PlanToken begin = Peek();
    if (!IsKeyword(begin, "BEGIN")) {
      return Error(At(begin),
                   "expected BEGIN in plan " + plan->name + ", found " + Found(begin) +
                       (begin.kind == PlanTokenKind::kIdentifier ? DidYouMean(begin.text, {"BEGIN"})
                                                                 : std::string()));
    }
    Take();
    return ParseBody(plan, begin);
  }

  std::vector<PlanToken> tokens_;
  std::size_t pos_ = 0;
  const std::string& file_;
  DiagnosticSink* sink_;
};

}  // namespace

PlanLibrary ParsePlansPartially(std::string_view text, const std::string& file,
                                std::vector<Diagnostic>* diagnostics) {
  DiagnosticSink sink(diagnostics, file);
  PlanLibrary library;
  std::string storage;
  if (CheckTextSize(text, kMaxKnowledgeFileBytes, file, &sink)) {
    std::vector<PlanToken> tokens = LexPlan(PrepareText(text, &storage), file, &sink);
    PlanParser parser(std::move(tokens), file, &sink);
    library = parser.ParseFile();
  }
  sink.Finish();
  return library;
}

Parsed<PlanLibrary> ParsePlans(std::string_view text, const std::string& file) {
  Parsed<PlanLibrary> parsed;
  PlanLibrary library = ParsePlansPartially(text, file, &parsed.diagnostics);
  if (!HasErrors(parsed.diagnostics)) parsed.value = std::move(library);
  return parsed;
}

}  // namespace mend::core
