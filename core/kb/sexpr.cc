#include "core/kb/sexpr.h"

#include <cctype>

#include "core/text_file.h"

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

// Appends `expr` as text to `out` until `out` holds `max_bytes` bytes.
void AppendText(const SExpr& expr, std::size_t max_bytes, std::string* out) {
  if (out->size() >= max_bytes) return;
  if (expr.is_atom()) {
    out->append(expr.atom, 0, max_bytes - out->size());
    return;
  }
  *out += "(";
  for (std::size_t i = 0; i < expr.items.size() && out->size() < max_bytes; ++i) {
    if (i > 0) *out += " ";
    AppendText(expr.items[i], max_bytes, out);
  }
  if (out->size() < max_bytes) *out += ")";
}

}  // namespace

SourceLocation LocationOf(const SExpr& expr, const std::string& file) {
  return SourceLocation{file, expr.line, expr.column};
}

std::vector<SExpr> ReadSExprs(std::string_view text, const std::string& file,
                              DiagnosticSink* sink) {
  std::vector<SExpr> forms;
  std::vector<SExpr> open;  // the lists being read, outermost first
  int skipped_depth = 0;    // > 0 inside a list nested too deep
  bool too_deep = false;    // the form being read nests too deep: it is left out whole, so that
                            // its one error is not followed by others about its shape
  Cursor cursor(text);
  auto finish_form = [&](SExpr form) {
    if (!too_deep) forms.push_back(std::move(form));
    too_deep = false;
  };
  auto close_all_open = [&]() {
    sink->Error(LocationOf(open.front(), file), "unbalanced parentheses: this '(' is never closed");
    while (open.size() > 1) {
      SExpr inner = std::move(open.back());
      open.pop_back();
      open.back().items.push_back(std::move(inner));
    }
    finish_form(std::move(open.back()));
    open.clear();
    skipped_depth = 0;
  };
  for (cursor.SkipTrivia(); !cursor.done() && !sink->full(); cursor.SkipTrivia()) {
    const int line = cursor.line();
    const int column = cursor.column();
    const char c = cursor.peek();
    if (c == '(') {
      if (!open.empty() && column == 1) close_all_open();
      cursor.Advance();
      if (skipped_depth > 0 || open.size() >= static_cast<std::size_t>(kMaxNestingDepth)) {
        if (skipped_depth++ == 0 && !too_deep) {
          sink->Error(SourceLocation{file, line, column}, "lists nest more than " +
                                                              std::to_string(kMaxNestingDepth) +
                                                              " deep here; the form is left out");
        }
        too_deep = true;
        continue;
      }
      SExpr list;
      list.kind = SExpr::Kind::kList;
      list.line = line;
      list.column = column;
      open.push_back(std::move(list));
    } else if (c == ')') {
      cursor.Advance();
      if (skipped_depth > 0) {
        --skipped_depth;
        continue;
      }
      if (open.empty()) {
        sink->Error(SourceLocation{file, line, column},
                    "unbalanced parentheses: ')' has no matching '('");
        continue;
      }
      SExpr done = std::move(open.back());
      open.pop_back();
      if (open.empty()) {
        finish_form(std::move(done));
      } else {
        open.back().items.push_back(std::move(done));
      }
    } else {
      SExpr atom;
      atom.atom = cursor.ReadAtom();
      atom.line = line;
      atom.column = column;
      if (skipped_depth > 0) continue;
      if (open.empty()) {
        sink->Error(SourceLocation{file, line, column},
                    QuoteInput(atom.atom) + " stands outside any '(...)' form");
      } else {
        open.back().items.push_back(std::move(atom));
      }
    }
  }
  if (!open.empty()) close_all_open();
  return forms;
}

std::vector<SExpr> ReadSExprs(std::string_view text, const std::string& file,
                              std::vector<Diagnostic>* diagnostics) {
  DiagnosticSink sink(diagnostics, file);
  std::string storage;
  std::vector<SExpr> forms = ReadSExprs(PrepareText(text, &storage), file, &sink);
  sink.Finish();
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

std::string QuoteForm(const SExpr& expr) {
  std::string text;
  AppendText(expr, kMaxQuotedBytes + 1, &text);
  return QuoteInput(text);
}

}  // namespace mend::core
