#pragma once
/// \file Option helpers every subcommand shares (private to the cli): the one validator of
/// numeric options and the --no-files flag.
#include <phigs/cli/script_session.hpp>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace phigs::cli {

/// Validates a numeric option: a finite number from `min` to `max`, a whole number written in
/// digits if `whole`. NaN, infinities, negative or out-of-range values are usage errors (exit 2)
/// whose message gives the range. CLI11's own PositiveNumber lets "nan" through.
CLI::Validator numberIn(double min, double max, bool whole = true);

/// --workstation N: workstation identifiers are 0 to 2^31-1 (OPEN WORKSTATION refuses negative ones).
inline CLI::Validator workstationNumber() { return numberIn(0, 2147483647); }

/// Adds --no-files: the programs may not open archive files (OPEN ARCHIVE FILE fails with error
/// 400), for running programs one does not trust.
void addNoFilesFlag(CLI::App& sub, bool& noFiles);

/// What a command that runs structure programs takes: the files (run in order in one session),
/// --strict, --symbolic and --no-files.
struct ProgramOptions {
  std::vector<std::string> files;
  bool strict = false;
  bool symbolic = false;
  bool noFiles = false;
};
/// Adds the files positional and those flags; `symbolicHelp` says what --symbolic allows.
void addProgramOptions(CLI::App& sub, ProgramOptions& o,
                       const std::string& symbolicHelp = "Allow undefined matrix names (identity)");
/// Runs the programs in `session`.
void runPrograms(ScriptSession& session, const ProgramOptions& o);
/// The script options the flags ask for.
script::ScriptOptions scriptOptionsOf(const ProgramOptions& o);

}  // namespace phigs::cli
