// `phigs render` and `phigs view` (the VTK subcommands of the command line).
#include <phigs/cli/cli.hpp>
#include <phigs/vtk/image.hpp>
#include <phigs/vtk/workstation.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace phigs;

namespace {

struct CliRun {
  int code = 0;
  std::string out, err;
};

CliRun phigsCli(const std::vector<std::string>& args) {
  std::istringstream in;
  std::ostringstream out, err;
  CliRun r;
  r.code = cli::runCli(args, cli::Streams{in, out, err});
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string structures(const std::string& name) {
  const char* dir = std::getenv("PHIGS_SOURCE_DIR");
  return (fs::path(dir ? dir : PHIGS_TEST_SOURCE_DIR) / "structures" / name).string();
}

/// Unsets DISPLAY for the lifetime of the object.
struct NoDisplay {
  std::string saved;
  NoDisplay() {
    if (const char* d = std::getenv("DISPLAY")) saved = d;
    unsetenv("DISPLAY");
  }
  ~NoDisplay() {
    if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
  }
};

} // namespace

TEST(RenderCommand, WritesThePngOfWorkstationOneAtTheRequestedSizeWithoutADisplay) {
  NoDisplay noDisplay;
  const std::string png = (fs::temp_directory_path() / "phigs_render_test.png").string();
  fs::remove(png);
  const CliRun r = phigsCli({"render", structures("example_19_1_numeric.phs"), "-o", png, "--size", "300x200"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const vtk::Image image = vtk::readPng(png);
  EXPECT_EQ(image.width, 300);
  EXPECT_EQ(image.height, 200);
  // Structure 6's square, colour 4, around NPC (0.15, 0.15): the 200 px square at the left.
  EXPECT_EQ(image.at(30, 30), (std::array<std::uint8_t, 3>{64, 115, 242}));
  fs::remove(png);
}

TEST(RenderCommand, ReportsAWorkstationThatIsNotOpen) {
  const CliRun r = phigsCli({"render", structures("car.phs"), "-o", "unused.png", "--workstation", "3"});
  EXPECT_EQ(r.code, cli::exitScriptError);
  EXPECT_EQ(r.err, "phigs: error: workstation 3 is not open: the program must open or post to it (--workstation chooses another)\n");
}

TEST(RenderCommand, RejectsAMalformedSize) {
  const CliRun r = phigsCli({"render", structures("car.phs"), "-o", "unused.png", "--size", "640"});
  EXPECT_EQ(r.code, cli::exitUsage);
  EXPECT_EQ(r.err, "phigs: error: --size must be WIDTHxHEIGHT with 1 to 8192 pixels each, not '640'\n");
}

TEST(RenderCommand, ReportsAnUnwritablePng) {
  const CliRun r = phigsCli({"render", structures("car.phs"), "-o", "/nonexistent-dir/car.png"});
  EXPECT_EQ(r.code, cli::exitIoError);
  EXPECT_EQ(r.err, "phigs: error: cannot write '/nonexistent-dir/car.png': cannot create a temporary file in "
                   "'/nonexistent-dir': No such file or directory\n");
}

TEST(ViewCommand, WithoutADisplayExplainsAndSuggestsRender) {
  NoDisplay noDisplay;
  const std::string file = structures("human_body.phs");
  const CliRun r = phigsCli({"view", file});
  EXPECT_EQ(r.code, cli::exitIoError);
  EXPECT_EQ(r.err, "phigs view: no display to open a window on (DISPLAY is not set).\n"
                   "Render a picture instead: phigs render " + file + " -o picture.png\n");
}

TEST(ViewCommand, HelpListsTheKeysOfTheWindow) {
  const CliRun r = phigsCli({"view", "--help"});
  EXPECT_EQ(r.code, cli::exitSuccess);
  for (const char* line : {"  mouse   drag with the left button rotates, the wheel zooms (also while a program animates)\n",
                           "  a       fit all\n", "  h       home (the default view)\n",
                           "  p       pick under the mouse (printed as PICK: ...)\n",
                           "  space   pause / resume the program (at its SLEEP and UPDATE WORKSTATION)\n",
                           "  r       restart the program from the beginning (a fresh session, the files read again)\n",
                           "  s       screenshot: writes phigs-view-N.png in the current directory, prints its path\n",
                           "  q, e    quit (as closing the window); exit code 0\n"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << r.out;
}

TEST(RunCommand, OffersTheVtkWorkstationTypesSoAProgramCanWriteAPicture) {
  NoDisplay noDisplay;
  const fs::path dir = fs::temp_directory_path() / "phigs_run_vtk_test";
  fs::create_directories(dir);
  const std::string png = (dir / "square.png").string();
  fs::remove(png);
  {
    std::ofstream program(dir / "square.phs");
    program << "OPEN STRUCTURE (1)\n"
               "SET INTERIOR STYLE (SOLID)\n"
               "FILL AREA 3 ((0.25, 0.25, 0), (0.75, 0.25, 0), (0.75, 0.75, 0), (0.25, 0.75, 0))\n"
               "CLOSE STRUCTURE\n"
               "OPEN WORKSTATION (2, \"vtk-offscreen\", \""
            << png << "@100x100\")\n"
               "POST STRUCTURE (2, 1, 0.5)\n"
               "UPDATE WORKSTATION (2)\n";
  }
  const CliRun r = phigsCli({"run", (dir / "square.phs").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  const vtk::Image image = vtk::readPng(png);
  ASSERT_EQ(image.width, 100);
  EXPECT_EQ(image.at(50, 50), (std::array<std::uint8_t, 3>{255, 255, 255}));  // colour 1 inside
  EXPECT_EQ(image.at(5, 5), (std::array<std::uint8_t, 3>{0, 0, 0}));          // colour 0 outside
  fs::remove_all(dir);
}

TEST(RenderCommand, APictureOfOnlyTheBackgroundIsExplained) {
  NoDisplay noDisplay;
  const fs::path dir = fs::temp_directory_path() / ("phigs_render_empty_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Case {
    std::string program, reason;
  };
  const std::vector<Case> cases = {
      {"OPEN WORKSTATION (1)\n",
       "nothing is posted on workstation 1 (POST STRUCTURE (1, id, priority) draws a structure there)"},
      {"OPEN STRUCTURE (1)\nLABEL (1)\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n",
       "the structures posted on workstation 1 contain no output primitives"},
      {"OPEN STRUCTURE (1)\nPOLYLINE 3 ((5, 5, 0), (6, 7, 0))\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n",
       "everything lies outside the view volumes (clip limits) of its views: the geometry spans NPC x 5..6, y 5..7, z 0..0"},
      {"OPEN STRUCTURE (1)\nPOLYLINE 3 ((0.2, 0.2, 0), (0.4, 0.4, 0))\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n"
       "SET WORKSTATION WINDOW 3 (1, (0.5, 1, 0.5, 1, 0, 1))\n",
       "everything lies outside the workstation window (NPC x 0.5..1, y 0.5..1, z 0..1): the geometry spans NPC x "
       "0.2..0.4, y 0.2..0.4, z 0..0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.program);
    const std::string program = (dir / "p.phs").string(), png = (dir / "p.png").string();
    std::ofstream(program) << c.program;
    const CliRun r = phigsCli({"render", program, "-o", png});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "phigs: warning: the picture shows only the background: " + c.reason + "\n");
    EXPECT_TRUE(fs::exists(png));
  }
  fs::remove_all(dir);
}

TEST(RenderCommand, AnExponentialNetworkIsRefusedBeforeItIsDrawn) {
  NoDisplay noDisplay;
  const fs::path dir = fs::temp_directory_path() / ("phigs_render_exp_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text;
  for (int i = 1; i < 60; ++i)
    text += "OPEN STRUCTURE (" + std::to_string(i) + ")\nEXECUTE STRUCTURE (" + std::to_string(i + 1) +
            ")\nEXECUTE STRUCTURE (" + std::to_string(i + 1) + ")\nCLOSE STRUCTURE\n";
  text += "OPEN STRUCTURE (60)\nPOLYLINE 3 ((0.2, 0.2, 0), (0.4, 0.4, 0))\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n";
  const std::string program = (dir / "p.phs").string(), png = (dir / "p.png").string();
  std::ofstream(program) << text;
  ::testing::internal::CaptureStderr();  // the workstation warns on the process's stderr
  const CliRun r = phigsCli({"render", program, "-o", png});
  const std::string deviceWarnings = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(deviceWarnings, "phigs: warning: structure 1 is not drawn: its traversal visits 1.72938e+18 elements "
                            "(1.15292e+18 structure instances), more than the 20000000 a picture can hold\n");
  EXPECT_NE(r.err.find("the picture shows only the background"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

namespace {

/// A scratch directory with a program that opens an archive file there and posts a square.
struct NoFilesCase {
  fs::path dir = fs::temp_directory_path() / ("phigs_no_files_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::string archive = (dir / "a.phs").string();
  std::string program = (dir / "opens.phs").string();
  NoFilesCase() {
    fs::create_directories(dir);
    std::ofstream(program) << "OPEN ARCHIVE FILE (1, \"" << archive << "\")\nOPEN STRUCTURE (1)\n"
                           << "FILL AREA 3 ((0.25, 0.25, 0), (0.75, 0.25, 0), (0.75, 0.75, 0))\nCLOSE STRUCTURE\n"
                           << "POST STRUCTURE (1)\n";
  }
  ~NoFilesCase() { fs::remove_all(dir); }
  std::string refusal() const {
    return program + ":1:1: error 400 in OPEN ARCHIVE FILE: Ignoring function, the archive file cannot be opened\n"
                     "  archive files are turned off (--no-files)\n";
  }
};

} // namespace

TEST(RenderCommand, NoFilesRefusesOpenArchiveFileAndCreatesNoFile) {
  NoDisplay noDisplay;
  NoFilesCase c;
  const std::string png = (c.dir / "out.png").string();
  const CliRun r = phigsCli({"render", c.program, "-o", png, "--no-files"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, c.refusal());
  EXPECT_FALSE(fs::exists(c.archive));
  EXPECT_FALSE(fs::exists(c.archive + ".lock"));
  EXPECT_TRUE(fs::exists(png));  // the command line's own output
  // Nor may the program name a PNG for a workstation of its own.
  const std::string other = (c.dir / "other.png").string();
  std::ofstream(c.program) << "OPEN WORKSTATION (2, \"vtk-offscreen\", \"" << other << "@50x50\")\n"
                           << "OPEN STRUCTURE (1)\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n";
  const CliRun w = phigsCli({"render", c.program, "-o", png, "--no-files"});
  EXPECT_EQ(w.code, 0);
  EXPECT_EQ(w.err, c.program + ":1:1: error 55 in OPEN WORKSTATION: Ignoring function, the specified workstation cannot "
                               "be opened\n  a connection that names a file is turned off (--no-files)\n"
                               "phigs: warning: the picture shows only the background: the structures posted on "
                               "workstation 1 contain no output primitives\n");
  EXPECT_FALSE(fs::exists(other));
}

TEST(ViewCommand, NoFilesRefusesOpenArchiveFileAndCreatesNoFile) {
  if (!vtk::displayAvailable()) GTEST_SKIP() << "needs a display (ctest under xvfb-run)";
  NoFilesCase c;
  // --strict ends the run at the refusal, before a window would wait for the user.
  const CliRun r = phigsCli({"view", c.program, "--no-files", "--strict"});
  EXPECT_EQ(r.code, cli::exitPhigsError);
  EXPECT_EQ(r.err, c.refusal());  // once: the fatal diagnostic
  EXPECT_FALSE(fs::exists(c.archive));
  EXPECT_FALSE(fs::exists(c.archive + ".lock"));
}
