// `phigs run FILE...`: execute structure programs in one session.
#include "command_options.hpp"

#include <phigs/cli/script_session.hpp>

#include <CLI/CLI.hpp>

#include <memory>

namespace phigs::cli {

void registerRunCommand(CommandRegistry& registry) {
  auto o = std::make_shared<ProgramOptions>();
  Streams& io = registry.io();
  CLI::App& sub =
      registry.add("run", "Execute structure programs in one PHIGS session ('-' reads standard input)", [o, &io] {
        ScriptSession session(io, scriptOptionsOf(*o));
        runPrograms(session, *o);
        return static_cast<int>(exitSuccess);
      });
  addProgramOptions(sub, *o, "Allow undefined matrix names (symbols, identity value)");
}

}  // namespace phigs::cli
