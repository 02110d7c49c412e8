#pragma once
// Options shared by `phigs trace` and `phigs check` (private to the cli).
#include "command_options.hpp"

#include <phigs/cli/script_session.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <ostream>
#include <sstream>

namespace phigs::cli {

struct TraceOptions {
  std::string file;
  bool symbolic = false;
  bool strict = false;
  std::string format;  ///< empty: table (trace) or the golden file's extension (check)
  int workstation = 1;
  std::size_t maxRows = defaultTraceRowLimit;
  bool noFiles = false;
  std::optional<double> time;  ///< --time: the network at this animation time

  void addTo(CLI::App& sub) {
    sub.add_option("file", file, "Structure program (*.phs); '-' is standard input")->required();
    sub.add_flag("--symbolic", symbolic, "Symbolic matrices (G41*L41); undefined names are symbols");
    sub.add_flag("--strict", strict, "Stop at the first PHIGS error (exit code 4)");
    sub.add_option("--format", format, "table | json | csv")->check(CLI::IsMember({"table", "json", "csv"}));
    sub.add_option("--workstation", workstation, "Workstation whose posted structures are traced")
        ->check(workstationNumber())
        ->capture_default_str();
    // A row takes 0.5-1 KB: 10^7 rows are some 10 GB.
    sub.add_option("--max-rows", maxRows, "Stop the trace after this many rows (the last row then says 'truncated')")
        ->capture_default_str()
        ->check(numberIn(1, 1e7));
    sub.add_option("--time", time,
                   "Show the network at this animation time in seconds (the program's TIME SENSORs, "
                   "INTERPOLATORs and ROUTEs applied)")
        ->check(numberIn(-1e9, 1e9, false));
    addNoFilesFlag(sub, noFiles);
  }

  /// Runs the program and returns its trace in `format`.
  std::string traceText(Streams& io, TraceFormat traceFormat) const {
    script::ScriptOptions options;
    options.symbolic = symbolic;
    options.strict = strict;
    options.allowArchiveFiles = !noFiles;
    // The trace owns standard output; what the program prints (inquiries) goes to stderr.
    Streams programIo{io.in, io.err, io.err};
    ScriptSession session(programIo, options);
    session.runFile(file);
    if (time) session.applyAnimation(*time);
    std::ostringstream text;
    const std::vector<TraceRow> rows = session.trace(WorkstationId{workstation}, maxRows);
    if (isTruncated(rows))
      io.err << "phigs: warning: the trace stopped after " << maxRows
             << " rows (the network has more instances); raise --max-rows to see more\n";
    writeTrace(text, rows, symbolic ? MatrixMode::Symbolic : MatrixMode::Numeric, traceFormat, time);
    return text.str();
  }
};

}  // namespace phigs::cli
