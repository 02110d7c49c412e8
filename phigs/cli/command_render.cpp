// `phigs render FILE... -o out.png [--size WxH] [--workstation N]`: run structure programs
// with the VTK offscreen workstation as the default type and write what workstation N shows.
// Needs no X server (surfaceless EGL).
#include <phigs/cli/script_session.hpp>
#include <phigs/vtk/workstation.hpp>

#include <CLI/CLI.hpp>

#include <memory>
#include <ostream>

namespace phigs::cli {

/// Parses "WxH" (1..8192 each); throws CommandError(exitUsage) otherwise.
vtk::Options parseSize(const std::string& text) {
  const auto x = text.find('x');
  const auto number = [](const std::string& s) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return 0;
    return std::stoi(s);
  };
  vtk::Options options;
  if (x != std::string::npos) {
    options.width = number(text.substr(0, x));
    options.height = number(text.substr(x + 1));
  }
  if (x == std::string::npos || options.width < 1 || options.height < 1 || options.width > 8192 || options.height > 8192)
    throw CommandError(exitUsage, "--size must be WIDTHxHEIGHT with 1 to 8192 pixels each, not '" + text + "'");
  return options;
}

/// The VTK workstation `id` of the session, or a CommandError saying why there is none.
vtk::VtkWorkstation& vtkWorkstation(Phigs& phigs, int id) {
  Workstation* ws = phigs.workstation(WorkstationId{id});
  const std::string name = "workstation " + std::to_string(id);
  if (!ws)
    throw CommandError(exitScriptError, name + " is not open: the program must open or post to it (--workstation chooses another)");
  auto* device = dynamic_cast<vtk::VtkWorkstation*>(ws);
  if (!device)
    throw CommandError(exitScriptError, name + " is a '" + ws->type() +
                                            "' workstation; open it without a type (or as vtk-offscreen) to draw it");
  return *device;
}

void registerRenderCommand(CommandRegistry& registry) {
  struct Options {
    std::vector<std::string> files;
    std::string output;
    std::string size = "600x600";
    int workstation = 1;
    bool strict = false;
    bool symbolic = false;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add("render", "Run structure programs and write the picture of a workstation as a PNG (no display needed)", [o, &io] {
    const vtk::Options size = parseSize(o->size);
    script::ScriptOptions options;
    options.strict = o->strict;
    options.symbolic = o->symbolic;
    options.defaultWorkstationType = vtk::offscreenType;
    ScriptSession session(io, options);
    vtk::registerWorkstationTypes(session.phigs(), size);
    for (const std::string& file : o->files) session.runFile(file);
    vtk::VtkWorkstation& ws = vtkWorkstation(session.phigs(), o->workstation);
    session.phigs().updateWorkstation(WorkstationId{o->workstation});
    if (const std::string error = ws.writePng(o->output); !error.empty()) throw CommandError(exitIoError, error);
    return static_cast<int>(exitSuccess);
  });
  sub.add_option("files", o->files, "Structure programs (*.phs), run in order; '-' is standard input")->required();
  sub.add_option("-o,--output", o->output, "The PNG file to write")->required();
  sub.add_option("--size", o->size, "Picture size in pixels, WIDTHxHEIGHT (default 600x600)");
  sub.add_option("--workstation", o->workstation, "The workstation to draw (default 1)");
  sub.add_flag("--strict", o->strict, "Stop at the first PHIGS error (exit code 4)");
  sub.add_flag("--symbolic", o->symbolic, "Allow undefined matrix names (identity)");
}

} // namespace phigs::cli
