// `phigs view FILE... [--size WxH] [--workstation N]`: run structure programs on an interactive
// VTK window (trackball camera). SLEEP in a program shows the picture so far and keeps the
// window responsive, so animations play while the program runs; afterwards the window stays
// until closed. Without a display it explains why and suggests `phigs render`.
#include "draw_options.hpp"

#include <chrono>
#include <memory>
#include <ostream>
#include <thread>

namespace phigs::cli {

namespace {

void printPick(std::ostream& out, const Workstation& ws, const std::optional<PickPath>& path) {
  if (path) {
    out << "PICK:";
    for (const PickPathItem& item : *path)
      out << " (" << toInt(item.structure) << ", " << item.pickIdentifier << ", " << item.element << ")";
    out << '\n';
  } else if (ws.pickFilter().inclusion.empty()) {
    // ISO 9592: with an empty inclusion set nothing is pickable. Say so instead of a bare NONE.
    out << "PICK: NONE (nothing is pickable while the pick filter's inclusion set is empty; "
           "add SET PICK FILTER (ws, (names), ()) and ADD NAMES TO SET to the program)\n";
  } else {
    out << "PICK: NONE\n";
  }
  out.flush();
}

} // namespace

void registerViewCommand(CommandRegistry& registry) {
  auto o = std::make_shared<DrawOptions>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add("view", "Run structure programs in an interactive window (a: fit all, h: home, p: pick, q: quit)", [o, &io] {
    const vtk::Options size = parseSize(o->size);
    if (!vtk::displayAvailable()) {
      io.err << "phigs view: no display to open a window on (" << vtk::displayUnavailableReason()
             << ").\nRender a picture instead: phigs render " << o->files.front() << " -o picture.png\n";
      return static_cast<int>(exitIoError);
    }
    const script::ScriptOptions options = o->scriptOptions(vtk::windowType);
    auto session = std::make_shared<Phigs*>(nullptr);
    const int id = o->workstation;
    script::ScriptHooks hooks;
    hooks.sleep = [session, id](double milliseconds) {
      auto* ws = *session ? dynamic_cast<vtk::VtkWorkstation*>((*session)->workstation(WorkstationId{id})) : nullptr;
      if (ws && ws->mode() == vtk::Mode::Window) {
        ws->processEvents(milliseconds);
      } else {
        std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(milliseconds));
      }
    };
    ScriptSession script(io, options, hooks);
    *session = &script.phigs();
    vtk::registerWorkstationTypes(script.phigs(), size);
    for (const std::string& file : o->files) script.runFile(file);
    vtk::VtkWorkstation& ws = vtkWorkstation(script.phigs(), id);
    script.phigs().updateWorkstation(WorkstationId{id});
    ws.interact([] { return true; }, 50, [&io, &ws](const std::optional<PickPath>& path) { printPick(io.out, ws, path); });
    *session = nullptr;
    return static_cast<int>(exitSuccess);
  });
  addDrawOptions(sub, *o, "Window", "show");
}

} // namespace phigs::cli
