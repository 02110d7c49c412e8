#pragma once
/// \file The structure program parser: text → Program, or a located ScriptError.
#include <phigs/script/ast.hpp>

namespace phigs::script {

/// Deepest nesting of parentheses, brackets and FOR loops accepted (deeper input is an error,
/// never a stack overflow).
inline constexpr int maxNesting = 200;

/// Parses a whole program. Throws ScriptError at the first syntax error. The program's
/// locations point into `source`, which must outlive it.
Program parse(const SourceFile& source);

}  // namespace phigs::script
