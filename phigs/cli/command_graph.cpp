// `phigs graph FILE... -o net.dot|.svg|.png`: run structure programs, then write the structure
// network as a diagram (the textbook's figure 19.3): structures, EXECUTE references, postings.
#include "command_options.hpp"

#include <phigs/cli/script_session.hpp>
#include <phigs/export/network_graph.hpp>

#include <CLI/CLI.hpp>

#include <memory>

namespace phigs::cli {

void registerGraphCommand(CommandRegistry& registry) {
  struct Options : ProgramOptions {
    std::string output;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add(
      "graph",
      "Run structure programs and draw the structure network (structures, EXECUTE references, postings) "
      "as a Graphviz diagram: .dot, .svg or .png",
      [o, &io] {
        const std::string format = exporting::graphFormatOf(o->output);
        if (format.empty())
          throw CommandError(exitUsage,
                             "-o must end in .dot, .svg or .png (the diagram's format), not '" + o->output + "'");
        if (format != "dot" && !exporting::canDrawGraphs())
          throw CommandError(exitUsage,
                             "this phigs was built without Graphviz (libgraphviz-dev): write .dot and draw it "
                             "with `dot -T" +
                                 format + "`");
        ScriptSession session(io, scriptOptionsOf(*o));
        runPrograms(session, *o);
        if (const std::string error = exporting::writeGraph(exporting::networkDot(session.phigs()), format, o->output);
            !error.empty())
          throw CommandError(exitIoError, error);
        return static_cast<int>(exitSuccess);
      });
  addProgramOptions(sub, *o);
  sub.add_option("-o,--output", o->output, "The diagram: .dot (Graphviz text), .svg or .png (laid out by Graphviz)")
      ->required();
}

}  // namespace phigs::cli
