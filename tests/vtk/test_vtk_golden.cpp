// Golden images: whole pictures compared with stored PNGs (MSAA off; a tolerance absorbs
// rasteriser differences between Mesa versions). PHIGS_UPDATE_GOLDEN=1 rewrites the files,
// to be reviewed with an image viewer before committing. The pictures of the shipped structure
// programs in docs/images are checked by test_vtk_cli (DocsPictures), through the command line.
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;
namespace fs = std::filesystem;

namespace {

fs::path sourceDir() {
  const char* dir = std::getenv("PHIGS_SOURCE_DIR");
  return dir ? fs::path(dir) : fs::path(PHIGS_TEST_SOURCE_DIR);
}

/// Compares with the golden PNG, or rewrites it when PHIGS_UPDATE_GOLDEN=1.
void expectGolden(const Image& image, const fs::path& golden) {
  const char* update = std::getenv("PHIGS_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    fs::create_directories(golden.parent_path());
    ASSERT_EQ(writePng(image, golden.string()), "");
    return;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; run with PHIGS_UPDATE_GOLDEN=1";
  const Image expected = readPng(golden.string());
  const ImageDifference d = compare(image, expected);
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const std::string actual = golden.stem().string() + ".actual.png";
  const bool ok = d.sameSize && d.differingPixels <= pixels / 500 && d.meanAbsoluteDifference <= 0.5;
  if (!ok) writePng(image, actual);
  EXPECT_TRUE(d.sameSize) << golden;
  EXPECT_LE(d.differingPixels, pixels / 500) << golden << " (this run's picture: " << actual << ")";
  EXPECT_LE(d.meanAbsoluteDifference, 0.5) << golden;
}

/// Runs a structure program with vtk-offscreen as the default (and trace) type and returns
/// the picture of the first VTK workstation it opened.
Image renderProgram(const fs::path& file, Options options = {}) {
  Phigs phigs;
  registerWorkstationTypes(phigs, options);
  // The picture session draws "trace" workstations too: every shipped program gets a picture.
  phigs.registerWorkstationType("trace", [&phigs, options](WorkstationId id, const std::string&) {
    return std::make_unique<VtkWorkstation>(id, phigs, Mode::Offscreen, std::string(), options);
  });
  std::ostringstream out, diagnostics;
  script::ScriptOptions scriptOptions;
  scriptOptions.defaultWorkstationType = offscreenType;
  scriptOptions.symbolic = true;  // symbolic programs (example_19_1.phs) draw with identities
  script::Interpreter interpreter(phigs, scriptOptions, {}, out, diagnostics);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const script::SourceFile source{file.filename().string(), text.str()};
  interpreter.run(script::parse(source));
  EXPECT_EQ(diagnostics.str(), "") << file;
  for (WorkstationId id : phigs.inquireOpenWorkstations())
    if (auto* ws = dynamic_cast<VtkWorkstation*>(phigs.workstation(id))) {
      phigs.updateWorkstation(id);
      return ws->capture();
    }
  ADD_FAILURE() << file << " opened no VTK workstation";
  return {};
}

}  // namespace

TEST(VtkGolden, ShowcaseOfEveryPrimitiveAndAttributeMatchesItsGoldenImage) {
  Session s;
  s.open();
  s.phigs.setColourRepresentation(W1, 0, {0.1, 0.1, 0.15});
  s.structure(1, [](Phigs& ph) {
    for (int type = 1; type <= 4; ++type) {  // linetypes, two widths
      ph.setLinetype(type);
      ph.setPolylineColourIndex(1 + type);
      ph.setLinewidthScaleFactor(type == 4 ? 3 : 1);
      ph.polyline({{0.05, 0.95 - 0.05 * type}, {0.45, 0.95 - 0.05 * type}});
    }
    ph.setMarkerSizeScaleFactor(2);
    for (int type = 1; type <= 5; ++type) {
      ph.setMarkerType(type);
      ph.setPolymarkerColourIndex(type);
      ph.polymarker({{0.55 + 0.08 * (type - 1), 0.85}});
    }
    ph.setInteriorColourIndex(2);
    ph.setEdgeColourIndex(5);
    ph.setInteriorStyle(InteriorStyle::Hollow);
    ph.fillArea(square(0.05, 0.45, 0.25, 0.65));
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setEdgeFlag(EdgeFlag::On);
    ph.setEdgewidthScaleFactor(2);
    ph.fillArea({{0.3, 0.45}, {0.5, 0.45}, {0.5, 0.65}, {0.4, 0.55}, {0.3, 0.65}});  // concave
    ph.setInteriorColourIndex(3);
    ph.setEdgetype(2);
    ph.fillAreaSet({square(0.55, 0.45, 0.95, 0.7), square(0.65, 0.5, 0.85, 0.65)});  // holed
    ph.setInteriorStyle(InteriorStyle::Empty);
    ph.setEdgetype(1);
    ph.setEdgeColourIndex(4);
    ph.fillArea3({{0.1, 0.1, 0.5}, {0.4, 0.1, 0.1}, {0.25, 0.35, 0.9}});
    ph.setTextColourIndex(1);
    ph.setCharacterHeight(0.05);
    ph.text({0.5, 0.25}, "PHIGS 9592");
    ph.setCharacterUpVector({-1, 1});
    ph.setTextColourIndex(5);
    ph.text({0.5, 0.08}, "up");
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  expectGolden(image, sourceDir() / "tests/vtk/golden/showcase.png");
}

TEST(VtkGolden, Example191NumericPutsStructure6sSquareWhereItsCompositeSays) {
  const Image image = renderProgram(sourceDir() / "structures/example_19_1_numeric.phs");
  ASSERT_EQ(image.width, 600);
  // Structure 6: C = G61·L61 = T(0.15, 0.15, 0.5)·S(0.1)·Rz(45°): a diamond around (0.15, 0.15)
  // reaching 0.0707 along the axes, in colour 4 = (0.25, 0.45, 0.95).
  const Rgb colour4{64, 115, 242};
  EXPECT_EQ(at(image, 0.15, 0.15), colour4);
  EXPECT_EQ(at(image, 0.15 + 0.065, 0.15), colour4);
  EXPECT_NE(at(image, 0.15 + 0.06, 0.15 + 0.06), colour4);  // outside the diamond's edge
  EXPECT_NE(at(image, 0.15 + 0.076, 0.15), colour4);
}
