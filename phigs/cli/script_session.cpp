#include <phigs/cli/script_session.hpp>

#include <phigs/files/input_file.hpp>
#include <phigs/script/parser.hpp>
#ifdef PHIGS_CLI_WITH_VTK
#include <phigs/vtk/workstation.hpp>
#endif

#include <filesystem>
#include <istream>
#include <ostream>

namespace phigs::cli {

TraceFormat parseTraceFormat(const std::string& name) {
  if (name == "table") return TraceFormat::Table;
  if (name == "json") return TraceFormat::Json;
  if (name == "csv") return TraceFormat::Csv;
  throw CommandError(exitUsage, "unknown trace format '" + name + "' (expected table, json or csv)");
}

TraceFormat formatOfFile(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".json") return TraceFormat::Json;
  if (extension == ".csv") return TraceFormat::Csv;
  return TraceFormat::Table;
}

ScriptSession::ScriptSession(Streams& io, script::ScriptOptions options, script::ScriptHooks hooks)
    : io_(io), interpreter_(phigs_, std::move(options), std::move(hooks), io.out, io.err) {
  registerTraceWorkstation(phigs_);
#ifdef PHIGS_CLI_WITH_VTK
  // render and view register them again with their picture size.
  vtk::registerWorkstationTypes(phigs_);
#endif
}

namespace {

[[noreturn]] void tooLarge(const std::string& name) {
  const std::string message =
      "program is larger than the limit of " + std::to_string(script::maxSourceBytes >> 20) + " MiB";
  throw script::ScriptError(script::ErrorKind::Syntax, name, 1, 1, message, name + ":1:1: error: " + message + "\n");
}

}  // namespace

std::string readSource(const std::string& path, std::istream& standardInput) {
  const bool stdinput = path == "-";
  files::ReadResult read = stdinput ? files::readStream(standardInput, "<stdin>", script::maxSourceBytes)
                                    : files::readFile(path, script::maxSourceBytes);
  if (read.tooLarge) tooLarge(stdinput ? "<stdin>" : path);
  if (!read) throw CommandError(exitIoError, read.error);
  return std::move(read.text);
}

void ScriptSession::runFile(const std::string& path) {
  runText(path == "-" ? "<stdin>" : path, readSource(path, io_.in));
}

void ScriptSession::runText(const std::string& name, std::string text) {
  sources_.push_back(std::make_unique<script::SourceFile>(script::SourceFile{name, std::move(text)}));
  const script::Program program = script::parse(*sources_.back());
  interpreter_.run(program);
}

void ScriptSession::applyAnimation(double time) {
  const animation::Animation& animation = interpreter_.animation();
  if (animation.empty())
    io_.err << "phigs: warning: the program defines no animation (TIME SENSOR, ... INTERPOLATOR, ROUTE): "
               "--time changes nothing\n";
  try {
    animation.apply(phigs_, time);
  } catch (const animation::AnimationError& e) {
    throw CommandError(exitScriptError, std::string("the animation cannot be applied at --time: ") + e.what());
  }
}

std::vector<TraceRow> ScriptSession::trace(WorkstationId ws, std::size_t rowLimit) const {
  const Workstation* workstation = phigs_.workstation(ws);
  if (!workstation)
    throw CommandError(exitScriptError, "workstation " + std::to_string(toInt(ws)) +
                                            " is not open after the program ran: nothing to trace "
                                            "(POST STRUCTURE (id) opens workstation 1)");
  return traceWorkstation(phigs_.store(), *workstation, rowLimit);
}

void writeTrace(std::ostream& out, const std::vector<TraceRow>& rows, MatrixMode mode, TraceFormat format,
                std::optional<double> time) {
  switch (format) {
    case TraceFormat::Table:
      writeTable(out, rows, mode);
      break;
    case TraceFormat::Json:
      writeJson(out, rows, mode, time);
      break;
    case TraceFormat::Csv:
      writeCsv(out, rows, mode);
      break;
  }
}

}  // namespace phigs::cli
