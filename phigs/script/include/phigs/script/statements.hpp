#pragma once
/// \file The statement and matrix-function tables: every PHIGS function a structure program
/// can call, with its parameter list (for diagnostics and docs) and its implementation.
#include <phigs/script/interpreter.hpp>

#include <map>
#include <string>
#include <vector>

namespace phigs::script {

/// A statement: `SET LOCAL TRANSFORMATION 3 (matrix, compose type)`.
struct StatementInfo {
  using Handler = void (*)(Interpreter&, const std::vector<Expr>& args);
  std::size_t minArgs = 0, maxArgs = 0;  ///< maxArgs = SIZE_MAX for "any number"
  std::string parameters;                ///< "matrix, compose type" (shown in messages)
  Handler run = nullptr;
};

/// A matrix function usable in matrix expressions: `ROTATE Z (angle)`.
struct MatrixFunctionInfo {
  using Handler = MatrixValue (*)(const Interpreter&, const std::vector<Expr>& args);
  std::size_t argumentCount = 0;
  std::string parameters;
  Handler evaluate = nullptr;
};

/// Every statement, by upper-case name ("SET LOCAL TRANSFORMATION 3").
const std::map<std::string, StatementInfo>& statementTable();
/// Every matrix function, by upper-case name ("TRANSLATE 3", "ROTATE X").
const std::map<std::string, MatrixFunctionInfo>& matrixFunctionTable();

}  // namespace phigs::script
