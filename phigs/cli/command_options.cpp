#include "command_options.hpp"

#include <phigs/number_text.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace phigs::cli {

namespace {

std::string shortest(double v) { return significantText(v, 15); }

}  // namespace

CLI::Validator numberIn(double min, double max, bool whole) {
  const std::string range =
      (whole ? "a whole number from " : "a number from ") + shortest(min) + " to " + shortest(max);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        std::string refusal = "must be " + range + ", not '" + text + "'";
        if (text.empty()) return refusal;
        if (whole && text.find_first_not_of("+-0123456789") != std::string::npos) return refusal;
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        // strtod reads "nan", "inf" and "1e999" (ERANGE) too: all refused here.
        if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v) || v < min || v > max)
          return refusal;
        return {};
      },
      range);
}

void addProgramOptions(CLI::App& sub, ProgramOptions& o, const std::string& symbolicHelp) {
  sub.add_option("files", o.files, "Structure programs (*.phs), run in order; '-' is standard input")->required();
  sub.add_flag("--strict", o.strict, "Stop at the first PHIGS error (exit code 4)");
  sub.add_flag("--symbolic", o.symbolic, symbolicHelp);
  addNoFilesFlag(sub, o.noFiles);
}

script::ScriptOptions scriptOptionsOf(const ProgramOptions& o) {
  script::ScriptOptions options;
  options.strict = o.strict;
  options.symbolic = o.symbolic;
  options.allowArchiveFiles = !o.noFiles;
  return options;
}

void runPrograms(ScriptSession& session, const ProgramOptions& o) {
  for (const std::string& file : o.files) session.runFile(file);
}

void addNoFilesFlag(CLI::App& sub, bool& noFiles) {
  sub.add_flag("--no-files", noFiles,
               "Refuse OPEN ARCHIVE FILE (error 400): the programs read and write no files (for untrusted programs)");
}

}  // namespace phigs::cli
