// `phigs archive FILE... -o OUT.phs`: ARCHIVE STRUCTURES as a structure program.
#include "command_options.hpp"

#include <phigs/cli/script_session.hpp>
#include <phigs/files/file_lock.hpp>
#include <phigs/script/archive.hpp>

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>

namespace phigs::cli {

void registerArchiveCommand(CommandRegistry& registry) {
  struct Options {
    std::vector<std::string> files;
    std::string output;
    bool noFiles = false;
    std::optional<double> time;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add(
      "archive", "Run programs, then write the structure store as a program that rebuilds it exactly", [o, &io] {
        script::ScriptOptions options;
        options.symbolic = true;                  // archive what the program built, symbols included (as identity)
        options.allowArchiveFiles = !o->noFiles;  // -o is the command line's own output, written anyway
        ScriptSession session(io, options);
        for (const std::string& file : o->files) session.runFile(file);
        if (o->time) session.applyAnimation(*o->time);
        if (o->output == "-") {
          script::writeArchive(io.out, session.phigs());
          return static_cast<int>(exitSuccess);
        }
        // An archive a session has open (OPEN ARCHIVE FILE) is that session's to write.
        std::string lockError;
        const files::FileLock lock = files::FileLock::acquire(o->output, lockError);
        if (!lock.held()) throw CommandError(exitIoError, "cannot write '" + o->output + "': " + lockError);
        const std::string failure = script::writeArchiveFile(o->output, session.phigs());
        if (!failure.empty()) throw CommandError(exitIoError, failure);
        return static_cast<int>(exitSuccess);
      });
  sub.add_option("files", o->files, "Structure programs (*.phs), run in order; '-' is standard input")->required();
  sub.add_option("-o,--output", o->output, "Archive file to write atomically ('-' = standard output)")->required();
  addNoFilesFlag(sub, o->noFiles);
  // The animation itself (sensors, interpolators, routes) is not part of the structure store:
  // the archive holds the network as it stands at that time.
  sub.add_option("--time", o->time,
                 "Archive the network at this animation time in seconds (the program's TIME "
                 "SENSORs, INTERPOLATORs and ROUTEs applied; they are not archived)")
      ->check(numberIn(-1e9, 1e9, false));
}

}  // namespace phigs::cli
