// `phigs bench FILE`: run a program, then time the traversal of what it posted, so users can
// measure their own networks. Workload T1 delivers every primitive instance's composite to an
// observer; T2 (--points) also transforms every point to world coordinates. See
// docs/performance.md for the standard network and the checksums.
#include "command_options.hpp"

#include <phigs/number_text.hpp>

#include <phigs/cli/script_session.hpp>

#include <phigs/checksum_observer.hpp>
#include <phigs/traversal_size.hpp>
#include <phigs/traverser.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace phigs::cli {

namespace {

using Checksums = TraversalChecksums;

Checksums traverseOnce(const Phigs& phigs, const Workstation& ws, bool points) {
  ChecksumObserver observer(points);
  Traverser(phigs.store()).traversePosted(ws, observer);
  return observer.checksums();
}

/// CPU time of this thread in milliseconds: the traversal is single-threaded, and unlike wall
/// time this does not count the time other processes hold the core.
double threadMilliseconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

/// A checksum with 17 significant digits (reads back as exactly the same double), or a time
/// with 4 (timings are not more precise than that).
std::string number(double v, int digits = 17) { return significantText(v, digits); }

}  // namespace

void registerBenchCommand(CommandRegistry& registry) {
  struct Options {
    std::string file;
    bool points = false;
    int repeat = 10;
    std::string format = "text";
    int workstation = 1;
    double maxElements = 1e9;  ///< about 10 s per traversal at 10 ns per element visit
    bool noFiles = false;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add("bench", "Run a structure program and time the traversal of what it posted", [o, &io] {
    // The report owns standard output; what the program prints goes to stderr.
    Streams programIo{io.in, io.err, io.err};
    script::ScriptOptions options;
    options.allowArchiveFiles = !o->noFiles;
    ScriptSession session(programIo, options);
    session.runFile(o->file);
    const Phigs& phigs = session.phigs();
    const Workstation* ws = phigs.workstation(WorkstationId{o->workstation});
    if (!ws || ws->postedStructures().empty())
      throw CommandError(exitScriptError, "nothing is posted on workstation " + std::to_string(o->workstation) +
                                              " after the program ran: nothing to time "
                                              "(POST STRUCTURE (id) posts on workstation 1)");
    // Sized before it is timed: a network of 50 structures that each execute the next twice
    // is a short program and 2^50 instances, and would otherwise be traversed until killed.
    double visits = 0;
    for (const PostedStructure& p : ws->postedStructures())
      visits += traversalSize(phigs.store(), p.structure).elementVisits;
    if (visits > o->maxElements)
      throw CommandError(exitScriptError, "a traversal of what is posted on workstation " +
                                              std::to_string(o->workstation) + " visits " + number(visits, 4) +
                                              " elements, more than --max-elements " + number(o->maxElements, 4) +
                                              ": nothing is timed");
    std::vector<double> times;
    Checksums timed;
    for (int i = 0; i < o->repeat; ++i) {
      const double start = threadMilliseconds();
      timed = traverseOnce(phigs, *ws, o->points);
      times.push_back(threadMilliseconds() - start);
    }
    std::sort(times.begin(), times.end());
    const std::size_t middle = times.size() / 2;
    const double median = times.size() % 2 ? times[middle] : (times[middle - 1] + times[middle]) / 2;
    // Without --points the timed runs are T1; one more run supplies T2's checksum.
    const Checksums sums = o->points ? timed : traverseOnce(phigs, *ws, true);
    if (o->format == "json") {
      nlohmann::ordered_json report;
      report["instances"] = sums.instances;
      report["median_ms"] = std::stod(number(median, 4));  // 4 digits, as the text says it
      report["checksum_composite"] = sums.composite;       // exact: written to round-trip
      report["checksum_points"] = sums.points;
      report["workload"] = o->points ? "T2" : "T1";
      report["repeat"] = o->repeat;
      io.out << report.dump() << '\n';
    } else {
      io.out << "instances           " << sums.instances << '\n'
             << "median_ms           " << number(median, 4) << "  (" << (o->points ? "T2" : "T1") << ", " << o->repeat
             << " runs)\n"
             << "checksum_composite  " << number(sums.composite) << '\n'
             << "checksum_points     " << number(sums.points) << '\n';
    }
    return static_cast<int>(exitSuccess);
  });
  sub.add_option("file", o->file, "Structure program (*.phs); '-' is standard input")->required();
  sub.add_flag("--points", o->points, "Time T2: also transform every primitive point to world coordinates");
  sub.add_option("--repeat", o->repeat, "Number of timed traversals; the median CPU time is reported")
      ->check(numberIn(1, 1'000'000))
      ->capture_default_str();
  sub.add_option("--format", o->format, "text | json")->check(CLI::IsMember({"text", "json"}))->capture_default_str();
  sub.add_option("--workstation", o->workstation, "Workstation whose posted structures are timed")
      ->check(workstationNumber())
      ->capture_default_str();
  sub.add_option("--max-elements", o->maxElements,
                 "Refuse networks whose traversal visits more elements than this (counted first, "
                 "from the store)")
      ->check(numberIn(1, 1e12, false))  // 10^12 visits: hours per traversal
      ->capture_default_str();
  addNoFilesFlag(sub, o->noFiles);
}

}  // namespace phigs::cli
