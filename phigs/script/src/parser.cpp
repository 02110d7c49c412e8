#include <phigs/script/parser.hpp>

#include "case_folding.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <deque>
#include <string_view>

namespace phigs::script {

namespace {

// ---------------------------------------------------------------------------------- lexer

enum class Tok {
  Word,
  Number,
  String,
  LParen,
  RParen,
  LBracket,
  RBracket,
  Comma,
  Semicolon,
  Star,
  Slash,
  Plus,
  Minus,
  Equals,
  Newline,
  End
};

struct Token {
  Tok kind = Tok::End;
  SourceLocation where;
  std::string text;  ///< Word: as written; String: decoded
  double number = 0;
  bool integral = false;  ///< Number written without '.' or exponent
};

/// A token as a message quotes it: a word or number of any length is cut (a 10 MB token must
/// not make a 10 MB message; the quoted source line is cut around the caret the same way).
std::string describe(const Token& t) {
  constexpr std::size_t shown = 40;
  const std::string text = t.text.size() > shown ? t.text.substr(0, shown) + "..." : t.text;
  switch (t.kind) {
    case Tok::Word:
      return "'" + text + "'";
    case Tok::Number:
      return "number '" + text + "'";
    case Tok::String:
      return "a string";
    case Tok::Newline:
      return "end of line";
    case Tok::End:
      return "end of file";
    default:
      return "'" + text + "'";
  }
}

using detail::upper;

class Lexer {
 public:
  explicit Lexer(const SourceFile& file) : file_(&file), text_(file.text) {
    // A UTF-8 byte-order mark (editors on Windows write one) is not part of the program.
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
  }

  /// The next token (End forever at the end). Tokens are produced on demand so that memory
  /// is bounded by the syntax tree, not by a token array.
  Token next() {
    for (;;) {
      skipBlanksAndComments();
      Token t;
      t.where = here();
      if (pos_ >= text_.size()) {
        t.kind = Tok::End;
        return t;
      }
      const char c = text_[pos_];
      if (c == '\n') {
        advance();
        if (depth_ == 0 && !lastWasNewline_) {
          t.kind = Tok::Newline;
          t.text = "\\n";
          lastWasNewline_ = true;
          return t;
        }
        continue;
      }
      lastWasNewline_ = false;
      if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
          advance();
        t.kind = Tok::Word;
        t.text = text_.substr(start, pos_ - start);
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && pos_ + 1 < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])))) {
        number(t);
      } else if (c == '"') {
        string(t);
      } else {
        static constexpr std::string_view punct = "()[],;*/+-=";
        static constexpr Tok kinds[] = {Tok::LParen, Tok::RParen,    Tok::LBracket, Tok::RBracket,
                                        Tok::Comma,  Tok::Semicolon, Tok::Star,     Tok::Slash,
                                        Tok::Plus,   Tok::Minus,     Tok::Equals};
        const std::size_t k = punct.find(c);
        if (k == std::string_view::npos) throw ScriptError(t.where, "unexpected character " + show(c));
        t.kind = kinds[k];
        t.text = std::string(1, c);
        advance();
        if (t.kind == Tok::LParen || t.kind == Tok::LBracket) {
          if (++depth_ > maxNesting)
            throw ScriptError(t.where, "nesting deeper than " + std::to_string(maxNesting) + " levels");
        } else if ((t.kind == Tok::RParen || t.kind == Tok::RBracket) && depth_ > 0) {
          --depth_;
        }
      }
      return t;
    }
  }

 private:
  static std::string show(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x21 && u < 0x7F) return std::string("'") + c + "'";
    static constexpr char hex[] = "0123456789abcdef";
    return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
  }

  SourceLocation here() const { return SourceLocation{file_, pos_, line_, column_}; }

  void advance() {
    const auto c = static_cast<unsigned char>(text_[pos_++]);
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0) != 0x80) {
      ++column_;  // count UTF-8 characters, not bytes
    }
  }

  void skipBlanksAndComments() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        advance();
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        const SourceLocation start = here();
        const std::size_t close = text_.find("*/", pos_ + 2);
        if (close == std::string::npos) throw ScriptError(start, "unterminated comment: '/*' has no matching '*/'");
        while (pos_ < close + 2) advance();
      } else {
        return;
      }
    }
  }

  void number(Token& t) {
    const std::size_t start = pos_;
    bool integral = true;
    auto digits = [&] {
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) advance();
    };
    digits();
    if (pos_ < text_.size() && text_[pos_] == '.') {
      integral = false;
      advance();
      digits();
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t look = pos_ + 1;
      if (look < text_.size() && (text_[look] == '+' || text_[look] == '-')) ++look;
      if (look < text_.size() && std::isdigit(static_cast<unsigned char>(text_[look]))) {
        integral = false;
        while (pos_ < look) advance();
        digits();
      }
    }
    t.kind = Tok::Number;
    t.text = text_.substr(start, pos_ - start);
    t.integral = integral;
    errno = 0;
    t.number = std::strtod(t.text.c_str(), nullptr);
    if (errno == ERANGE && !std::isfinite(t.number))
      throw ScriptError(t.where, "number " + abbreviated(t.text) + " is out of range");
    if (errno == ERANGE) t.number = 0.0;  // underflow: as close to zero as a double gets
  }

  static std::string abbreviated(const std::string& s) {
    return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'";
  }

  void string(Token& t) {
    advance();  // opening quote
    std::string value;
    for (;;) {
      if (pos_ >= text_.size() || text_[pos_] == '\n')
        throw ScriptError(t.where, "unterminated string: '\"' has no closing '\"' on the same line");
      const char c = text_[pos_];
      if (c == '"') {
        advance();
        break;
      }
      if (c == '\\') {
        const SourceLocation at = here();
        advance();
        if (pos_ >= text_.size()) throw ScriptError(at, "unterminated string escape");
        const char e = text_[pos_];
        advance();
        switch (e) {
          case '\\':
            value += '\\';
            break;
          case '"':
            value += '"';
            break;
          case 'n':
            value += '\n';
            break;
          case 't':
            value += '\t';
            break;
          case 'x': {
            auto hexValue = [](char h) -> int {
              if (h >= '0' && h <= '9') return h - '0';
              h = static_cast<char>(std::tolower(static_cast<unsigned char>(h)));
              return (h >= 'a' && h <= 'f') ? h - 'a' + 10 : -1;
            };
            const int hi = pos_ < text_.size() ? hexValue(text_[pos_]) : -1;
            const int lo = pos_ + 1 < text_.size() ? hexValue(text_[pos_ + 1]) : -1;
            if (hi < 0 || lo < 0) throw ScriptError(at, "'\\x' must be followed by two hexadecimal digits");
            advance();
            advance();
            value += static_cast<char>(hi * 16 + lo);
            break;
          }
          default:
            throw ScriptError(
                at, std::string("unknown string escape '\\") +
                        (std::isprint(static_cast<unsigned char>(e)) ? std::string(1, e) : std::string("?")) + "'");
        }
        continue;
      }
      value += c;
      advance();
    }
    t.kind = Tok::String;
    t.text = std::move(value);
  }

  const SourceFile* file_;
  const std::string& text_;
  int depth_ = 0;  // newlines inside () and [] do not end a statement
  bool lastWasNewline_ = true;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

// --------------------------------------------------------------------------------- parser

class Parser {
 public:
  explicit Parser(const SourceFile& file) : lexer_(file) {}

  Program program() {
    Program p;
    p.statements = block(false, 0);
    return p;
  }

 private:
  const Token& peek(std::size_t ahead = 0) {
    while (ahead >= buffer_.size()) buffer_.push_back(lexer_.next());
    return buffer_[ahead];
  }
  Token next() {
    peek();
    Token t = std::move(buffer_.front());
    buffer_.pop_front();
    return t;
  }
  bool at(Tok k) { return peek().kind == k; }
  bool atWord(std::string_view w, std::size_t ahead = 0) {
    return peek(ahead).kind == Tok::Word && upper(peek(ahead).text) == w;
  }
  Token expect(Tok k, std::string_view what) {
    if (!at(k)) throw ScriptError(peek().where, "expected " + std::string(what) + ", found " + describe(peek()));
    return next();
  }
  void endOfStatement(const std::string& after) {
    if (at(Tok::Newline)) {
      next();
      return;
    }
    if (at(Tok::End)) return;
    throw ScriptError(peek().where, "expected end of line after " + after + ", found " + describe(peek()));
  }

  /// Statements until end of file (top level) or END FOR (loop body).
  std::vector<Statement> block(bool inLoop, int depth) {
    std::vector<Statement> out;
    for (;;) {
      while (at(Tok::Newline)) next();
      if (at(Tok::End)) {
        if (inLoop) throw ScriptError(peek().where, "expected END FOR before end of file");
        return out;
      }
      if (atWord("END") && atWord("FOR", 1)) {
        if (!inLoop) throw ScriptError(peek().where, "END FOR without a matching FOR");
        next();
        next();
        endOfStatement("END FOR");
        return out;
      }
      out.push_back(statement(depth));
    }
  }

  Statement statement(int depth) {
    const Token first = peek();
    if (first.kind != Tok::Word)
      throw ScriptError(first.where, "expected a statement (a PHIGS function name), found " + describe(first));
    Statement s;
    s.where = first.where;
    if (atWord("MATRIX") && peek(1).kind == Tok::Word && peek(2).kind == Tok::Equals) {
      next();
      s.kind = Statement::Kind::MatrixDefinition;
      s.name = next().text;
      next();
      s.args.push_back(expression(0));
      endOfStatement("the matrix expression");
      return s;
    }
    if (atWord("FOR")) {
      next();
      s.kind = Statement::Kind::For;
      s.name = expect(Tok::Word, "a loop variable name after FOR").text;
      expect(Tok::Equals, "'=' after the loop variable");
      s.args.push_back(expression(0));
      if (!atWord("TO")) throw ScriptError(peek().where, "expected TO in FOR loop, found " + describe(peek()));
      next();
      s.args.push_back(expression(0));
      if (atWord("STEP")) {
        next();
        s.args.push_back(expression(0));
      }
      endOfStatement("the FOR loop header");
      if (depth + 1 > maxNesting)
        throw ScriptError(s.where, "FOR loops nested deeper than " + std::to_string(maxNesting) + " levels");
      s.body = block(true, depth + 1);
      return s;
    }
    s.kind = Statement::Kind::Call;
    s.name = functionName();
    if (at(Tok::LParen)) s.args = argumentList(0);
    endOfStatement("'" + s.name + (s.args.empty() ? "'" : "(...)'"));
    return s;
  }

  /// Words and integers up to '(' or the end of the line: "SET LOCAL TRANSFORMATION 3".
  std::string functionName() {
    std::string name = upper(next().text);
    while (at(Tok::Word) || (at(Tok::Number) && peek().integral)) name += " " + upper(next().text);
    return name;
  }

  std::vector<Expr> argumentList(int depth) {
    expect(Tok::LParen, "'('");
    std::vector<Expr> args;
    if (at(Tok::RParen)) {
      next();
      return args;
    }
    for (;;) {
      args.push_back(expression(depth + 1));
      if (at(Tok::Comma)) {
        next();
        continue;
      }
      expect(Tok::RParen, "',' or ')' in the argument list");
      return args;
    }
  }

  /// Computes the height of a node built from items and bounds it (a chain like 1+1+1+...
  /// builds a deep tree without any parentheses).
  static Expr finish(Expr e) {
    for (const Expr& item : e.items) e.height = std::max(e.height, item.height + 1);
    if (e.height > maxNesting)
      throw ScriptError(e.where, "expression nested deeper than " + std::to_string(maxNesting) + " levels");
    return e;
  }

  void guard(int depth) {
    if (depth > maxNesting)
      throw ScriptError(peek().where, "expression nested deeper than " + std::to_string(maxNesting) + " levels");
  }

  Expr expression(int depth) {
    guard(depth);
    Expr left = term(depth);
    while (at(Tok::Plus) || at(Tok::Minus)) left = binary(std::move(left), depth, [this](int d) { return term(d); });
    return left;
  }

  template <class Operand>
  Expr binary(Expr left, int depth, Operand operand) {
    Expr e;
    e.kind = Expr::Kind::Binary;
    e.where = peek().where;
    e.op = next().text[0];
    e.items.push_back(std::move(left));
    e.items.push_back(operand(depth));
    return finish(std::move(e));
  }

  Expr term(int depth) {
    guard(depth);
    Expr left = unary(depth);
    while (at(Tok::Star) || at(Tok::Slash)) left = binary(std::move(left), depth, [this](int d) { return unary(d); });
    return left;
  }

  Expr unary(int depth) {
    guard(depth);
    if (at(Tok::Minus) || at(Tok::Plus)) {
      const Token sign = next();
      return withSign(sign, unary(depth + 1));
    }
    return withUnit(primary(depth));
  }

  /// `+x` is x; `-x` is a Negate node located at the sign.
  Expr withSign(const Token& sign, Expr operand) {
    if (sign.kind == Tok::Plus) return operand;
    Expr e;
    e.kind = Expr::Kind::Negate;
    e.where = sign.where;
    e.items.push_back(std::move(operand));
    return finish(std::move(e));
  }

  /// `30 deg`, `0.5 rad`: a unit word directly after an operand.
  Expr withUnit(Expr operand) {
    if (atWord("RAD") || atWord("DEG")) {
      Expr e;
      e.kind = Expr::Kind::Unit;
      e.where = peek().where;
      e.op = upper(next().text) == "RAD" ? 'r' : 'd';
      e.items.push_back(std::move(operand));
      return finish(std::move(e));
    }
    return operand;
  }

  Expr primary(int depth) {
    guard(depth);
    const Token t = peek();
    Expr e;
    e.where = t.where;
    switch (t.kind) {
      case Tok::Number:
        e.kind = Expr::Kind::Number;
        e.number = next().number;
        return e;
      case Tok::String:
        e.kind = Expr::Kind::String;
        e.text = next().text;
        return e;
      case Tok::Word: {
        // A function call is words/integers followed by '(' : ROTATE Z (30), TRANSLATE 3 (...).
        std::size_t k = 1;
        while (peek(k).kind == Tok::Word || (peek(k).kind == Tok::Number && peek(k).integral)) ++k;
        if (peek(k).kind == Tok::LParen && !isUnit(k)) {
          e.kind = Expr::Kind::Call;
          e.text = functionName();
          e.items = argumentList(depth);
          return finish(std::move(e));
        }
        e.kind = Expr::Kind::Name;
        e.text = next().text;
        return e;
      }
      case Tok::LParen: {
        next();
        e.kind = Expr::Kind::Tuple;
        if (at(Tok::RParen)) {
          next();
          return e;
        }
        Expr first = expression(depth + 1);
        if (at(Tok::RParen)) {
          next();
          return first;
        }  // grouping
        e.items.push_back(std::move(first));
        while (at(Tok::Comma)) {
          next();
          e.items.push_back(expression(depth + 1));
        }
        expect(Tok::RParen, "',' or ')' in the list");
        return finish(std::move(e));
      }
      case Tok::LBracket: {
        next();
        e.kind = Expr::Kind::MatrixLiteral;
        while (!at(Tok::RBracket)) {
          if (at(Tok::Comma) || at(Tok::Semicolon)) {
            next();
            continue;
          }
          if (at(Tok::End)) break;
          e.items.push_back(entry(depth + 1));
        }
        expect(Tok::RBracket, "']' to close the matrix");
        return finish(std::move(e));
      }
      default:
        throw ScriptError(t.where, "expected a value, found " + describe(t));
    }
  }

  /// A matrix entry: a signed primary, so that `[1 -2]` is two entries, not a difference.
  Expr entry(int depth) {
    guard(depth);
    if (at(Tok::Minus) || at(Tok::Plus)) {
      const Token sign = next();
      return withSign(sign, entry(depth + 1));
    }
    if (!(at(Tok::Number) || at(Tok::Word) || at(Tok::LParen)))
      throw ScriptError(peek().where, "expected a matrix entry (a number), found " + describe(peek()));
    return primary(depth);
  }

  /// True if the word sequence starting at the cursor is a single unit word (`rad (`): never.
  bool isUnit(std::size_t k) { return k == 1 && (atWord("RAD") || atWord("DEG")); }

  Lexer lexer_;
  std::deque<Token> buffer_;
};

}  // namespace

Program parse(const SourceFile& source) {
  if (source.text.size() > maxSourceBytes)
    throw ScriptError(SourceLocation{&source, 0, 1, 1},
                      "program is larger than the limit of " + std::to_string(maxSourceBytes >> 20) + " MiB");
  return Parser(source).program();
}

}  // namespace phigs::script
