#include "core/plan/plan_lexer.h"

#include <cctype>

#include "core/kb/symbol.h"

namespace mend::core {

std::string PlanTokenKindName(PlanTokenKind kind) {
  switch (kind) {
    case PlanTokenKind::kIdentifier:
      return "a name";
    case PlanTokenKind::kEquals:
      return "'='";
    case PlanTokenKind::kLParen:
      return "'('";
    case PlanTokenKind::kRParen:
      return "')'";
    case PlanTokenKind::kComma:
      return "','";
    case PlanTokenKind::kSemicolon:
      return "';'";
    case PlanTokenKind::kEnd:
      return "end of file";
  }
  return "a token";
}

std::vector<PlanToken> LexPlan(std::string_view text, const std::string& file,
                               DiagnosticSink* sink) {
  std::vector<PlanToken> tokens;
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  auto advance = [&]() {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    ++i;
  };
  while (i < text.size() && !sink->full()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      advance();
      continue;
    }
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') advance();
      continue;
    }
    PlanToken token{PlanTokenKind::kIdentifier, std::string(1, c), line, column};
    switch (c) {
      case '=':
        token.kind = PlanTokenKind::kEquals;
        break;
      case '(':
        token.kind = PlanTokenKind::kLParen;
        break;
      case ')':
        token.kind = PlanTokenKind::kRParen;
        break;
      case ',':
        token.kind = PlanTokenKind::kComma;
        break;
      case ';':
        token.kind = PlanTokenKind::kSemicolon;
        break;
      default:
        if (!IsIdentifierChar(c) || c == '-') {
          sink->Error(SourceLocation{file, line, column},
                      "unexpected character " + QuoteInput(std::string_view(&text[i], 1)));
          advance();
          continue;
        }
        token.text.clear();
        while (i < text.size() && IsIdentifierChar(text[i])) {
          token.text += text[i];
          advance();
        }
        tokens.push_back(std::move(token));
        continue;
    }
    advance();
    tokens.push_back(std::move(token));
  }
  tokens.push_back(PlanToken{PlanTokenKind::kEnd, "", line, column});
  return tokens;
}

}  // namespace mend::core
