#pragma once
/// \file Option helpers every subcommand shares (private to the cli): the one validator of
/// numeric options and the --no-files flag.
#include <CLI/CLI.hpp>

#include <string>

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

} // namespace phigs::cli
