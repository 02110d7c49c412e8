// `phigs export FILE... -o out.gltf|.glb|.x3d|.obj|.html [--time T] [--duration S] [--fps F]
// [--workstation N] [--structure ID] [--numeric]`:
// run structure programs, then write the posted networks (or one structure's network) as a
// scene for other programs: glTF 2.0 with the hierarchy kept and the animation as channels, X3D
// (Transforms, DEF/USE, interpolators and ROUTEs), flattened OBJ + MTL, or a self-contained web
// page that shows the scene and steps through the traversal's trace.
#include "command_options.hpp"

#include <phigs/cli/script_session.hpp>
#include <phigs/export/export_error.hpp>
#include <phigs/export/gltf.hpp>
#include <phigs/export/html.hpp>
#include <phigs/export/obj.hpp>
#include <phigs/export/scene_animation.hpp>
#include <phigs/export/x3d.hpp>
#include <phigs/files/file_name.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>

namespace phigs::cli {

namespace {

/// What a format's writer is given: the unfolded scene and the session it came from.
struct ExportContext {
  const exporting::Scene& scene;
  const Phigs& phigs;
  const Workstation* workstation;        ///< --workstation, if it is open
  std::optional<StructureId> structure;  ///< --structure: its network instead of the posted ones
  std::string title;                     ///< the programs' file names
  bool numeric = false;                  ///< --numeric: the page shows numeric matrices first
};

/// The page traces this many rows at most: every row is a table row of the page.
constexpr std::size_t maxPageRows = 10'000;

/// The web page: the scene and the trace of the same traversal (at the same --time).
std::string writePage(const ExportContext& c, const std::string& path, std::ostream& err) {
  exporting::HtmlPage page;
  page.title = c.title;
  page.trace = c.structure ? traceStructure(c.phigs.store(), *c.structure, maxPageRows)
                           : traceWorkstation(c.phigs.store(), *c.workstation, maxPageRows);
  if (isTruncated(page.trace))
    err << "phigs: warning: the page's trace stops after " << maxPageRows << " rows (the network has more)\n";
  page.mode =
      !c.numeric && exporting::namesMatrices(c.phigs.store(), page.trace) ? MatrixMode::Symbolic : MatrixMode::Numeric;
  return exporting::writeHtml(c.scene, page, path);
}

/// One output format of `phigs export`: chosen by the output's extension (any case). A new
/// format is one more row.
struct ExportFormat {
  const char* extension;   ///< with the dot
  bool animated;           ///< can hold the program's animation (the scene then has it)
  exporting::Texts texts;  ///< whether it holds text (others count the texts they leave out)
  /// Writes to `path`; returns "" or the reason it could not (warnings to `err`).
  std::function<std::string(const ExportContext&, const std::string& path, std::ostream& err)> write;
};

const std::vector<ExportFormat>& exportFormats() {
  static const std::vector<ExportFormat> formats = {
      {".gltf", true, exporting::Texts::Counted,
       [](const ExportContext& c, const std::string& p, std::ostream&) {
         return exporting::writeGltf(c.scene, p, false);
       }},
      {".glb", true, exporting::Texts::Counted,
       [](const ExportContext& c, const std::string& p, std::ostream&) {
         return exporting::writeGltf(c.scene, p, true);
       }},
      {".x3d", true, exporting::Texts::Kept,
       [](const ExportContext& c, const std::string& p, std::ostream&) { return exporting::writeX3d(c.scene, p); }},
      {".obj", false, exporting::Texts::Counted,
       [](const ExportContext& c, const std::string& p, std::ostream&) { return exporting::writeObj(c.scene, p); }},
      {".html", false, exporting::Texts::Counted, writePage},
  };
  return formats;
}

const ExportFormat* formatOf(const std::string& path) {
  const std::string extension = files::extensionOf(path);
  for (const ExportFormat& f : exportFormats())
    if (extension == f.extension) return &f;
  return nullptr;
}

std::string extensionList() {
  std::string list;
  const auto& formats = exportFormats();
  for (std::size_t i = 0; i < formats.size(); ++i)
    list += std::string(i == 0 ? "" : i + 1 == formats.size() ? " or " : ", ") + formats[i].extension;
  return list;
}

}  // namespace

void registerExportCommand(CommandRegistry& registry) {
  struct Options : ProgramOptions {
    std::string output;
    std::optional<double> time;
    int workstation = 1;
    std::optional<int> structure;
    std::optional<double> duration;
    double fps = 30;
    bool numeric = false;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add(
      "export",
      "Run structure programs and write the posted networks as a scene: glTF 2.0 (.gltf, .glb: one node per "
      "structure execution, shared meshes, the animation as channels), X3D (.x3d: Transforms, shared structures "
      "DEF'd once and USE'd, texts as Text nodes, the animation as interpolators and ROUTEs), flattened OBJ + MTL "
      "(.obj) or a self-contained web page (.html: the scene in three.js, the trace's rows stepped through, the "
      "current row's "
      "primitive highlighted)",
      [o, &io] {
        const ExportFormat* format = formatOf(o->output);
        if (!format)
          throw CommandError(exitUsage,
                             "-o must end in " + extensionList() + " (the scene's format), not '" + o->output + "'");
        ScriptSession session(io, scriptOptionsOf(*o));
        runPrograms(session, *o);
        if (o->time) session.applyAnimation(*o->time);
        Phigs& phigs = session.phigs();
        const auto unfold = [o, format](const Phigs& p) {
          const Workstation* ws = p.workstation(WorkstationId{o->workstation});
          if (o->structure)  // colours of ws, if open
            return exporting::unfoldNetwork(p, StructureId{*o->structure}, ws, format->texts);
          if (!ws)
            throw CommandError(exitScriptError,
                               "workstation " + std::to_string(o->workstation) +
                                   " is not open after the program ran: nothing posted to export "
                                   "(POST STRUCTURE (id) opens workstation 1; --structure ID exports one network)");
          return exporting::unfoldPostedNetworks(p, *ws, format->texts);
        };
        exporting::Scene scene;
        try {
          scene = unfold(phigs);
          const animation::Animation& animation = session.interpreter().animation();
          if (!animation.empty() && format->animated) {
            const double duration = o->duration ? *o->duration : animation.naturalDuration();
            if (duration > 0)
              exporting::addAnimation(scene, phigs, animation, {0.0, duration, o->fps}, unfold, o->time);
            else
              scene.warnings.push_back(
                  "the animation is not exported: its time sensors loop (give --duration S to "
                  "export its first S seconds)");
          } else if (!animation.empty()) {
            scene.warnings.push_back(std::string("the animation is not exported: ") + format->extension +
                                     " files hold one moment (--time T chooses it)");
          }
        } catch (const exporting::ExportError& e) {
          throw CommandError(exitScriptError, std::string("cannot export: ") + e.what());
        }
        for (const std::string& warning : scene.warnings) io.err << "phigs: warning: " << warning << '\n';
        if (scene.meshes.empty() && scene.texts.empty()) io.err << "phigs: warning: the exported scene draws nothing\n";
        std::string title;
        for (const std::string& file : o->files)
          title += (title.empty() ? "" : " ") + std::filesystem::path(file).filename().string();
        const ExportContext context{scene,
                                    phigs,
                                    phigs.workstation(WorkstationId{o->workstation}),
                                    o->structure ? std::optional(StructureId{*o->structure}) : std::nullopt,
                                    title,
                                    o->numeric};
        std::string error;
        try {
          error = format->write(context, o->output, io.err);
        } catch (const exporting::ExportError& e) {  // a scene the format cannot hold
          throw CommandError(exitScriptError, std::string("cannot export: ") + e.what());
        }
        if (!error.empty()) throw CommandError(exitIoError, error);
        return static_cast<int>(exitSuccess);
      });
  addProgramOptions(sub, *o);
  sub.add_option("-o,--output", o->output,
                 "The scene: .gltf (glTF JSON, buffer embedded), .glb (binary glTF), .x3d (X3D, XML encoding) or .obj "
                 "(with NAME.mtl beside it) or .html (one page, everything inline: opens from file://)")
      ->required();
  sub.add_option("--time", o->time,
                 "The network at this animation time in seconds (the program's TIME SENSORs, "
                 "INTERPOLATORs and ROUTEs applied)")
      ->check(numberIn(-1e9, 1e9, false));
  sub.add_option("--duration", o->duration,
                 "Seconds of the program's animation exported as glTF animation channels or X3D interpolators "
                 "(default: until its "
                 "sensors stop; looping sensors need it)")
      ->check(numberIn(1e-6, 1e6, false));
  sub.add_option("--fps", o->fps,
                 "Animation samples per second (default 30): keys exact at these times, "
                 "interpolated linearly between them")
      ->check(numberIn(0.01, 1000, false));
  sub.add_option("--workstation", o->workstation,
                 "The workstation whose posted structures (and colour table) are exported (default 1)")
      ->check(workstationNumber());
  sub.add_option("--structure", o->structure,
                 "Export the network below this structure instead of the posted ones (colours of --workstation, "
                 "or the predefined table when it is not open)")
      ->check(numberIn(-2147483648.0, 2147483647));
  sub.add_flag("--numeric", o->numeric,
               ".html: the trace table shows numeric matrices first (default: symbolic when the program names its "
               "matrices; the page's button switches)");
}

}  // namespace phigs::cli
