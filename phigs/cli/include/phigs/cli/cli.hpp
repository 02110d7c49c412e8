#pragma once
/// \file The `phigs` command line as a library: subcommands register themselves with a
/// CommandRegistry, and `runCli` parses arguments, runs the chosen command and turns every
/// failure into a documented exit code (the one place exceptions are caught).
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace phigs::cli {

/// Exit codes of `phigs` (documented in docs/script.md).
enum ExitCode : int {
  exitSuccess = 0,        ///< done (PHIGS errors without --strict are reported but not fatal)
  exitCheckMismatch = 1,  ///< `phigs check`: the trace differs from the golden file
  exitUsage = 2,          ///< bad command line
  exitScriptError = 3,    ///< syntax or semantic error in a structure program
  exitPhigsError = 4,     ///< a PHIGS error with --strict
  exitIoError = 5,        ///< a file could not be read or written
};

/// The streams a command reads and writes (std::cin/cout/cerr in main, strings in tests).
struct Streams {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
};

/// A failure outside a program (unreadable file, nothing posted): message and exit code.
class CommandError : public std::runtime_error {
 public:
  CommandError(int exitCode, const std::string& message) : std::runtime_error(message), exitCode_(exitCode) {}
  /// The exit code `phigs` returns for this failure.
  int exitCode() const noexcept { return exitCode_; }

 private:
  int exitCode_;
};

/// Where subcommands are added. A command's action runs only if it was selected.
class CommandRegistry {
 public:
  CommandRegistry(CLI::App& app, Streams& io) : app_(app), io_(io) {}
  /// Adds subcommand `name`; `action` returns the exit code. Returns the subcommand so the
  /// caller can add its options.
  CLI::App& add(const std::string& name, const std::string& description, std::function<int()> action);
  /// The streams commands must use (never std::cout directly: tests capture these).
  Streams& io() noexcept { return io_; }

 private:
  friend int runCommand(const std::vector<std::string>&, Streams);  // runCli's body (cli.cpp)
  CLI::App& app_;
  Streams& io_;
  std::function<int()> selected_;  ///< the action of the subcommand the user chose
};

/// Registers every subcommand compiled in (generated from phigs_cli_command() in CMake).
void registerCommands(CommandRegistry& registry);

/// Runs `phigs` with `args` (without the program name). Never throws. Standard output is flushed
/// and checked last: if it could not be written the exit code is exitIoError.
int runCli(const std::vector<std::string>& args, Streams io);

/// The version `phigs --version` prints.
std::string version();

}  // namespace phigs::cli
