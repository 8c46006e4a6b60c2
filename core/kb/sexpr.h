// The S-expression layer of knowledge files: atoms and parenthesised lists, `;` comments to the
// end of the line, each element with its line and column.
#ifndef MEND_CORE_KB_SEXPR_H_
#define MEND_CORE_KB_SEXPR_H_

#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"

namespace mend::core {

struct SExpr {
  enum class Kind { kAtom, kList };
  Kind kind = Kind::kAtom;
  std::string atom;          // the text of an atom
  std::vector<SExpr> items;  // the elements of a list
  int line = 0;              // where the atom or the opening '(' stands
  int column = 0;

  // Which of the two kinds this element is.
  bool is_atom() const { return kind == Kind::kAtom; }
  bool is_list() const { return kind == Kind::kList; }
};

// Reads every top-level form of `text` (named `file` in diagnostics; normalised text, see
// core/text_file.h). Unbalanced parentheses are reported and recovered from: a stray ')' is
// skipped, and a '(' in column 1 while a form is still open closes that form (reported at its
// unclosed '('), so one typo does not swallow the rest of the file. Atoms at top level are
// reported too. A list nested more than kMaxNestingDepth deep is reported at its '(' and the
// top-level form that holds it is left out (one error, not one more for each thing the form
// then lacks); reading stops when `sink` is full.
std::vector<SExpr> ReadSExprs(std::string_view text, const std::string& file, DiagnosticSink* sink);

// As above, with a sink of its own over `diagnostics` (sorted when done).
std::vector<SExpr> ReadSExprs(std::string_view text, const std::string& file,
                              std::vector<Diagnostic>* diagnostics);

// The source location of `expr` in `file`.
SourceLocation LocationOf(const SExpr& expr, const std::string& file);

// `expr` written back as text, e.g. "(NEEDED LOCATE (rock) LOCATION (rock))".
std::string ToString(const SExpr& expr);

// `expr` written back for a message: QuoteInput of its text, which is built only as far as
// the quote shows it (a huge form costs no more than a small one).
std::string QuoteForm(const SExpr& expr);

}  // namespace mend::core

#endif  // MEND_CORE_KB_SEXPR_H_
