#pragma once
// One fuzz input through the whole script pipeline: parse, run (symbolic, bounded loops),
// archive, and retrieve the archive. Shared by the libFuzzer target and the corpus test.
// Any crash, sanitizer report or broken invariant (abort) is a finding.
#include <phigs/script/archive.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/trace.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace phigs::fuzz {

/// Runs `text` in a fresh session; returns the archive of the resulting store ("" if the
/// program was rejected).
inline std::string runProgram(const std::string& name, const std::string& text, bool& rejected) {
  const script::SourceFile file{name, text};
  Phigs phigs;
  // A few lines can build 2^50 instances: the trace's row limit is what bounds the run.
  registerTraceWorkstation(phigs, 20'000);
  std::ostringstream out, diagnostics;
  script::ScriptOptions options;
  options.symbolic = true;
  options.maxLoopIterations = 2000;
  options.allowArchiveFiles = false;  // arbitrary text must not write files
  script::Interpreter interpreter(phigs, options, {}, out, diagnostics);
  rejected = false;
  try {
    interpreter.run(script::parse(file));
  } catch (const script::ScriptError& e) {
    rejected = true;
    if (e.diagnostic().empty()) std::abort();  // every error must explain itself
  }
  std::ostringstream archive;
  script::writeArchive(archive, phigs);
  return archive.str();
}

/// The fuzz property: whatever a program built, its archive runs without error and archives
/// to the same text again (ARCHIVE → RETRIEVE is exact).
inline void fuzzOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool rejected = false;
  const std::string archive = runProgram("fuzz.phs", text, rejected);
  bool archiveRejected = false;
  const std::string again = runProgram("archive.phs", archive, archiveRejected);
  if (archiveRejected || again != archive) {
    std::fprintf(stderr, "archive round trip failed\n--- archive ---\n%s\n--- again ---\n%s\n", archive.c_str(),
                 again.c_str());
    std::abort();
  }
}

}  // namespace phigs::fuzz
