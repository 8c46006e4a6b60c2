// Tokens of the plan notation of the thesis (2.6, 4.5):
//   PICKUP = (rock) BEGIN LOCATE(rock); OPEN; MOVE-HAND-TO-GRASP(rock); GRASP(rock) END
// with `#` comments to the end of the line (';' separates steps).
#ifndef MEND_CORE_PLAN_PLAN_LEXER_H_
#define MEND_CORE_PLAN_PLAN_LEXER_H_

#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"

namespace mend::core {

enum class PlanTokenKind {
  kIdentifier,  // PICKUP, rock, BEGIN, END (keywords are identifiers; the parser knows them)
  kEquals,      // =
  kLParen,      // (
  kRParen,      // )
  kComma,       // ,
  kSemicolon,   // ;
  kEnd,         // end of input
};

struct PlanToken {
  PlanTokenKind kind = PlanTokenKind::kEnd;
  std::string text;
  int line = 0;
  int column = 0;
};

// A readable name of a token kind for messages: "'('", "identifier", "end of file".
std::string PlanTokenKindName(PlanTokenKind kind);

// Splits `text` (normalised, see core/text_file.h) into tokens, ending with one kEnd token. A
// character that cannot start a token is reported (named `file`) and skipped; lexing ends early
// (with the kEnd token) once `sink` is full.
std::vector<PlanToken> LexPlan(std::string_view text, const std::string& file,
                               DiagnosticSink* sink);

}  // namespace mend::core

#endif  // MEND_CORE_PLAN_PLAN_LEXER_H_
