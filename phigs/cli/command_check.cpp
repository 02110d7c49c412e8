// `phigs check FILE --expect-trace GOLDEN`: traversal-trace assertions.
#include "trace_options.hpp"

#include <phigs/cli/text_diff.hpp>
#include <phigs/script/archive.hpp>

#include <filesystem>
#include <fstream>
#include <memory>

namespace phigs::cli {

void registerCheckCommand(CommandRegistry& registry) {
  struct Options : TraceOptions {
    std::string golden;
    bool update = false;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add("check", "Compare a program's trace with a golden file (exit 1 and a diff if they differ)", [o, &io] {
    const TraceFormat format = o->format.empty() ? formatOfFile(o->golden) : parseTraceFormat(o->format);
    const std::string actual = o->traceText(io, format);
    if (o->update) {
      const std::string temporary = o->golden + ".tmp";
      {
        std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
        file << actual;
        if (!file.flush()) throw CommandError(exitIoError, "cannot write '" + temporary + "'");
      }
      std::error_code error;
      std::filesystem::rename(temporary, o->golden, error);
      if (error) throw CommandError(exitIoError, "cannot replace '" + o->golden + "': " + error.message());
      io.out << "updated " << o->golden << '\n';
      return static_cast<int>(exitSuccess);
    }
    std::ifstream file(o->golden, std::ios::binary);
    if (!file) throw CommandError(exitIoError, "cannot read golden trace '" + o->golden + "'");
    const std::string expected((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (expected == actual) return static_cast<int>(exitSuccess);
    io.out << "trace of " << o->file << " differs from " << o->golden << " (- expected, + actual):\n"
           << unifiedDiff(expected, actual);
    return static_cast<int>(exitCheckMismatch);
  });
  o->addTo(sub);
  sub.add_option("--expect-trace", o->golden, "Golden trace file (.trace/.txt table, .json, .csv)")->required();
  sub.add_flag("--update", o->update, "Write the actual trace to the golden file instead of comparing (regenerate)");
}

} // namespace phigs::cli
