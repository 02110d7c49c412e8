#pragma once
/// \file Source text of a structure program, locations in it, and the one exception type the
/// script layer throws (toml++-style: every error names a file, line and column).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace phigs::script {

/// A program's text and the name diagnostics call it by ("structures/car.phs", "<stdin>").
struct SourceFile {
  std::string name;
  std::string text;
};

/// A position in a source file: 1-based line, 1-based column counted in UTF-8 characters.
/// Holds a plain pointer (every token and expression has one); the SourceFile must outlive the
/// Program, which is why ScriptError renders its text when it is thrown.
struct SourceLocation {
  const SourceFile* file = nullptr;
  std::size_t offset = 0;  ///< byte offset of the position in `file->text`
  int line = 1;
  int column = 1;
};

/// Largest program text accepted (bigger inputs are rejected before they are read): it bounds
/// the memory the syntax tree can take (measured: about 33 bytes of memory per byte of
/// program, so 64 MiB stays near 2 GiB). A 10^6-element archive fits.
inline constexpr std::size_t maxSourceBytes = std::size_t{64} * 1024 * 1024;

/// What kind of failure a ScriptError reports (it decides the exit code).
enum class ErrorKind {
  Syntax,  ///< the text is not a program, or a statement is used wrongly (exit code 3)
  Phigs,   ///< a PHIGS function raised an ISO error and --strict made it fatal (exit code 4)
};

/// A syntax or semantic error, or a PHIGS error made fatal by --strict. The diagnostic text is
/// rendered when the error is thrown, so it stays valid after the program text is gone.
class ScriptError : public std::runtime_error {
 public:
  /// A syntax/semantic error at `where`: rendered as "file:line:col: error: message" + caret.
  ScriptError(const SourceLocation& where, std::string message);
  /// An error whose diagnostic was already printed or rendered by the caller.
  ScriptError(ErrorKind kind, std::string fileName, int line, int column, std::string message, std::string rendered);
  /// Syntax (exit code 3) or strict PHIGS error (exit code 4).
  ErrorKind kind() const noexcept { return kind_; }
  /// The file the error is in.
  const std::string& fileName() const noexcept { return fileName_; }
  /// 1-based line.
  int line() const noexcept { return line_; }
  /// 1-based column in UTF-8 characters.
  int column() const noexcept { return column_; }
  /// The message without location ("expected ')'").
  const std::string& message() const noexcept { return message_; }
  /// The full diagnostic (location, message, quoted line, caret), newline-terminated.
  const std::string& diagnostic() const noexcept { return rendered_; }

 private:
  ErrorKind kind_ = ErrorKind::Syntax;
  std::string fileName_;
  int line_ = 0, column_ = 0;
  std::string message_;
  std::string rendered_;
};

/// "file:line:col: <severity>: message", then the source line and a caret under the column.
/// Control characters in the quoted line are shown as '?', long lines are cut around the column.
std::string formatDiagnostic(const SourceLocation& where, std::string_view severity, std::string_view message);

/// "file:line:col" for a location.
std::string formatLocation(const SourceLocation& where);

}  // namespace phigs::script
