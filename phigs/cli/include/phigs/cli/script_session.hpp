#pragma once
/// \file A PHIGS session driven by structure programs, as every subcommand uses it: the
/// session, the "trace" workstation type, the interpreter, and the source texts it ran.
#include <phigs/cli/cli.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/trace.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phigs::cli {

/// Output formats of `phigs trace`.
enum class TraceFormat { Table, Json, Csv };

/// Parses "table" | "json" | "csv"; throws CommandError(exitUsage) otherwise.
TraceFormat parseTraceFormat(const std::string& name);
/// The format a golden file is written in, from its extension (.json, .csv, else table).
TraceFormat formatOfFile(const std::string& path);

class ScriptSession {
 public:
  /// A fresh session with the "trace" workstation type registered. Other hosts register
  /// their own types on phigs() before running files.
  ScriptSession(Streams& io, script::ScriptOptions options, script::ScriptHooks hooks = {});

  /// The PHIGS session (register workstation types here before running files).
  Phigs& phigs() noexcept { return phigs_; }
  /// The interpreter (matrices defined so far, error counts).
  script::Interpreter& interpreter() noexcept { return interpreter_; }

  /// Reads `path` ("-" = standard input), parses and runs it. Throws ScriptError or
  /// CommandError (unreadable or oversized input).
  void runFile(const std::string& path);
  /// Parses and runs `text` under the name `name`.
  void runText(const std::string& name, std::string text);

  /// The network at `time` (--time): applies the animation the programs built (a warning if
  /// they built none); CommandError (exit 3) if a target has gone.
  void applyAnimation(double time);

  /// The trace of everything posted on workstation `ws`; CommandError if it is not open.
  std::vector<TraceRow> trace(WorkstationId ws, std::size_t rowLimit = defaultTraceRowLimit) const;

 private:
  Streams& io_;
  Phigs phigs_;
  script::Interpreter interpreter_;
  std::vector<std::unique_ptr<script::SourceFile>> sources_;  ///< programs' locations point here
};

/// Reads a whole file or standard input ("-"), refusing more than script::maxSourceBytes.
std::string readSource(const std::string& path, std::istream& standardInput);

/// Writes `rows` in `format`.
/// Writes `rows` in `format`; JSON rows carry `time` when it is given (--time).
void writeTrace(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode, TraceFormat format,
                std::optional<double> time = std::nullopt);

}  // namespace phigs::cli
