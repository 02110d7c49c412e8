// `phigs view` as a user drives it: the real binary is started as a child process on the X
// display of the test (CTest runs this executable under `xvfb-run -a`), and synthetic X events
// reach its window through xdotool (keys with `key --window`, mouse drags and wheel clicks) and
// through a WM_DELETE_WINDOW client message (what a window manager sends when the user closes
// the window). Every test ends by quitting and checks the exit code.
//
// No assertion depends on time: the waits below poll for a window or for a line of output for
// up to a minute (a loaded 2-core machine can take seconds to start the viewer) and only fail
// when nothing came at all.
#include "vtk_test_support.hpp"

#include <phigs/vtk/image.hpp>

#include <gtest/gtest.h>

#include <X11/Xlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace {

using phigs::vtk::testing::shell;

constexpr auto patience = std::chrono::seconds(60);

void pause(int milliseconds) { std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds)); }

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

/// True when some client selected key presses on `window` (the viewer's interactor does).
bool listensToKeys(const std::string& window) {
  // The window may be gone (a restart): an X error must not end the test process.
  XSetErrorHandler([](Display*, XErrorEvent*) { return 0; });
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  XWindowAttributes attributes{};
  const bool ok = XGetWindowAttributes(display, static_cast<Window>(std::stoul(window)), &attributes) != 0;
  XCloseDisplay(display);
  return ok && (attributes.all_event_masks & KeyPressMask) != 0;
}

/// `phigs view ARGS...` running in its own scratch directory, stdout and stderr to files.
class Viewer {
 public:
  /// The scratch directory (empty); start() runs the viewer in it.
  Viewer() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = fs::temp_directory_path() / ("phigs-view-test-" + std::to_string(getpid()) + "-" + test->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void start(const std::vector<std::string>& arguments) {
    pid_ = fork();
    if (pid_ == 0) {
      if (chdir(directory_.c_str()) != 0) _exit(126);
      if (!freopen("stdout.txt", "w", stdout) || !freopen("stderr.txt", "w", stderr)) _exit(126);
      std::vector<char*> argv;
      std::string program = PHIGS_EXECUTABLE, view = "view";
      argv.push_back(program.data());
      argv.push_back(view.data());
      std::vector<std::string> copies = arguments;
      for (std::string& a : copies) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~Viewer() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  const fs::path& directory() const { return directory_; }
  /// For failure messages: whether it runs, and what it printed.
  std::string describe() {
    const bool alive = running();
    return std::string(alive ? "running" : "ended with status " + std::to_string(status_)) + "\nstdout:\n" + out() +
           "stderr:\n" + err();
  }
  std::string out() const { return readFile(directory_ / "stdout.txt"); }
  std::string err() const { return readFile(directory_ / "stderr.txt"); }

  /// True while the process runs (reaps it once it has ended).
  bool running() {
    if (exited_) return false;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      status_ = status;
    }
    return !exited_;
  }

  /// The viewer's window (the only one on this display) once it listens to keys, or "" if
  /// none came within a minute. A key sent before the viewer selected key events is lost.
  std::string window() {
    const auto until = std::chrono::steady_clock::now() + patience;
    while (std::chrono::steady_clock::now() < until && running()) {
      std::string id = shell("xdotool search --onlyvisible --name 'PHIGS workstation'");
      if (const auto end = id.find('\n'); end != std::string::npos) id.resize(end);
      if (!id.empty() && listensToKeys(id)) return id;
      pause(100);
    }
    return "";
  }

  /// Waits until standard output holds `text` `count` times; false if it did not within a minute.
  bool waitForOutput(const std::string& text, std::size_t count = 1) {
    const auto until = std::chrono::steady_clock::now() + patience;
    while (std::chrono::steady_clock::now() < until) {
      if (occurrences(out(), text) >= count) return true;
      if (!running()) return occurrences(out(), text) >= count;
      pause(50);
    }
    return false;
  }

  /// The exit code once the process ended (-1 if it did not end within a minute: then killed;
  /// the signal number + 128 if a signal ended it, as a shell reports it).
  int exitCode() {
    const auto until = std::chrono::steady_clock::now() + patience;
    while (running() && std::chrono::steady_clock::now() < until) pause(50);
    if (running()) return -1;
    if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
    return WEXITSTATUS(status_);
  }

 private:
  fs::path directory_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

void key(const std::string& window, const std::string& name) {
  ASSERT_FALSE(window.empty());
  // (2>/dev/null: after a quit key, xdotool sends the key release to a window that is gone)
  std::system(("xdotool key --window " + window + " " + name + " 2>/dev/null").c_str());
}

/// A left-button drag across the middle of the window (a trackball rotation).
void drag(const std::string& window) {
  ASSERT_FALSE(window.empty());
  std::system(("xdotool mousemove --window " + window + " 300 300 mousedown 1 mousemove --window " + window +
               " 340 310 mousemove --window " + window + " 380 330 mouseup 1")
                  .c_str());
}

/// Mouse wheel forward over the window (zoom in), twice.
void wheel(const std::string& window) {
  ASSERT_FALSE(window.empty());
  std::system(("xdotool mousemove --window " + window + " 300 300 click 4 click 4").c_str());
}

/// What a window manager sends when the user closes a window: WM_PROTOCOLS / WM_DELETE_WINDOW.
void closeWindow(const std::string& window) {
  ASSERT_FALSE(window.empty());
  Display* display = XOpenDisplay(nullptr);
  ASSERT_NE(display, nullptr);
  XEvent event{};
  event.xclient.type = ClientMessage;
  event.xclient.window = static_cast<Window>(std::stoul(window));
  event.xclient.message_type = XInternAtom(display, "WM_PROTOCOLS", False);
  event.xclient.format = 32;
  event.xclient.data.l[0] = static_cast<long>(XInternAtom(display, "WM_DELETE_WINDOW", False));
  event.xclient.data.l[1] = CurrentTime;
  XSendEvent(display, event.xclient.window, False, NoEventMask, &event);
  XFlush(display);
  XCloseDisplay(display);
}

std::string shipped(const std::string& name) { return std::string(PHIGS_TEST_SOURCE_DIR) + "/structures/" + name; }

/// An animation of `frames` frames: a red square turned 3 degrees a frame (REPLACE, UPDATE
/// WORKSTATION, SLEEP; no SLEEP if `sleepMilliseconds` < 0), the element pointer printed every frame ("ELEMENT POINTER: 5"), and
/// after the last SLEEP the posted structures ("POSTED STRUCTURES 1: 1 (0.5)"). The square
/// carries name 1 and the pick filter includes it, so `p` over it picks.
std::string writeAnimation(const fs::path& directory, int frames, int sleepMilliseconds) {
  const fs::path path = directory / "animation.phs";
  std::ofstream(path) << "OPEN WORKSTATION (1)\n"
                         "SET COLOUR REPRESENTATION (1, 2, (1, 0, 0))\n"
                         "SET PICK FILTER (1, (1), ())\n"
                         "OPEN STRUCTURE (1)\n"
                         "ADD NAMES TO SET ((1))\n"
                         "SET INTERIOR STYLE (SOLID)\n"
                         "SET INTERIOR COLOUR INDEX (2)\n"
                         "LABEL (1)\n"
                         "SET LOCAL TRANSFORMATION 3 (IDENTITY 3 (), REPLACE)\n"
                         "FILL AREA 3 ((0.3, 0.3, 0), (0.7, 0.3, 0), (0.7, 0.7, 0), (0.3, 0.7, 0))\n"
                         "CLOSE STRUCTURE\n"
                         "POST STRUCTURE (1, 1, 0.5)\n"
                         "FOR i = 1 TO "
                      << frames
                      << "\n"
                         "  MATRIX M = TRANSLATE 3 (0.5, 0.5, 0) * ROTATE Z (i * 3) * TRANSLATE 3 (-0.5, -0.5, 0)\n"
                         "  OPEN STRUCTURE (1)\n"
                         "  SET ELEMENT POINTER (0)\n"
                         "  SET ELEMENT POINTER AT LABEL (1)\n"
                         "  OFFSET ELEMENT POINTER (1)\n"
                         "  SET EDIT MODE (REPLACE)\n"
                         "  SET LOCAL TRANSFORMATION 3 (M, REPLACE)\n"
                         "  SET EDIT MODE (INSERT)\n"
                         "  INQUIRE ELEMENT POINTER\n"
                         "  CLOSE STRUCTURE\n"
                         "  UPDATE WORKSTATION (1)\n"
                      << (sleepMilliseconds >= 0 ? "  SLEEP (" + std::to_string(sleepMilliseconds) + ")\n" : "")
                      << "END FOR\n"
                         "INQUIRE POSTED STRUCTURES (1)\n";
  return path.string();
}

const std::string frameLine = "ELEMENT POINTER: 5\n";
const std::string endLine = "POSTED STRUCTURES 1: 1 (0.5)";

}  // namespace

TEST(PhigsView, QuitsWithQOrEAndExitsZero) {
  for (const char* quitKey : {"q", "e"}) {
    SCOPED_TRACE(quitKey);
    Viewer viewer;
    viewer.start({shipped("car.phs")});
    const std::string window = viewer.window();
    ASSERT_FALSE(window.empty()) << viewer.describe();
    drag(window);
    key(window, quitKey);
    EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
  }
}

TEST(PhigsView, ClosingTheWindowExitsZero) {
  Viewer viewer;
  viewer.start({shipped("car.phs")});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  closeWindow(window);
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
}

TEST(PhigsView, TheRobotArmPlaysItsAnimationToTheEndAndStaysOpenUntilQuit) {
  // It used to crash at its second SLEEP with no input at all.
  Viewer viewer;
  viewer.start({shipped("robot_arm.phs")});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  ASSERT_TRUE(viewer.waitForOutput("POSTED STRUCTURES 1: 1 (0.5)")) << viewer.describe();
  EXPECT_TRUE(viewer.running());  // the program ended; the window stays until the user quits
  key(window, "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
}

TEST(PhigsView, AnAnimationStaysInteractiveAndPlaysToItsEnd) {
  Viewer viewer;
  viewer.start({writeAnimation(viewer.directory(), 25, 250)});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  // Pause first, so that the input below certainly falls between two frames.
  key(window, "space");
  ASSERT_TRUE(viewer.waitForOutput("PAUSED")) << viewer.describe();
  drag(window);
  wheel(window);
  key(window, "p");
  ASSERT_TRUE(viewer.waitForOutput("PICK:")) << viewer.describe();
  key(window, "a");
  key(window, "space");
  ASSERT_TRUE(viewer.waitForOutput("RESUMED")) << viewer.describe();
  drag(window);
  key(window, "h");
  ASSERT_TRUE(viewer.waitForOutput(endLine)) << viewer.describe();
  const std::string out = viewer.out();
  EXPECT_EQ(occurrences(out, frameLine), 25u) << out;
  const auto paused = out.find("PAUSED");
  // Printed as it ran (flushed at UPDATE WORKSTATION), and paused before its end.
  EXPECT_GE(occurrences(out.substr(0, paused), frameLine), 1u) << out;
  EXPECT_LT(occurrences(out.substr(0, paused), frameLine), 25u) << "the pause came after the animation:\n" << out;
  EXPECT_LT(paused, out.find("PICK:"));
  EXPECT_LT(out.find("PICK:"), out.find("RESUMED"));
  EXPECT_TRUE(viewer.running());  // stays open after the end
  key(window, "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
}

TEST(PhigsView, QuittingDuringTheAnimationStopsTheProgramAndExitsZero) {
  Viewer viewer;
  viewer.start({writeAnimation(viewer.directory(), 25, 250)});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  key(window, "space");  // certainly before the end
  ASSERT_TRUE(viewer.waitForOutput("PAUSED")) << viewer.describe();
  key(window, "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
  EXPECT_EQ(occurrences(viewer.out(), endLine), 0u) << viewer.out();
}

TEST(PhigsView, AnAnimationWithoutSleepStaysInteractiveAtUpdateWorkstation) {
  // A million frames: it cannot end before the test is done with it.
  Viewer viewer;
  viewer.start({writeAnimation(viewer.directory(), 1000000, -1)});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  key(window, "space");
  ASSERT_TRUE(viewer.waitForOutput("PAUSED")) << viewer.describe();
  key(window, "p");
  ASSERT_TRUE(viewer.waitForOutput("PICK:")) << viewer.describe();
  key(window, "space");
  ASSERT_TRUE(viewer.waitForOutput("RESUMED")) << viewer.describe();
  key(window, "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
  EXPECT_EQ(occurrences(viewer.out(), endLine), 0u);
}

TEST(PhigsView, ClosingTheWindowDuringTheAnimationExitsZero) {
  Viewer viewer;
  viewer.start({writeAnimation(viewer.directory(), 25, 250)});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  drag(window);
  closeWindow(window);
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
}

std::size_t redPixels(const phigs::vtk::Image& image) {
  std::size_t red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y) == std::array<std::uint8_t, 3>{255, 0, 0}) ++red;
  return red;
}

TEST(PhigsView, SWritesScreenshotsThatShowTheMouseRotationAndZoom) {
  Viewer viewer;
  viewer.start({writeAnimation(viewer.directory(), 1, 0)});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  ASSERT_TRUE(viewer.waitForOutput(endLine)) << viewer.describe();
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-1.png\n")) << viewer.describe();
  drag(window);
  key(window, "s");  // the next free number
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-2.png\n")) << viewer.describe();
  wheel(window);
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-3.png\n")) << viewer.describe();
  key(window, "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
  using phigs::vtk::readPng;
  const phigs::vtk::Image home = readPng((viewer.directory() / "phigs-view-1.png").string());
  const phigs::vtk::Image rotated = readPng((viewer.directory() / "phigs-view-2.png").string());
  const phigs::vtk::Image zoomed = readPng((viewer.directory() / "phigs-view-3.png").string());
  EXPECT_EQ(home.width, 600);
  EXPECT_EQ(home.height, 600);
  EXPECT_GT(redPixels(home), 200u * 200u);  // the square, 240 px wide, turned by 3 degrees, on black
  EXPECT_GT(phigs::vtk::compare(home, rotated).differingPixels, 1000u);  // the drag turned the camera
  EXPECT_GT(redPixels(zoomed), redPixels(rotated));                      // the wheel zoomed in
}

TEST(PhigsView, RRestartsTheProgramFromTheBeginningInAFreshSession) {
  Viewer viewer;
  viewer.start({writeAnimation(viewer.directory(), 3, 0)});
  ASSERT_FALSE(viewer.window().empty()) << viewer.describe();
  ASSERT_TRUE(viewer.waitForOutput(endLine)) << viewer.describe();
  writeAnimation(viewer.directory(), 2, 0);  // the file changed: a restart reads it again
  key(viewer.window(), "r");
  ASSERT_TRUE(viewer.waitForOutput("RESTART")) << viewer.describe();
  ASSERT_TRUE(viewer.waitForOutput(endLine, 2)) << viewer.describe();
  // The first session's window is gone before the second session starts: this is the new one.
  key(viewer.window(), "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
  // Fresh session: 3 frames, then the 2 of the new file (element pointer 5: nothing left over).
  EXPECT_EQ(occurrences(viewer.out(), frameLine), 5u) << viewer.out();
}

TEST(PhigsView, TheReadmesViewCommandsOpenTheirWindowAndQuitWithQ) {
  std::ifstream readme(std::string(PHIGS_TEST_SOURCE_DIR) + "/README.md");
  std::size_t ran = 0;
  for (std::string line; std::getline(readme, line);) {
    if (line.rfind("phigs view ", 0) != 0) continue;
    if (const auto hash = line.find(" #"); hash != std::string::npos) line.resize(hash);
    SCOPED_TRACE(line);
    std::istringstream words(line.substr(std::string("phigs view ").size()));
    std::vector<std::string> args;
    for (std::string w; words >> w;)  // as from the repository root
      args.push_back(w.rfind("structures/", 0) == 0 ? shipped(w.substr(std::string("structures/").size())) : w);
    Viewer viewer;
    viewer.start(args);
    const std::string window = viewer.window();
    ASSERT_FALSE(window.empty()) << viewer.describe();
    key(window, "q");
    EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
    ++ran;
  }
  EXPECT_GE(ran, 1u);
}

TEST(PhigsView, PEchoesThePickedPrimitiveInTheHighlightColourUntilTheNextPick) {
  Viewer viewer;
  viewer.start({writeAnimation(viewer.directory(), 1, 0)});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  ASSERT_TRUE(viewer.waitForOutput(endLine)) << viewer.describe();
  std::system(("xdotool mousemove --window " + window + " 300 300").c_str());
  key(window, "p");  // over the square
  ASSERT_TRUE(viewer.waitForOutput("PICK: ")) << viewer.describe();
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-1.png\n")) << viewer.describe();
  std::system(("xdotool mousemove --window " + window + " 20 20").c_str());
  key(window, "p");  // over the background: nothing, and the echo goes
  ASSERT_TRUE(viewer.waitForOutput("PICK: ", 2)) << viewer.describe();
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-2.png\n")) << viewer.describe();
  key(window, "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
  const auto picked = phigs::vtk::readPng((viewer.directory() / "phigs-view-1.png").string());
  const auto after = phigs::vtk::readPng((viewer.directory() / "phigs-view-2.png").string());
  const std::array<std::uint8_t, 3> orange{255, 140, 0};
  EXPECT_EQ(picked.at(300, 300), orange) << viewer.describe();
  EXPECT_EQ(redPixels(picked), 0u);
  EXPECT_EQ(after.at(300, 300), (std::array<std::uint8_t, 3>{255, 0, 0}));
}

TEST(PhigsView, PlaysTheAnimationInRealTimeAndSpaceAndTheArrowKeysPauseAndStepIt) {
  Viewer viewer;
  const fs::path program = viewer.directory() / "slide.phs";
  std::ofstream(program)
      << "OPEN STRUCTURE (1)\nLABEL (1)\nSET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (0, 0, 0), REPLACE)\n"
         "SET INTERIOR STYLE (SOLID)\nSET INTERIOR COLOUR INDEX (2)\n"
         "FILL AREA 3 ((0.1, 0.4, 0.5), (0.3, 0.4, 0.5), (0.3, 0.6, 0.5), (0.1, 0.6, 0.5))\n"
         "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n"
         "TIME SENSOR (clock, 3)\nPOSITION INTERPOLATOR (slide, (0, 1), ((0, 0, 0), (0.6, 0, 0)))\n"
         "TRANSFORMATION TARGET (square, 1, 1)\nROUTE (clock, slide)\nROUTE (slide, square, TRANSLATION)\n";
  viewer.start({program.string()});
  const std::string window = viewer.window();
  ASSERT_FALSE(window.empty()) << viewer.describe();
  ASSERT_TRUE(viewer.waitForOutput("PLAYING the animation")) << viewer.describe();
  key(window, "space");
  ASSERT_TRUE(viewer.waitForOutput("PAUSED")) << viewer.describe();
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-1.png\n")) << viewer.describe();
  pause(500);  // paused: the clock stands
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-2.png\n")) << viewer.describe();
  key(window, "Right");
  key(window, "Right");
  ASSERT_TRUE(viewer.waitForOutput("TIME ", 2)) << viewer.describe();
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-3.png\n")) << viewer.describe();
  drag(window);  // interactive while it plays
  key(window, "h");
  key(window, "space");
  ASSERT_TRUE(viewer.waitForOutput("RESUMED")) << viewer.describe();
  pause(3500);  // past the end of the 3-second clock: the square holds at x 0.7 to 0.9
  key(window, "s");
  ASSERT_TRUE(viewer.waitForOutput("SCREENSHOT: phigs-view-4.png\n")) << viewer.describe();
  key(window, "q");
  EXPECT_EQ(viewer.exitCode(), 0) << viewer.describe();
  using phigs::vtk::readPng;
  const phigs::vtk::Image paused1 = readPng((viewer.directory() / "phigs-view-1.png").string());
  const phigs::vtk::Image paused2 = readPng((viewer.directory() / "phigs-view-2.png").string());
  const phigs::vtk::Image stepped = readPng((viewer.directory() / "phigs-view-3.png").string());
  const phigs::vtk::Image end = readPng((viewer.directory() / "phigs-view-4.png").string());
  EXPECT_EQ(phigs::vtk::compare(paused1, paused2, 0).differingPixels, 0u);
  // Two frames (0.08 s) at 0.2 NPC a second: the square moved about 10 px.
  EXPECT_GT(phigs::vtk::compare(paused2, stepped).differingPixels, 600u);
  EXPECT_GT(redPixels(end), 100u * 100u);
  EXPECT_EQ(end.at(480, 300), (std::array<std::uint8_t, 3>{255, 0, 0}));  // x 0.8: where it ends
  EXPECT_NE(end.at(120, 300), (std::array<std::uint8_t, 3>{255, 0, 0}));  // x 0.2: where it began
}

TEST(PhigsAnimate, ShowsAProgressBarOnATerminal) {
  // util-linux `script` runs the real binary on a pseudo-terminal, as a user's shell does.
  const fs::path dir = fs::temp_directory_path() / ("phigs-animate-tty-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string command = std::string("script -qec '") + PHIGS_EXECUTABLE + " animate " +
                              shipped("bouncing_ball.phs") + " --fps 5 --size 100x100 -o " + dir.string() +
                              "/' /dev/null";
  const std::string out = shell(command);
  EXPECT_NE(out.find("[=============================="), std::string::npos) << out;  // the full bar
  EXPECT_NE(out.find("] 11/11"), std::string::npos) << out;
  // Not on a terminal: no bar (standard error is a pipe here).
  const std::string piped =
      shell("sh -c '" + std::string(PHIGS_EXECUTABLE) + " animate " + shipped("bouncing_ball.phs") +
            " --fps 5 --size 100x100 -o " + dir.string() + "/ 2>&1'");
  EXPECT_NE(piped.find("phigs animate: 11 frames"), std::string::npos) << piped;  // it ran
  EXPECT_EQ(piped.find("] 11/11"), std::string::npos) << piped;
  fs::remove_all(dir);
}
