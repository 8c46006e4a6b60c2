#include "core/kb/sexpr.h"

#include <cctype>

namespace mend::core {
namespace {

// A cursor over the text that knows its line and column.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : text_(text) {}

  bool done() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  int line() const { return line_; }
  int column() const { return column_; }

  void Advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  // Skips blanks and `;` comments.
  void SkipTrivia() {
    while (!done()) {
      if (peek() == ';') {
        while (!done() && peek() != '\n') Advance();
      } else if (std::isspace(static_cast<unsigned char>(peek())) != 0) {
        Advance();
      } else {
        return;
      }
    }
  }

  std::string ReadAtom() {
    std::string atom;
    while (!done() && peek() != '(' && peek() != ')' && peek() != ';' &&
           std::isspace(static_cast<unsigned char>(peek())) == 0) {
      atom += peek();
      Advance();
    }
    return atom;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

SourceLocation LocationOf(const SExpr& expr, const std::string& file) {
  return SourceLocation{file, expr.line, expr.column};
}

std::vector<SExpr> ReadSExprs(std::string_view text, const std::string& file,
                              std::vector<Diagnostic>* diagnostics) {
  std::vector<SExpr> forms;
  std::vector<SExpr> open;  // the lists being read, outermost first
  Cursor cursor(text);
  auto close_all_open = [&]() {
    diagnostics->push_back(MakeError(LocationOf(open.front(), file),
                                     "unbalanced parentheses: this '(' is never closed"));
    while (open.size() > 1) {
      SExpr inner = std::move(open.back());
      open.pop_back();
      open.back().items.push_back(std::move(inner));
    }
    forms.push_back(std::move(open.back()));
    open.clear();
  };
  for (cursor.SkipTrivia(); !cursor.done(); cursor.SkipTrivia()) {
    const int line = cursor.line();
    const int column = cursor.column();
    const char c = cursor.peek();
    if (c == '(') {
      if (!open.empty() && column == 1) close_all_open();
      cursor.Advance();
      SExpr list;
      list.kind = SExpr::Kind::kList;
      list.line = line;
      list.column = column;
      open.push_back(std::move(list));
    } else if (c == ')') {
      cursor.Advance();
      if (open.empty()) {
        diagnostics->push_back(MakeError(SourceLocation{file, line, column},
                                         "unbalanced parentheses: ')' has no matching '('"));
        continue;
      }
      SExpr done = std::move(open.back());
      open.pop_back();
      if (open.empty()) {
        forms.push_back(std::move(done));
      } else {
        open.back().items.push_back(std::move(done));
      }
    } else {
      SExpr atom;
      atom.atom = cursor.ReadAtom();
      atom.line = line;
      atom.column = column;
      if (open.empty()) {
        diagnostics->push_back(MakeError(SourceLocation{file, line, column},
                                         "'" + atom.atom + "' stands outside any '(...)' form"));
      } else {
        open.back().items.push_back(std::move(atom));
      }
    }
  }
  if (!open.empty()) close_all_open();
  return forms;
}

std::string ToString(const SExpr& expr) {
  if (expr.is_atom()) return expr.atom;
  std::string text = "(";
  for (std::size_t i = 0; i < expr.items.size(); ++i) {
    if (i > 0) text += " ";
    text += ToString(expr.items[i]);
  }
  return text + ")";
}

}  // namespace mend::core
