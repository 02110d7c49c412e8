// `phigs render` and `phigs view` (the VTK subcommands of the command line).
#include <phigs/cli/cli.hpp>
#include <phigs/vtk/image.hpp>
#include <phigs/vtk/workstation.hpp>

#include "vtk_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace phigs;
using phigs::vtk::testing::distinctColours;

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

}  // namespace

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
  EXPECT_EQ(
      r.err,
      "phigs: error: workstation 3 is not open: the program must open or post to it (--workstation chooses another)\n");
}

TEST(RenderCommand, RejectsAMalformedSize) {
  const CliRun r = phigsCli({"render", structures("car.phs"), "-o", "unused.png", "--size", "640"});
  EXPECT_EQ(r.code, cli::exitUsage);
  EXPECT_EQ(r.err, "phigs: error: --size must be WIDTHxHEIGHT with 1 to 8192 pixels each, not '640'\n");
}

TEST(RenderCommand, ReportsAnUnwritablePng) {
  const CliRun r = phigsCli({"render", structures("car.phs"), "-o", "/nonexistent-dir/car.png"});
  EXPECT_EQ(r.code, cli::exitIoError);
  EXPECT_EQ(r.err,
            "phigs: error: cannot write '/nonexistent-dir/car.png': cannot create a temporary file in "
            "'/nonexistent-dir': No such file or directory\n");
}

TEST(RenderCommand, WritesSvgPdfOrEpsChosenByTheExtension) {
  NoDisplay noDisplay;
  const fs::path dir = fs::temp_directory_path() / ("phigs_render_vector_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::pair<std::string, std::string> cases[] = {{"car.svg", "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "},
                                                       {"car.PDF", "%PDF-1.5"},
                                                       {"car.eps", "%!PS-Adobe-3.0 EPSF-3.0"}};
  for (const auto& [name, start] : cases) {
    const std::string path = (dir / name).string();
    const CliRun r = phigsCli({"render", structures("car.phs"), "-o", path, "--size", "300x200"});
    EXPECT_EQ(r.code, cli::exitSuccess) << r.err;
    EXPECT_EQ(r.err, "");
    std::ifstream in(path, std::ios::binary);
    const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(content.substr(0, start.size()), start) << name;
  }
  std::ifstream svg(dir / "car.svg");
  const std::string content((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(content.find("width=\"300\" height=\"200\""), std::string::npos);
  // Antialiasing is the viewer's: --no-antialias makes the same file.
  const std::string exact = (dir / "exact.svg").string();
  EXPECT_EQ(phigsCli({"render", structures("car.phs"), "-o", exact, "--size", "300x200", "--no-antialias"}).code, 0);
  std::ifstream again(exact);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()), content);
  fs::remove_all(dir);
}

TEST(RenderCommand, RefusesAnOutputThatIsNotPngSvgPdfOrEpsBeforeRunning) {
  for (const std::string name : {"car.jpg", "car", "car.svg.txt"}) {
    const CliRun r = phigsCli({"render", structures("tour.phs"), "-o", name});
    EXPECT_EQ(r.code, cli::exitUsage);
    EXPECT_EQ(r.err, "phigs: error: the output file must end in .png, .svg, .pdf or .eps, not '" + name + "'\n");
    EXPECT_EQ(r.out, "");  // tour.phs prints as it runs: it did not run
    EXPECT_FALSE(fs::exists("tour_archive.phs"));
    EXPECT_FALSE(fs::exists(name));
  }
}

TEST(RenderCommand, ReportsAnUnwritableVectorFile) {
  for (const std::string name : {"car.svg", "car.pdf", "car.eps"}) {
    const CliRun r = phigsCli({"render", structures("car.phs"), "-o", "/nonexistent-dir/" + name});
    EXPECT_EQ(r.code, cli::exitIoError);
    EXPECT_EQ(r.err, "phigs: error: cannot write '/nonexistent-dir/" + name +
                         "': cannot create a temporary file in '/nonexistent-dir': No such file or directory\n");
  }
}

TEST(ViewCommand, WithoutADisplayExplainsAndSuggestsRender) {
  NoDisplay noDisplay;
  const std::string file = structures("human_body.phs");
  const CliRun r = phigsCli({"view", file});
  EXPECT_EQ(r.code, cli::exitIoError);
  EXPECT_EQ(r.err,
            "phigs view: no display to open a window on (DISPLAY is not set).\n"
            "Render a picture instead: phigs render " +
                file + " -o picture.png\n");
}

TEST(ViewCommand, HelpListsTheKeysOfTheWindow) {
  const CliRun r = phigsCli({"view", "--help"});
  EXPECT_EQ(r.code, cli::exitSuccess);
  for (const char* line :
       {"  mouse   drag with the left button rotates, the wheel zooms (also while a program animates)\n",
        "  a       fit all\n", "  h       home (the default view)\n",
        "  p       pick under the mouse (printed as PICK: ...)\n",
        "  space   pause / resume the program (at its SLEEP and UPDATE WORKSTATION), or its animation\n",
        "  left, right  step the animation a frame (1/25 s) back or on (it pauses)\n",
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
            << png
            << "@100x100\")\n"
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
       "everything lies outside the view volumes (clip limits) of its views: the geometry spans NPC x 5..6, y 5..7, z "
       "0..0"},
      {"OPEN STRUCTURE (1)\nPOLYLINE 3 ((0.2, 0.2, 0), (0.4, 0.4, 0))\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n"
       "SET WORKSTATION WINDOW 3 (1, (0.5, 1, 0.5, 1, 0, 1))\n",
       "everything lies outside the workstation window (NPC x 0.5..1, y 0.5..1, z 0..1): the geometry spans NPC x "
       "0.2..0.4, y 0.2..0.4, z 0..0"},
  };
  for (const Case& c : cases)
    for (const std::string name : {"p.png", "p.svg"}) {  // vectors are warned about alike
      SCOPED_TRACE(c.program + name);
      const std::string program = (dir / "p.phs").string(), png = (dir / name).string();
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
  EXPECT_EQ(deviceWarnings,
            "phigs: warning: structure 1 is not drawn: its traversal visits 1.72938e+18 elements "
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
    return program +
           ":1:1: error 400 in OPEN ARCHIVE FILE: Ignoring function, the archive file cannot be opened\n"
           "  archive files are turned off (--no-files)\n";
  }
};

}  // namespace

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
  EXPECT_EQ(w.err, c.program +
                       ":1:1: error 55 in OPEN WORKSTATION: Ignoring function, the specified workstation cannot "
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

namespace {

/// Renders with `options` to a temporary PNG and reads it back.
vtk::Image render(const std::string& program, std::vector<std::string> options) {
  const std::string png = (fs::temp_directory_path() / ("phigs_render_" + std::to_string(getpid()) + ".png")).string();
  std::vector<std::string> args{"render", structures(program), "-o", png};
  args.insert(args.end(), options.begin(), options.end());
  const CliRun r = phigsCli(args);
  EXPECT_EQ(r.code, 0) << r.err;
  vtk::Image image = vtk::readPng(png);
  fs::remove(png);
  return image;
}

}  // namespace

TEST(RenderCommand, BackgroundSetsColourZeroAsWordsComponentsOrHex) {
  using Rgb = std::array<std::uint8_t, 3>;
  EXPECT_EQ(render("example_19_1_numeric.phs", {}).at(2, 2), (Rgb{0, 0, 0}));
  EXPECT_EQ(render("example_19_1_numeric.phs", {"--background", "white"}).at(2, 2), (Rgb{255, 255, 255}));
  EXPECT_EQ(render("example_19_1_numeric.phs", {"--background", "0.2,0.4,0.6"}).at(2, 2), (Rgb{51, 102, 153}));
  EXPECT_EQ(render("example_19_1_numeric.phs", {"--background", "#336699"}).at(2, 2), (Rgb{51, 102, 153}));
  for (const std::string bad : {"grey", "1,1", "1,1,1,", "2,0,0", "nan,0,0", "#12345", "#12345g"}) {
    const CliRun r = phigsCli({"render", structures("car.phs"), "-o", "unused.png", "--background", bad});
    EXPECT_EQ(r.code, cli::exitUsage) << bad;
    EXPECT_EQ(r.err, "phigs: error: --background must be black, white, R,G,B (each from 0 to 1) or #RRGGBB, not '" +
                         bad + "'\n");
  }
  EXPECT_FALSE(fs::exists("unused.png"));
}

TEST(RenderCommand, AntialiasesByDefaultAndNoAntialiasDrawsTheExactPicture) {
  const vtk::Image smooth = render("car.phs", {});
  const vtk::Image exact = render("car.phs", {"--no-antialias"});
  EXPECT_EQ(smooth.width, exact.width);
  EXPECT_LE(distinctColours(exact), 12u);
  EXPECT_GE(distinctColours(smooth), 50u);
  EXPECT_EQ(render("car.phs", {"--antialias"}).rgb, smooth.rgb);
}

// ---- The pictures in the docs are what the commands printed beside them make

namespace {

fs::path sourceDir() {
  const char* dir = std::getenv("PHIGS_SOURCE_DIR");
  return dir ? fs::path(dir) : fs::path(PHIGS_TEST_SOURCE_DIR);
}

struct DocPicture {
  std::vector<std::string> args;  ///< as printed, without the leading "phigs"
  std::string image;              ///< the -o path, relative to the source directory
};

/// Every "`phigs render … -o docs/images/…`" and "`phigs graph … -o docs/images/…`" command in a markdown file.
std::vector<DocPicture> picturesIn(const fs::path& markdown) {
  std::ifstream in(markdown);
  std::vector<DocPicture> out;
  for (std::string line; std::getline(in, line);) {
    // `phigs render …` pictures and `phigs graph …` diagrams
    for (std::size_t at = line.find("`phigs "); at != std::string::npos; at = line.find("`phigs ", at + 1)) {
      if (line.compare(at, 14, "`phigs render ") != 0 && line.compare(at, 13, "`phigs graph ") != 0) continue;
      const std::size_t end = line.find('`', at + 1);
      std::istringstream words(line.substr(at + 1, end - at - 1));
      DocPicture p;
      std::string word;
      words >> word;  // phigs
      while (words >> word) p.args.push_back(word);
      for (std::size_t i = 0; i + 1 < p.args.size(); ++i)
        if (p.args[i] == "-o") p.image = p.args[i + 1];
      if (p.image.rfind("docs/images/", 0) == 0) out.push_back(p);
    }
  }
  return out;
}

/// A scratch directory that looks like the repository root (structures, tests and docs linked):
/// commands run as printed there, and what programs write (tour.phs's archive) stays there.
struct ScratchRoot {
  fs::path path = fs::temp_directory_path() / ("phigs_root_" + std::to_string(getpid()));
  fs::path saved = fs::current_path();
  ScratchRoot() {
    fs::remove_all(path);
    fs::create_directories(path);
    for (const char* dir : {"structures", "tests", "docs"}) fs::create_directory_symlink(sourceDir() / dir, path / dir);
    fs::current_path(path);
  }
  ~ScratchRoot() {
    fs::current_path(saved);
    fs::remove_all(path);
  }
};

/// Runs a documented command from a scratch root, writing its picture to `output` (relative to
/// that root: "docs/images/…" writes the source's file).
vtk::Image runDocumented(const DocPicture& p, const std::string& output) {
  ScratchRoot root;
  std::vector<std::string> args = p.args;
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "-o") args[i + 1] = output;
  const CliRun r = phigsCli(args);
  EXPECT_EQ(r.code, 0) << r.err;
  return vtk::readPng(fs::absolute(output).string());
}

bool updatingGoldens() {
  const char* update = std::getenv("PHIGS_UPDATE_GOLDEN");
  return update && std::string(update) == "1";
}

}  // namespace

/// The pictures of docs/vtk.md and the diagrams of docs/export.md.
std::vector<DocPicture> documentedPictures() {
  std::vector<DocPicture> pictures = picturesIn(sourceDir() / "docs/vtk.md");
  const std::vector<DocPicture> diagrams = picturesIn(sourceDir() / "docs/export.md");
  pictures.insert(pictures.end(), diagrams.begin(), diagrams.end());
  return pictures;
}

TEST(DocsPictures, EveryShippedProgramHasAPictureOnEachBackgroundMadeByItsDocumentedCommand) {
  const std::vector<DocPicture> pictures = documentedPictures();
  std::set<std::string> images, programs;
  for (const DocPicture& p : pictures) {
    images.insert(fs::path(p.image).filename().string());
    if (p.args.front() != "render") continue;  // a diagram is not a picture of what it draws
    const bool white = std::find(p.args.begin(), p.args.end(), "white") != p.args.end();
    for (const std::string& a : p.args)
      if (a.rfind("structures/", 0) == 0)
        programs.insert(fs::path(a).filename().string() + (white ? " white" : " black"));
  }
  for (const auto& entry : fs::directory_iterator(sourceDir() / "structures"))
    if (entry.path().extension() == ".phs") {
      const std::string name = entry.path().filename().string();
      if (!programs.contains(name + " black") && !programs.contains(name + " white")) {
        // Only a program that draws nothing (symbolic example 19.1: no primitives) has none.
        const ScratchRoot root;
        const CliRun r = phigsCli({"render", "--symbolic", entry.path().string(), "-o", "empty.png"});
        EXPECT_NE(r.err.find("the picture shows only the background"), std::string::npos) << name << " has no picture";
        continue;
      }
      EXPECT_TRUE(programs.contains(name + " black")) << entry.path();
      EXPECT_TRUE(programs.contains(name + " white")) << entry.path();
    }
  for (const auto& entry : fs::directory_iterator(sourceDir() / "docs/images"))
    EXPECT_TRUE(images.contains(entry.path().filename().string()))
        << entry.path() << " is made by no documented command";
  // The README's picture is one of them.
  std::ifstream readme(sourceDir() / "README.md");
  const std::string text((std::istreambuf_iterator<char>(readme)), std::istreambuf_iterator<char>());
  std::size_t shown = 0;
  for (const std::string& image : images) shown += text.find("docs/images/" + image) != std::string::npos;
  EXPECT_GE(shown, 1u);
}

TEST(DocsPictures, EachPictureInTheDocsIsWhatItsCommandMakes) {
  const std::vector<DocPicture> pictures = documentedPictures();
  ASSERT_GE(pictures.size(), 10u);
  const std::string scratch =
      (fs::temp_directory_path() / ("phigs_doc_" + std::to_string(getpid()) + ".png")).string();  // absolute
  for (const DocPicture& p : pictures) {
    SCOPED_TRACE(p.image);
    if (updatingGoldens()) {
      if (fs::path(p.image).extension() == ".svg") {
        ScratchRoot root;
        EXPECT_EQ(phigsCli(p.args).code, 0);
      } else {
        runDocumented(p, p.image);
      }
      continue;
    }
    if (fs::path(p.image).extension() == ".svg") {  // a vector picture: the same file, byte for byte
      const std::string svg = scratch + ".svg";
      {
        ScratchRoot root;
        std::vector<std::string> args = p.args;
        for (std::size_t i = 0; i + 1 < args.size(); ++i)
          if (args[i] == "-o") args[i + 1] = svg;
        const CliRun r = phigsCli(args);
        EXPECT_EQ(r.code, 0) << r.err;
      }
      const auto read = [](const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      };
      EXPECT_EQ(read(svg), read(sourceDir() / p.image)) << "regenerate: PHIGS_UPDATE_GOLDEN=1 ctest -R DocsPictures";
      fs::remove(svg);
      continue;
    }
    const vtk::Image actual = runDocumented(p, scratch);
    const vtk::Image expected = vtk::readPng((sourceDir() / p.image).string());
    const vtk::ImageDifference d = vtk::compare(actual, expected);
    const auto pixels = static_cast<std::size_t>(actual.width) * static_cast<std::size_t>(actual.height);
    EXPECT_TRUE(d.sameSize);
    EXPECT_LE(d.differingPixels, pixels / 500) << "regenerate: PHIGS_UPDATE_GOLDEN=1 ctest -R DocsPictures";
    EXPECT_LE(d.meanAbsoluteDifference, 0.5);
  }
  fs::remove(scratch);
}

TEST(DocsPictures, ShippedProgramsStandOutFromABlackAndAWhiteBackground) {
  // What "nearly vanishes" means, measured: the share of drawn pixels whose contrast with the
  // background is below 1.5 (WCAG ratio; dark grey 0.15 on black is 1.4). Aliased pictures,
  // so that only the programs' own colours count, not blends at edges.
  for (const auto& entry : fs::directory_iterator(sourceDir() / "structures")) {
    if (entry.path().extension() != ".phs") continue;
    for (const std::string background : {"black", "white"}) {
      SCOPED_TRACE(entry.path().filename().string() + " on " + background);
      const fs::path cwd = fs::current_path();
      fs::current_path(fs::temp_directory_path());  // tour.phs writes an archive file
      const vtk::Image image =
          render(entry.path().filename().string(), {"--no-antialias", "--symbolic", "--background", background});
      fs::current_path(cwd);
      const double b = background == "white" ? 1.0 : 0.0;
      const Colour bg{b, b, b};
      std::size_t drawn = 0, faint = 0;
      for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
        const Colour c{image.rgb[i] / 255.0, image.rgb[i + 1] / 255.0, image.rgb[i + 2] / 255.0};
        if (c == bg) continue;
        ++drawn;
        faint += contrastRatio(c, bg) < 1.5;
      }
      if (drawn == 0 && entry.path().stem() == "example_19_1") continue;  // symbolic: no primitives
      EXPECT_GT(drawn, 1000u);
      EXPECT_LT(static_cast<double>(faint), 0.01 * static_cast<double>(drawn)) << faint << " of " << drawn;
    }
  }
}

// ---- The README's commands work as printed

namespace {

/// The `phigs …` lines of the README's sh blocks, comments cut, split into words.
std::vector<std::vector<std::string>> readmeCommands() {
  std::ifstream in(sourceDir() / "README.md");
  std::vector<std::vector<std::string>> out;
  bool inShell = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      inShell = line == "```sh";
      continue;
    }
    if (!inShell || line.rfind("phigs ", 0) != 0) continue;
    if (const auto hash = line.find(" #"); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> args;
    for (std::string w; words >> w;) args.push_back(w);
    out.push_back(std::vector<std::string>(args.begin() + 1, args.end()));
  }
  return out;
}

}  // namespace

TEST(Readme, EveryPhigsCommandItPrintsRunsAsPrintedFromTheRepositoryRoot) {
  const auto commands = readmeCommands();
  ASSERT_GE(commands.size(), 8u);
  const ScratchRoot root;  // what the commands write stays out of the source
  std::size_t ran = 0;
  for (const auto& args : commands) {
    if (args.front() == "view") continue;  // a window until q: test_vtk_view runs it with keys
    std::string line = "phigs";
    for (const auto& a : args) line += " " + a;
    SCOPED_TRACE(line);
    const CliRun r = phigsCli(args);
    EXPECT_EQ(r.code, 0) << r.err;
    ++ran;
  }
  EXPECT_GE(ran, 8u);
}

// ---- phigs animate: frames and movies

TEST(AnimateCommand, WritesOneFramePerStepEachTheRenderAtItsTime) {
  const fs::path dir = fs::temp_directory_path() / ("phigs_animate_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const CliRun r =
      phigsCli({"animate", structures("bouncing_ball.phs"), "--fps", "5", "--no-antialias", "-o", dir.string() + "/"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("phigs animate: 11 frames, 0 to 2 s at 5 frames a second"), std::string::npos) << r.out;
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) count += entry.path().extension() == ".png";
  EXPECT_EQ(count, 11u);  // 0, 0.2, …, 2 s: the natural duration of its 2-second clock
  const vtk::Image first = vtk::readPng((dir / "frame_00000.png").string());
  const vtk::Image contact = vtk::readPng((dir / "frame_00003.png").string());  // 0.6 s
  const vtk::Image still = render("bouncing_ball.phs", {"--time", "0.6", "--no-antialias"});
  EXPECT_EQ(vtk::compare(contact, still, 0).differingPixels, 0u);
  EXPECT_GT(vtk::compare(first, contact).differingPixels, 1000u);
  fs::remove_all(dir);
}

TEST(AnimateCommand, WritesAnOggTheoraMovie) {
  const std::string movie = (fs::temp_directory_path() / ("phigs_movie_" + std::to_string(getpid()) + ".ogv")).string();
  const CliRun r = phigsCli({"animate", structures("euler_vs_slerp.phs"), "--duration", "1", "--fps", "10", "--size",
                             "320x240", "-o", movie});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("11 frames, 0 to 1 s at 10 frames a second, in " + movie), std::string::npos) << r.out;
  std::ifstream in(movie, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 2000u);
  EXPECT_EQ(bytes.substr(0, 4), "OggS");
  EXPECT_NE(bytes.substr(0, 64).find("theora"), std::string::npos);
  fs::remove(movie);
}

TEST(AnimateCommand, AMovieReplacesItsFileAsEveryOutputDoesAndAFailureLeavesItAsItWas) {
  // Through a temporary beside it that is renamed at the end (files::Replacement): the old
  // file's mode is kept; a read-only movie or a missing directory is refused with the reason,
  // and no temporary is left.
  const fs::path dir = fs::temp_directory_path() / ("phigs_movie_file_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string movie = (dir / "walk.ogv").string();
  { std::ofstream(movie) << "old"; }
  fs::permissions(movie, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  const std::vector<std::string> args = {
      "animate", structures("bouncing_ball.phs"), "--duration", "0.2", "--fps", "10", "--size", "160x120", "-o"};
  auto run = [&](const std::string& out) {
    std::vector<std::string> a = args;
    a.push_back(out);
    return phigsCli(a);
  };
  const CliRun written = run(movie);
  ASSERT_EQ(written.code, 0) << written.err;
  EXPECT_EQ(fs::status(movie).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  std::ifstream in(movie, std::ios::binary);
  std::string head(4, '\0');
  in.read(head.data(), 4);
  EXPECT_EQ(head, "OggS");

  fs::permissions(movie, fs::perms::owner_read);
  const auto size = fs::file_size(movie);
  const CliRun readOnly = run(movie);
  EXPECT_EQ(readOnly.code, cli::exitIoError);
  EXPECT_NE(readOnly.err.find("cannot write '" + movie + "': Permission denied (the file is read-only)"),
            std::string::npos)
      << readOnly.err;
  EXPECT_EQ(fs::file_size(movie), size);

  const CliRun missing = run((dir / "no" / "walk.ogv").string());
  EXPECT_EQ(missing.code, cli::exitIoError);
  EXPECT_NE(missing.err.find("cannot create a temporary file in"), std::string::npos) << missing.err;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);  // the movie alone: no temporary left
  fs::permissions(movie, fs::perms::owner_all);
  fs::remove_all(dir);
}

TEST(AnimateCommand, RefusesWhatItCannotAnimateWithTheReason) {
  const std::string dir =
      (fs::temp_directory_path() / ("phigs_animate_refused_" + std::to_string(getpid()))).string() + "/";
  const CliRun still = phigsCli({"animate", structures("car.phs"), "-o", dir});
  EXPECT_EQ(still.code, 3);
  EXPECT_NE(still.err.find("the program defines no animation"), std::string::npos) << still.err;
  const CliRun loops = phigsCli({"animate", structures("euler_vs_slerp.phs"), "-o", dir});  // its clock loops
  EXPECT_EQ(loops.code, 2);
  EXPECT_NE(loops.err.find("give --duration"), std::string::npos) << loops.err;
  const CliRun mp4 = phigsCli({"animate", structures("bouncing_ball.phs"), "-o", "movie.mp4"});
  EXPECT_EQ(mp4.code, 2);
  EXPECT_NE(mp4.err.find("a movie file ending in .ogv"), std::string::npos) << mp4.err;
  const CliRun fps = phigsCli({"animate", structures("bouncing_ball.phs"), "--fps", "0", "-o", dir});
  EXPECT_EQ(fps.code, 2);
  EXPECT_FALSE(fs::exists(dir));  // nothing written by a refused command
}

TEST(AnimateCommand, TheSameTimeGivesTheSameBytes) {
  // The network at T is a function of the program and T: two renders, and a render after the
  // program's own frames elsewhere in time, write identical files.
  const std::string a = (fs::temp_directory_path() / ("phigs_same_a_" + std::to_string(getpid()) + ".png")).string();
  const std::string b = (fs::temp_directory_path() / ("phigs_same_b_" + std::to_string(getpid()) + ".png")).string();
  ASSERT_EQ(phigsCli({"render", structures("luxo.phs"), "--time", "1.3", "-o", a}).code, 0);
  ASSERT_EQ(phigsCli({"render", structures("luxo.phs"), "--time", "1.3", "-o", b}).code, 0);
  const auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_FALSE(bytes(a).empty());
  EXPECT_EQ(bytes(a), bytes(b));
  fs::remove(a);
  fs::remove(b);
}

TEST(GraphCommand, ThePngDiagramShowsEveryStructureOnWhite) {
  const std::string png = (fs::temp_directory_path() / ("phigs_graph_" + std::to_string(getpid()) + ".png")).string();
  ASSERT_EQ(phigsCli({"graph", structures("human_body.phs"), "-o", png}).code, 0);
  const vtk::Image image = vtk::readPng(png);
  std::size_t white = 0, dark = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    const int sum = image.rgb[i] + image.rgb[i + 1] + image.rgb[i + 2];
    white += sum == 3 * 255;
    dark += sum < 3 * 80;
  }
  const auto pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  EXPECT_GT(image.width, 300);    // 12 structures side by side and below each other
  EXPECT_GT(white, pixels / 2);   // a white page
  EXPECT_GT(dark, pixels / 100);  // with boxes, arrows and text on it
  fs::remove(png);
}
