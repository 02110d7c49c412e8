// `phigs run FILE...`: execute structure programs in one session.
#include "command_options.hpp"

#include <phigs/cli/script_session.hpp>

#include <CLI/CLI.hpp>

#include <memory>

namespace phigs::cli {

void registerRunCommand(CommandRegistry& registry) {
  struct Options {
    std::vector<std::string> files;
    bool strict = false;
    bool symbolic = false;
    bool noFiles = false;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add("run", "Execute structure programs in one PHIGS session ('-' reads standard input)", [o, &io] {
    script::ScriptOptions options;
    options.strict = o->strict;
    options.symbolic = o->symbolic;
    options.allowArchiveFiles = !o->noFiles;
    ScriptSession session(io, options);
    for (const std::string& file : o->files) session.runFile(file);
    return static_cast<int>(exitSuccess);
  });
  sub.add_option("files", o->files, "Structure programs (*.phs), run in order; '-' is standard input")->required();
  sub.add_flag("--strict", o->strict, "Stop at the first PHIGS error (exit code 4)");
  sub.add_flag("--symbolic", o->symbolic, "Allow undefined matrix names (symbols, identity value)");
  addNoFilesFlag(sub, o->noFiles);
}

} // namespace phigs::cli
