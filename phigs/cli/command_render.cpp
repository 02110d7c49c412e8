// `phigs render FILE... -o out.png|.svg|.pdf|.eps [--size WxH] [--workstation N]`: run structure
// programs with the VTK offscreen workstation as the default type and write what workstation N
// shows, as pixels or as vectors.
// Needs no X server (surfaceless EGL).
#include "command_options.hpp"
#include "draw_options.hpp"
#include "empty_picture.hpp"

#include <phigs/files/file_name.hpp>
#include <phigs/vtk/vector_output.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <memory>
#include <ostream>

namespace phigs::cli {

script::ScriptOptions DrawOptions::scriptOptions(const std::string& defaultType) const {
  script::ScriptOptions options;
  options.strict = strict;
  options.symbolic = symbolic;
  options.defaultWorkstationType = defaultType;
  options.allowArchiveFiles = !noFiles;
  return options;
}

vtk::Options DrawOptions::deviceOptions() const {
  vtk::Options options = parseSize(size);
  if (!background.empty()) options.background = parseBackground(background);
  return options;
}

void addDrawOptions(CLI::App& sub, DrawOptions& o, const std::string& surface, const std::string& workstationUse,
                    bool withTime) {
  sub.add_option("files", o.files, "Structure programs (*.phs), run in order; '-' is standard input")->required();
  sub.add_option("--size", o.size, surface + " size in pixels, WIDTHxHEIGHT (default 600x600)");
  sub.add_option("--background", o.background,
                 "Background (colour index 0): black (default), white, R,G,B from 0 to 1, or #RRGGBB; "
                 "index 1 becomes black or white, whichever stands out more");
  sub.add_option("--workstation", o.workstation, "The workstation to " + workstationUse + " (default 1)")
      ->check(workstationNumber());
  sub.add_flag("--strict", o.strict, "Stop at the first PHIGS error (exit code 4)");
  sub.add_flag("--symbolic", o.symbolic, "Allow undefined matrix names (identity)");
  addNoFilesFlag(sub, o.noFiles);
  if (!withTime) return;
  sub.add_option("--time", o.time,
                 "The network at this animation time in seconds (the program's TIME SENSORs, "
                 "INTERPOLATORs and ROUTEs applied)")
      ->check(numberIn(-1e9, 1e9, false));
}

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
  if (x == std::string::npos || options.width < 1 || options.height < 1 || options.width > 8192 ||
      options.height > 8192)
    throw CommandError(exitUsage, "--size must be WIDTHxHEIGHT with 1 to 8192 pixels each, not '" + text + "'");
  return options;
}

Colour parseBackground(const std::string& text) {
  const CommandError bad(exitUsage,
                         "--background must be black, white, R,G,B (each from 0 to 1) or #RRGGBB, not '" + text + "'");
  if (text == "black") return Colour{0, 0, 0};
  if (text == "white") return Colour{1, 1, 1};
  double c[3] = {};
  if (text.size() == 7 && text[0] == '#') {
    for (int i = 0; i < 3; ++i) {
      unsigned value = 0;
      const char* first = text.data() + 1 + 2 * i;
      const auto [end, ec] = std::from_chars(first, first + 2, value, 16);
      if (ec != std::errc{} || end != first + 2) throw bad;
      c[i] = value / 255.0;
    }
    return Colour{c[0], c[1], c[2]};
  }
  const char* at = text.data();
  const char* const end = text.data() + text.size();
  for (int i = 0; i < 3; ++i) {
    const auto [next, ec] = std::from_chars(at, end, c[i]);
    if (ec != std::errc{} || !std::isfinite(c[i]) || c[i] < 0 || c[i] > 1) throw bad;
    at = next;
    if (i < 2 && (at == end || *at++ != ',')) throw bad;
  }
  if (at != end) throw bad;
  return Colour{c[0], c[1], c[2]};
}

vtk::VtkWorkstation& vtkWorkstation(Phigs& phigs, int id) {
  Workstation* ws = phigs.workstation(WorkstationId{id});
  const std::string name = "workstation " + std::to_string(id);
  if (!ws)
    throw CommandError(exitScriptError,
                       name + " is not open: the program must open or post to it (--workstation chooses another)");
  auto* device = dynamic_cast<vtk::VtkWorkstation*>(ws);
  if (!device)
    throw CommandError(exitScriptError, name + " is a '" + ws->type() +
                                            "' workstation; open it without a type (or as vtk-offscreen) to draw it");
  return *device;
}

namespace {

bool isPng(const std::string& path) { return files::extensionOf(path) == ".png"; }

}  // namespace

void registerRenderCommand(CommandRegistry& registry) {
  struct Options : DrawOptions {
    std::string output;
    bool antialias = true;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add(
      "render",
      "Run structure programs and write the picture of a workstation as a PNG, SVG, PDF or EPS (no display needed)",
      [o, &io] {
        // The format is the output's extension: checked before any program runs.
        const bool vector = vtk::vectorFormatOf(o->output).has_value();
        if (!vector && !isPng(o->output))
          throw CommandError(exitUsage,
                             "the output file must end in .png, .svg, .pdf or .eps, not '" + o->output + "'");
        vtk::Options device = o->deviceOptions();
        // Vectors are not supersampled (their viewer antialiases); the capture only looks for ink.
        device.supersampling = o->antialias && !vector ? vtk::defaultSupersampling : 1;
        ScriptSession session(io, o->scriptOptions(vtk::offscreenType));
        vtk::registerWorkstationTypes(session.phigs(), device);
        for (const std::string& file : o->files) session.runFile(file);
        if (o->time) session.applyAnimation(*o->time);
        vtk::VtkWorkstation& ws = vtkWorkstation(session.phigs(), o->workstation);
        session.phigs().updateWorkstation(WorkstationId{o->workstation});
        const vtk::Image picture = ws.capture();  // once: a supersampled read-back is not free
        if (const std::string why = emptyPictureReason(session.phigs(), ws, picture); !why.empty())
          io.err << "phigs: warning: the picture shows only the background: " << why << '\n';
        if (vector) {  // the same scene builder, recorded as vectors
          if (const std::string error = ws.writeVector(o->output); !error.empty())
            throw CommandError(exitIoError, error);
          return static_cast<int>(exitSuccess);
        }
        if (const std::string error = vtk::writePng(picture, o->output); !error.empty())
          throw CommandError(exitIoError, error);
        return static_cast<int>(exitSuccess);
      });
  addDrawOptions(sub, *o, "Picture", "draw");
  sub.add_option("-o,--output", o->output,
                 "The file to write: .png (pixels), or .svg, .pdf, .eps (vectors: lines, areas and text as text)")
      ->required();
  sub.add_flag("--antialias,!--no-antialias", o->antialias,
               "Antialiased lines, edges and text (the default: " + std::to_string(vtk::defaultSupersampling) + " x " +
                   std::to_string(vtk::defaultSupersampling) +
                   " supersampling), or the exact aliased picture (--no-antialias)");
}

}  // namespace phigs::cli
