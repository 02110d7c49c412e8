#pragma once
/// \file The syntax tree of a structure program: statements named after PHIGS functions, and
/// untyped argument expressions that the interpreter evaluates as the statement requires
/// (number, point, matrix, keyword, ...).
#include <phigs/script/source.hpp>

#include <string>
#include <vector>

namespace phigs::script {

/// An argument expression. Which kinds are acceptable depends on the parameter it is passed to.
struct Expr {
  enum class Kind {
    Number,         ///< 2.5
    Name,           ///< L41, REPLACE, i
    String,         ///< "text" (escapes decoded)
    Tuple,          ///< (a, b, c) and the empty tuple ()
    MatrixLiteral,  ///< [m00 m01 ... m33], row-major (9 or 16 entries)
    Call,           ///< TRANSLATE 3 (1, 2, 0): `text` is the upper-case function name
    Binary,         ///< a + b, a - b, a * b, a / b (`op`)
    Negate,         ///< -a
    Unit,           ///< 30 deg, 0.5 rad (`op` 'd' or 'r'): only where an angle is expected
  };
  Kind kind = Kind::Number;
  SourceLocation where;
  double number = 0;
  std::string text;         ///< Name, String, Call
  char op = 0;              ///< Binary, Unit
  std::vector<Expr> items;  ///< Tuple items, matrix entries, call arguments, operands
  int height = 1;           ///< 1 + the tallest item: bounded so evaluation cannot recurse deeply
};

/// One statement: a PHIGS function call, a MATRIX definition, or a FOR loop.
struct Statement {
  enum class Kind {
    Call,              ///< `name` = upper-case function name, `args`
    MatrixDefinition,  ///< MATRIX name = args[0]
    For,               ///< FOR name = args[0] TO args[1] [STEP args[2]] body END FOR
  };
  Kind kind = Kind::Call;
  SourceLocation where;  ///< where the statement starts
  std::string name;
  std::vector<Expr> args;
  std::vector<Statement> body;
};

/// A parsed program: its statements in order.
struct Program {
  std::vector<Statement> statements;
};

}  // namespace phigs::script
