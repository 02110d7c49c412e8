// `phigs check FILE --expect-trace GOLDEN`: traversal-trace assertions.
#include "trace_options.hpp"

#include <phigs/cli/text_diff.hpp>
#include <phigs/files/input_file.hpp>
#include <phigs/files/output_file.hpp>
#include <phigs/script/source.hpp>

#include <memory>

namespace phigs::cli {

void registerCheckCommand(CommandRegistry& registry) {
  struct Options : TraceOptions {
    std::string golden;
    bool update = false;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add(
      "check", "Compare a program's trace with a golden file (exit 1 and a diff if they differ)", [o, &io] {
        const TraceFormat format = o->format.empty() ? formatOfFile(o->golden) : parseTraceFormat(o->format);
        const std::string actual = o->traceText(io, format);
        // Goldens are bounded like programs, and --update refuses what check could not read back.
        if (o->update) {
          if (const std::string failure = files::writeFile(o->golden, actual, script::maxSourceBytes); !failure.empty())
            throw CommandError(exitIoError, failure);
          io.out << "updated " << o->golden << '\n';
          return static_cast<int>(exitSuccess);
        }
        const files::ReadResult golden = files::readFile(o->golden, script::maxSourceBytes);
        if (!golden) throw CommandError(exitIoError, golden.error);
        const std::string& expected = golden.text;
        if (expected == actual) return static_cast<int>(exitSuccess);
        io.out << "trace of " << o->file << " differs from " << o->golden << " (- expected, + actual):\n"
               << unifiedDiff(expected, actual);
        return static_cast<int>(exitCheckMismatch);
      });
  o->addTo(sub);
  sub.add_option("--expect-trace", o->golden, "Golden trace file (.trace/.txt table, .json, .csv)")->required();
  sub.add_flag("--update", o->update, "Write the actual trace to the golden file instead of comparing (regenerate)");
}

}  // namespace phigs::cli
