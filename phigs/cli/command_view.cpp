// `phigs view FILE... [--size WxH] [--workstation N]`: run structure programs on an interactive
// VTK window (trackball camera). SLEEP and UPDATE WORKSTATION in a program show the picture so
// far and handle the window's events, so animations play while the program runs and the window
// stays interactive; afterwards the window stays until the user quits, playing the program's
// animation (TIME SENSOR, … INTERPOLATOR, ROUTE) in real time if it built one. Keys of the
// viewer: space pauses/resumes the program or the animation, the arrow keys step the animation,
// r restarts the program in a fresh session, s writes a screenshot.
// Without a display it explains why and suggests `phigs render`.
#include "draw_options.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <memory>
#include <ostream>
#include <thread>

namespace phigs::cli {

namespace {

/// The keys, as `phigs view --help` and docs/vtk.md list them.
constexpr const char* viewKeys =
    "Keys in the window:\n"
    "  mouse   drag with the left button rotates, the wheel zooms (also while a program animates)\n"
    "  a       fit all\n"
    "  h       home (the default view)\n"
    "  p       pick under the mouse (printed as PICK: ...)\n"
    "  space   pause / resume the program (at its SLEEP and UPDATE WORKSTATION), or its animation\n"
    "  left, right  step the animation a frame (1/25 s) back or on (it pauses)\n"
    "  r       restart the program from the beginning (a fresh session, the files read again)\n"
    "  s       screenshot: writes phigs-view-N.png in the current directory, prints its path\n"
    "  q, e    quit (as closing the window); exit code 0\n";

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

/// Thrown out of the program's SLEEP or UPDATE WORKSTATION when the user quits or restarts.
struct ProgramStopped {};

/// The viewer's state across sessions (a restart starts a fresh session).
struct Viewer {
  Streams& io;
  int workstation = 1;
  bool running = false;  ///< the program is still running (space pauses it)
  bool playing = false;  ///< the animation plays after the program (space pauses it too)
  bool paused = false;
  bool restart = false;
  Phigs* phigs = nullptr;  ///< the current session

  /// The window workstation of the current session, with the viewer's handlers attached.
  vtk::VtkWorkstation* window() {
    auto* ws = phigs ? dynamic_cast<vtk::VtkWorkstation*>(phigs->workstation(WorkstationId{workstation})) : nullptr;
    if (!ws || ws->mode() != vtk::Mode::Window) return nullptr;
    ws->setPickHandler([this, ws](const std::optional<PickPath>& path) { printPick(io.out, *ws, path); });
    ws->setKeyHandler([this, ws](char key) { onKey(*ws, key); });
    return ws;
  }

  void onKey(vtk::VtkWorkstation& ws, char key) {
    if (key == ' ' && (running || playing)) {
      paused = !paused;
      io.out << (paused ? "PAUSED (space resumes)\n" : "RESUMED\n") << std::flush;
      if (paused && running) ws.stopInteraction();  // SLEEP returns at once and waits for the resume
    } else if (key == 'r') {
      restart = true;
      io.out << "RESTART\n" << std::flush;
      ws.stopInteraction();
    } else if (key == 's') {
      screenshot(ws);
    }
  }

  void screenshot(vtk::VtkWorkstation& ws) {
    namespace fs = std::filesystem;
    std::error_code error;
    std::string path;
    for (int n = 1; path.empty() || fs::exists(path, error); ++n) path = "phigs-view-" + std::to_string(n) + ".png";
    if (const std::string problem = ws.writePng(path); !problem.empty())
      io.err << "phigs view: no screenshot: " << problem << '\n';
    else
      io.out << "SCREENSHOT: " << path << '\n' << std::flush;
  }

  /// After the window had its events: stops the program if the user quit or restarts, and
  /// holds it while paused.
  void checkpoint(vtk::VtkWorkstation& ws) {
    while (paused && !restart && !ws.closedByUser()) ws.processEvents(50);
    if (restart || ws.closedByUser()) throw ProgramStopped{};
  }

  /// SLEEP (ms): the window's events for that long (paused time does not count).
  void sleep(double milliseconds) {
    io.out.flush();  // what the program printed so far is seen while it animates
    vtk::VtkWorkstation* ws = window();
    if (!ws) {
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(milliseconds));
      return;
    }
    using Clock = std::chrono::steady_clock;
    double left = milliseconds;
    do {
      const auto start = Clock::now();
      ws->processEvents(left);
      left -= std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      checkpoint(*ws);
    } while (left > 0);
  }

  /// The animation in real time after the program, until the user quits or restarts: the
  /// network at the clock's time at every tick; paused, the clock stands; a step pauses and
  /// moves it a frame.
  void play(vtk::VtkWorkstation& ws, ScriptSession& script) {
    using Clock = std::chrono::steady_clock;
    constexpr double frame = 1.0 / 25;
    double clock = 0, shown = -1;
    playing = true;
    paused = false;
    ws.setStepHandler([this, &clock](int step) {
      paused = true;
      clock = std::max(0.0, std::round(clock / frame + step) * frame);
      io.out << "TIME " << clock << " s\n" << std::flush;
    });
    io.out << "PLAYING the animation (space pauses, left and right step a frame, r restarts)\n" << std::flush;
    auto last = Clock::now();
    ws.interact(
        [&] {
          const auto now = Clock::now();
          if (!paused) clock += std::chrono::duration<double>(now - last).count();
          last = now;
          if (clock != shown) {
            script.applyAnimation(clock);
            script.phigs().updateWorkstation(WorkstationId{workstation});
            shown = clock;
          }
          return !restart;
        },
        20, {});
    ws.setStepHandler({});
    playing = false;
  }

  /// UPDATE WORKSTATION: the events pending now, so an animation without SLEEP stays interactive.
  void updated() {
    io.out.flush();
    if (vtk::VtkWorkstation* ws = window()) {
      ws->pollEvents();
      checkpoint(*ws);
    }
  }
};

}  // namespace

void registerViewCommand(CommandRegistry& registry) {
  auto o = std::make_shared<DrawOptions>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add(
      "view",
      "Run structure programs in an interactive window (a: fit all, h: home, p: pick, space: pause, "
      "r: restart, s: screenshot, q: quit)",
      [o, &io] {
        const vtk::Options device = o->deviceOptions();
        // A write to an X connection the server dropped would kill the viewer silently with
        // SIGPIPE; ignored, Xlib reports the broken connection instead (seen under a loaded Xvfb).
        std::signal(SIGPIPE, SIG_IGN);
        if (!vtk::displayAvailable()) {
          io.err << "phigs view: no display to open a window on (" << vtk::displayUnavailableReason()
                 << ").\nRender a picture instead: phigs render " << o->files.front() << " -o picture.png\n";
          return static_cast<int>(exitIoError);
        }
        const script::ScriptOptions options = o->scriptOptions(vtk::windowType);
        Viewer viewer{io, o->workstation};
        script::ScriptHooks hooks;
        hooks.sleep = [&viewer](double milliseconds) { viewer.sleep(milliseconds); };
        hooks.workstationUpdated = [&viewer](WorkstationId) { viewer.updated(); };
        do {
          viewer.restart = false;
          viewer.paused = false;
          ScriptSession script(io, options, hooks);
          viewer.phigs = &script.phigs();
          vtk::registerWorkstationTypes(script.phigs(), device);
          viewer.running = true;
          try {
            for (const std::string& file : o->files) script.runFile(file);
          } catch (const ProgramStopped&) {
          }
          viewer.running = false;
          viewer.paused = false;
          io.out.flush();
          if (!viewer.restart) {
            vtk::VtkWorkstation& ws = vtkWorkstation(script.phigs(), o->workstation);
            if (!ws.closedByUser()) {
              if (o->time) script.applyAnimation(*o->time);  // that moment, held
              script.phigs().updateWorkstation(WorkstationId{o->workstation});
              viewer.window();  // the handlers, also when the program never slept
              if (!o->time && !script.interpreter().animation().empty())
                viewer.play(ws, script);  // until the user quits or restarts
              else
                ws.interact({}, 50, {});
            }
          }
          viewer.phigs = nullptr;
        } while (viewer.restart);  // the session (and its window) closed at the end of the pass
        return static_cast<int>(exitSuccess);
      });
  addDrawOptions(sub, *o, "Window", "show");
  sub.footer(viewKeys);
}

}  // namespace phigs::cli
