// `phigs trace FILE`: run a program and print the traversal trace of what it posted.
#include "trace_options.hpp"

#include <memory>

namespace phigs::cli {

void registerTraceCommand(CommandRegistry& registry) {
  auto o = std::make_shared<TraceOptions>();
  Streams& io = registry.io();
  CLI::App& sub =
      registry.add("trace", "Run a structure program and print the traversal trace of workstation 1", [o, &io] {
        io.out << o->traceText(io, o->format.empty() ? TraceFormat::Table : parseTraceFormat(o->format));
        return static_cast<int>(exitSuccess);
      });
  o->addTo(sub);
}

}  // namespace phigs::cli
