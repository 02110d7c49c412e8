#include <phigs/cli/cli.hpp>

#include <phigs/files/output_file.hpp>
#include <phigs/script/source.hpp>

#include <CLI/CLI.hpp>

#include <ostream>

#ifndef PHIGS_VERSION
#define PHIGS_VERSION "unknown"
#endif

namespace phigs::cli {

std::string version() { return PHIGS_VERSION; }

CLI::App& CommandRegistry::add(const std::string& name, const std::string& description, std::function<int()> action) {
  CLI::App* sub = app_.add_subcommand(name, description);
  sub->callback([this, action = std::move(action)] { selected_ = action; });
  return *sub;
}

/// runCli without the final check of standard output.
int runCommand(const std::vector<std::string>& args, Streams io) {
  CLI::App app("phigs — structure programs: run, trace, check and archive PHIGS structure networks", "phigs");
  app.set_version_flag("--version", "phigs " + version());
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 1 check mismatch, 2 usage, 3 program error, 4 PHIGS error "
      "with --strict, 5 file error. See docs/script.md.");
  CommandRegistry registry(app, io);
  registerCommands(registry);
  if (!args.empty() && !args.front().empty() && args.front().front() != '-') {
    // CLI11 would only say "A subcommand is required": name the word and the commands.
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->check_name(args.front());
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      const std::string shown = args.front().size() > 40 ? args.front().substr(0, 40) + "..." : args.front();
      io.err << "phigs: error: unknown command '" << shown << "' (the commands are " << names
             << "; phigs --help describes them)\n";
      return exitUsage;
    }
  }
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e, io.out, io.err);
    return code == 0 ? exitSuccess : exitUsage;
  }
  if (!registry.selected_) return exitUsage;
  try {
    return registry.selected_();
  } catch (const script::ScriptError& e) {
    io.err << e.diagnostic();
    return e.kind() == script::ErrorKind::Phigs ? exitPhigsError : exitScriptError;
  } catch (const CommandError& e) {
    io.err << "phigs: error: " << e.what() << '\n';
    return e.exitCode();
  } catch (const std::bad_alloc&) {
    io.err << "phigs: error: out of memory\n";
    return exitScriptError;
  } catch (const std::exception& e) {
    io.err << "phigs: error: " << e.what() << '\n';
    return exitScriptError;
  }
}

int runCli(const std::vector<std::string>& args, Streams io) {
  const int code = runCommand(args, io);
  // A full disk or a closed file must not pass for success: standard output is the result.
  if (const std::string failure = files::flush(io.out); !failure.empty()) {
    io.err << "phigs: error: cannot write standard output: " << failure << '\n';
    return code == exitSuccess || code == exitCheckMismatch ? static_cast<int>(exitIoError) : code;
  }
  return code;
}

}  // namespace phigs::cli
