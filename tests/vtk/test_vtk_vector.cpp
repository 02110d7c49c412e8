// Vector output (SVG, PDF, EPS): content checked with the tools a reader would use (xmllint,
// pdftotext, ghostscript) and pictures rasterised by rsvg-convert, pdftoppm and ghostscript
// compared with the aliased PNG of the same workstation.
#include <phigs/vtk/vector_output.hpp>

#include "vtk_test_support.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <regex>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

constexpr int size = 400;
const std::string slovak = "Príklad 19.1: štruktúra";

/// A scratch directory removed at the end of the test.
struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("phigs_vector_" + std::to_string(getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {  // PHIGS_KEEP_TEST_FILES=1 keeps the files (and their rasterisations) to look at
    if (!std::getenv("PHIGS_KEEP_TEST_FILES")) fs::remove_all(dir);
  }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// Runs a shell command; its standard output (fails the test when it exits non-zero).
std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return out;
  }
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << command << "\n" << out;
  return out;
}

/// The picture of a vector file as its usual viewer rasterises it, 1 pt = 1 px.
Image rasterise(const std::string& path) {
  const std::string png = path + ".png";
  switch (*vectorFormatOf(path)) {
    case VectorFormat::Svg:
      run("rsvg-convert -o '" + png + "' '" + path + "'");
      break;
    case VectorFormat::Pdf:
      run("pdftoppm -r 72 -png -singlefile '" + path + "' '" + path + "'");
      break;
    case VectorFormat::Eps:
      run("gs -q -dSAFER -dBATCH -dNOPAUSE -dEPSCrop -r72 -dGraphicsAlphaBits=4 -dTextAlphaBits=4 -sDEVICE=png16m "
          "-sOutputFile='" +
          png + "' '" + path + "'");
      break;
  }
  return readPng(png);
}

bool near(const Rgb& a, const Rgb& b, int tolerance = 60) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[static_cast<std::size_t>(c)]) - int(b[static_cast<std::size_t>(c)])) > tolerance) return false;
  return true;
}

/// Pixels where the rasterised vectors disagree with the aliased PNG, among the pixels whose
/// 5 x 5 neighbourhood in the PNG is one colour (edges are antialiased in one and not the other).
int interiorMismatches(const Image& png, const Image& raster) {
  if (png.width != raster.width || png.height != raster.height) return -1;
  int n = 0;
  for (int y = 2; y + 2 < png.height; ++y)
    for (int x = 2; x + 2 < png.width; ++x) {
      bool uniform = true;
      for (int dy = -2; dy <= 2 && uniform; ++dy)
        for (int dx = -2; dx <= 2 && uniform; ++dx) uniform = png.at(x + dx, y + dy) == png.at(x, y);
      if (uniform && !near(png.at(x, y), raster.at(x, y))) ++n;
    }
  return n;
}

/// The NPC of the centre of pixel i.
double pixel(int i) { return (i + 0.5) / size; }

const auto star = pentagram(0.5, 0.55, 0.3);

/// The test scene. Structure 1 (priority 0.2, posted last): a SOLID red pentagram, a dashed
/// yellow 3-px polyline on row 20, blue plus markers, a green 3-px polyline on row 60 in view 1
/// (clipped at x = 0.7), white text; structure 2 (priority 0.9, posted first): a blue square
/// over the pentagram's right arm.
void testScene(Session& s, const std::string& text = slovak) {
  ViewRepresentation3 clipped;
  clipped.clipLimits = {0.0, 0.7, 0.0, 1.0, 0.0, 1.0};
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, clipped), ErrorCode::None);
  s.structure(1, [&](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea(star);
    ph.setLinetype(2);
    ph.setLinewidthScaleFactor(3);
    ph.setPolylineColourIndex(5);
    ph.polyline({{pixel(20), pixel(20)}, {pixel(380), pixel(20)}});
    ph.setMarkerType(2);
    ph.setMarkerSizeScaleFactor(3);
    ph.setPolymarkerColourIndex(4);
    ph.polymarker({{pixel(40), pixel(120)}, {pixel(360), pixel(120)}});
    ph.setViewIndex(1);
    ph.setLinetype(1);
    ph.setPolylineColourIndex(3);
    ph.polyline({{pixel(20), pixel(60)}, {pixel(380), pixel(60)}});
    ph.setViewIndex(0);
    ph.setTextColourIndex(1);
    ph.setCharacterHeight(0.04);
    ph.text({0.05, 0.92}, text);
  });
  s.structure(2, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(4);
    ph.fillArea(square(0.62, 0.5, 0.75, 0.64));
  });
  s.phigs.postStructure(W1, StructureId{2}, 0.9);
  s.phigs.postStructure(W1, StructureId{1}, 0.2);
}

Options small() {
  Options o;
  o.width = o.height = size;
  return o;
}

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(VectorOutput, FormatIsChosenByTheExtensionInAnyCase) {
  EXPECT_EQ(vectorFormatOf("a.svg"), VectorFormat::Svg);
  EXPECT_EQ(vectorFormatOf("dir.x/A.PDF"), VectorFormat::Pdf);
  EXPECT_EQ(vectorFormatOf("b.Eps"), VectorFormat::Eps);
  EXPECT_EQ(vectorFormatOf("b.png"), std::nullopt);
  EXPECT_EQ(vectorFormatOf("dir.svg/picture"), std::nullopt);
  EXPECT_EQ(vectorFormatOf("svg"), std::nullopt);
}

TEST(VectorOutput, SvgIsWellFormedAndHoldsTheTextAsEscapedUtf8) {
  Scratch dir;
  Session s(small());
  s.open();
  testScene(s, slovak + " <&>\"'");
  const std::string svg = dir / "scene.svg";
  VectorStats stats;
  ASSERT_EQ(s.ws().writeVector(svg, &stats), "");
  run("xmllint --noout '" + svg + "'");
  const std::string content = readAll(svg);
  EXPECT_EQ(stats.bytes, content.size());
  EXPECT_EQ(occurrences(content, "<text "), 1);
  EXPECT_NE(content.find("&lt;</tspan><tspan"), std::string::npos);
  EXPECT_NE(content.find("&amp;"), std::string::npos);
  EXPECT_NE(content.find("font-family=\"DejaVu Sans\""), std::string::npos);
  // The string as an SVG reader sees it: the text content of the <text> element.
  EXPECT_EQ(run("xmllint --xpath \"string(//*[local-name()='text'])\" '" + svg + "'"), slovak + " <&>\"'\n");
}

TEST(VectorOutput, PdfAndEpsTextIsExtractableUnicode) {
  Scratch dir;
  Session s(small());
  s.open();
  testScene(s);
  const std::string pdf = dir / "scene.pdf", eps = dir / "scene.eps";
  ASSERT_EQ(s.ws().writeVector(pdf), "");
  ASSERT_EQ(s.ws().writeVector(eps), "");
  EXPECT_EQ(run("pdftotext -layout '" + pdf + "' -"), slovak + "\n\f");
  EXPECT_NE(run("pdfinfo '" + pdf + "'").find(" 400 x 400 pts"), std::string::npos);  // 1 px = 1 pt
  // The DejaVu subset is embedded (cairo names a subset "ABCDEF+DejaVuSans"), not referenced.
  const std::string fonts = run("pdffonts '" + pdf + "'");
  EXPECT_NE(fonts.find("+DejaVuSans "), std::string::npos) << fonts;
  EXPECT_NE(fonts.find(" yes yes "), std::string::npos) << fonts;  // emb sub
  const std::string text = run("gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=txtwrite -sOutputFile=- '" + eps + "'");
  EXPECT_NE(text.find(slovak), std::string::npos) << text;
}

TEST(VectorOutput, RasterisedSvgPdfAndEpsAgreeWithTheAliasedPng) {
  Scratch dir;
  Session s(small());
  s.open();
  testScene(s);
  const Image png = s.show();
  // The PNG is what the samples say (so agreeing with it means something).
  const auto sampleAt = [](const Image& image, int x, int y) { return image.at(x, y); };
  const Point2 hole(0.5, 0.55), arm(0.5, 0.75), covered(0.68, 0.62);
  ASSERT_FALSE(insideOddEven({star}, hole));
  ASSERT_TRUE(insideOddEven({star}, arm));
  ASSERT_TRUE(insideOddEven({star}, covered));
  EXPECT_EQ(at(png, hole.x, hole.y), black);  // the odd-even rule leaves the centre empty
  EXPECT_EQ(at(png, arm.x, arm.y), red);
  EXPECT_EQ(at(png, covered.x, covered.y), blue);  // the higher priority covers
  EXPECT_EQ(sampleAt(png, 30, 20), yellow);        // in a dash
  EXPECT_EQ(sampleAt(png, 36, 20), black);         // the gap after it (dashes 12 on, 6 off)
  EXPECT_EQ(sampleAt(png, 100, 60), green);
  EXPECT_EQ(sampleAt(png, 300, 60), black);  // clipped by view 1 at x = 0.7
  EXPECT_EQ(sampleAt(png, 46, 120), blue);   // a plus marker's arm
  for (const std::string name : {"scene.svg", "scene.pdf", "scene.eps"}) {
    SCOPED_TRACE(name);
    const std::string path = dir / name;
    ASSERT_EQ(s.ws().writeVector(path), "");
    const Image raster = rasterise(path);
    ASSERT_EQ(raster.width, size);
    ASSERT_EQ(raster.height, size);
    EXPECT_TRUE(near(at(raster, hole.x, hole.y), black));
    EXPECT_TRUE(near(at(raster, arm.x, arm.y), red));
    EXPECT_TRUE(near(at(raster, covered.x, covered.y), blue));
    EXPECT_TRUE(near(sampleAt(raster, 30, 20), yellow));
    EXPECT_TRUE(near(sampleAt(raster, 36, 20), black));
    EXPECT_TRUE(near(sampleAt(raster, 100, 60), green));
    EXPECT_TRUE(near(sampleAt(raster, 300, 60), black));
    EXPECT_TRUE(near(sampleAt(raster, 46, 120), blue));
    EXPECT_EQ(interiorMismatches(png, raster), 0);
  }
}

TEST(VectorOutput, OnePathPerPrimitiveAndTheAreaAsOneEvenOddContour) {
  Scratch dir;
  Session s(small());
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea(star);                                                             // 1
    ph.fillAreaSet({square(0.1, 0.1, 0.3, 0.3), square(0.15, 0.15, 0.25, 0.25)});  // 2: a holed square
    ph.setLinetype(2);
    ph.polyline({{0.1, 0.05}, {0.9, 0.05}, {0.9, 0.4}});  // 3: dashed, many dashes
    ph.setLinetype(1);
    ph.polyline({{0.1, 0.45}, {0.9, 0.45}});  // 4
    ph.setMarkerType(3);
    ph.polymarker({{0.2, 0.6}, {0.4, 0.6}, {0.6, 0.6}});  // 5: three asterisks
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const std::string svg = dir / "p.svg";
  VectorStats stats;
  ASSERT_EQ(s.ws().writeVector(svg, &stats), "");
  const std::string content = readAll(svg);
  EXPECT_EQ(occurrences(content, "<path "), 5);
  EXPECT_EQ(stats.areas, 2u);
  EXPECT_EQ(stats.strokes, 3u);
  EXPECT_EQ(occurrences(content, "fill-rule=\"evenodd\""), 2);
  // The pentagram is its five vertices, not triangles; the holed square two contours.
  const std::smatch first = [&] {
    std::smatch m;
    std::regex_search(content, m, std::regex("<path d=\"([^\"]*)\" fill=\"#ff0000\" fill-rule=\"evenodd\""));
    return m;
  }();
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(occurrences(first[1].str(), "M"), 1);
  EXPECT_EQ(occurrences(first[1].str(), "L"), 4);
  for (const std::string name : {"p.pdf", "p.eps"}) {
    VectorStats counted;
    ASSERT_EQ(s.ws().writeVector(dir / name, &counted), "");
    EXPECT_EQ(counted.areas, 2u) << name;
    EXPECT_EQ(counted.strokes, 3u) << name;
  }
}

TEST(VectorOutput, FartherPrimitivesAreDrawnFirstAndTiesInTraversalOrder) {
  Scratch dir;
  Session s(small());
  s.open();
  s.depthSorted(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);  // red, near (NPC z 0.8), traversed first
    ph.fillArea3({{0.1, 0.1, 0.8}, {0.6, 0.1, 0.8}, {0.6, 0.6, 0.8}, {0.1, 0.6, 0.8}});
    ph.setInteriorColourIndex(3);  // green, far (z 0.2), traversed second
    ph.fillArea3({{0.4, 0.4, 0.2}, {0.9, 0.4, 0.2}, {0.9, 0.9, 0.2}, {0.4, 0.9, 0.2}});
    ph.setInteriorColourIndex(4);  // blue and yellow at the same depth: the later one on top
    ph.fillArea(square(0.05, 0.7, 0.25, 0.9));
    ph.setInteriorColourIndex(5);
    ph.fillArea(square(0.15, 0.75, 0.3, 0.95));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image png = s.show();
  ASSERT_EQ(at(png, 0.5, 0.5), red);  // the depth test: red is nearer
  ASSERT_EQ(at(png, 0.2, 0.8), yellow);
  const std::string pdf = dir / "d.pdf", svg = dir / "d.svg";
  ASSERT_EQ(s.ws().writeVector(pdf), "");
  ASSERT_EQ(s.ws().writeVector(svg), "");
  const std::string content = readAll(svg);
  EXPECT_LT(content.find("#00ff00"), content.find("#ff0000"));  // far green first
  EXPECT_LT(content.find("#0000ff"), content.find("#ffff00"));
  for (const std::string& path : {pdf, svg}) {
    const Image raster = rasterise(path);
    EXPECT_TRUE(near(at(raster, 0.5, 0.5), red)) << path;
    EXPECT_TRUE(near(at(raster, 0.2, 0.8), yellow)) << path;
    EXPECT_EQ(interiorMismatches(png, raster), 0) << path;
  }
}

TEST(VectorOutput, AnAreaCutByTheFrontPlaneUnderPerspectiveMatchesThePng) {
  Scratch dir;
  Session s(small());
  s.open();
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, perspectiveView()), ErrorCode::None);
  s.structure(1, [](Phigs& ph) {
    ph.setViewIndex(1);
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    // A pentagram tilted so that its top reaches in front of the front plane (z = 1.9).
    std::vector<Point3> tilted;
    for (const Point2& p : pentagram(0, 0, 0.9)) tilted.emplace_back(p.x, p.y - 0.3, 1.0 + 1.5 * p.y);
    ph.fillArea3(tilted);
    ph.setPolylineColourIndex(3);
    ph.setLinewidthScaleFactor(3);
    ph.polyline3({{-0.8, -0.8, 0}, {0.8, -0.8, 2.5}});  // reaches behind the eye
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image png = s.show();
  ASSERT_GT(count(png, red), 1000);
  const std::string pdf = dir / "f.pdf";
  VectorStats stats;
  ASSERT_EQ(s.ws().writeVector(pdf, &stats), "");
  EXPECT_EQ(stats.areas, 1u);
  EXPECT_EQ(interiorMismatches(png, rasterise(pdf)), 0);
}

TEST(VectorOutput, TextUnderPerspectiveIsTextPerGlyphInItsLocalAffineTransformation) {
  Scratch dir;
  Session s(small());
  s.open();
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, perspectiveView()), ErrorCode::None);
  s.structure(1, [](Phigs& ph) {
    ph.setViewIndex(1);
    ph.setTextColourIndex(1);
    ph.setCharacterHeight(0.25);
    ph.setTextPrecision(TextPrecision::Stroke);
    // Receding to the right: each glyph has its own scale.
    ph.text3({-0.4, -0.2, 1.0}, {Vector3(1, 0, -1), Vector3(0, 1, 0)}, "HHHH");
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image png = s.show();
  ASSERT_GT(count(png, white), 500);
  ASSERT_EQ(writePng(png, dir / "t.png"), "");  // to look at, with PHIGS_KEEP_TEST_FILES=1
  const std::string svg = dir / "t.svg", pdf = dir / "t.pdf";
  VectorStats stats;
  ASSERT_EQ(s.ws().writeVector(svg, &stats), "");
  EXPECT_EQ(stats.texts, 4u);  // one run per glyph
  ASSERT_EQ(s.ws().writeVector(pdf), "");
  // Runs of different sizes and baselines: a reader gets the characters, maybe on several lines.
  std::string extracted = run("pdftotext '" + pdf + "' -");
  std::erase_if(extracted, [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
  EXPECT_EQ(extracted, "HHHH");
  // Each glyph is the affine approximation at the centre of its body, not the exact perspective
  // image: under this strong perspective (the first glyph is 20 % larger on its near side than
  // on its far side) the ink is as much, and within 4 px of the PNG's on 60 to 90 px glyphs
  // (measured: centroid 3 px, bottom edge 4 px; the approximation at the glyph's origin was off
  // by 12 px at the top).
  const InkBox exact = inkBox(png, white);
  for (const std::string& path : {svg, pdf}) {
    const Image raster = rasterise(path);
    InkBox approximated;
    double sx = 0, sy = 0, ex = 0, ey = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        if (raster.at(x, y)[0] > 128) {
          ++approximated.pixels;
          sx += x, sy += y;
          approximated.x0 = std::min(approximated.x0, x), approximated.x1 = std::max(approximated.x1, x);
          approximated.y0 = std::min(approximated.y0, y), approximated.y1 = std::max(approximated.y1, y);
        }
        if (png.at(x, y) == white) ex += x, ey += y;
      }
    SCOPED_TRACE(path);
    EXPECT_NEAR(approximated.pixels, exact.pixels, 0.1 * exact.pixels);
    EXPECT_NEAR(sx / approximated.pixels, ex / exact.pixels, 4.0);
    EXPECT_NEAR(sy / approximated.pixels, ey / exact.pixels, 4.0);
    EXPECT_NEAR(approximated.x0, exact.x0, 5);
    EXPECT_NEAR(approximated.x1, exact.x1, 5);
    EXPECT_NEAR(approximated.y0, exact.y0, 5);
    EXPECT_NEAR(approximated.y1, exact.y1, 5);
  }
}

TEST(VectorOutput, TheClipBoxDepthLimitsClipAsInThePng) {
  Scratch dir;
  Session s(small());
  s.open();
  ViewRepresentation3 view;
  view.clipLimits = {0.0, 1.0, 0.0, 1.0, 0.4, 0.9};  // back at NPC z 0.4, front at 0.9
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, view), ErrorCode::None);
  s.depthSorted(1, [](Phigs& ph) {
    ph.setViewIndex(1);
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);  // from z 0 on the left to z 1 on the right: its middle stays
    ph.fillArea3({{0.1, 0.1, 0.0}, {0.9, 0.1, 1.0}, {0.9, 0.5, 1.0}, {0.1, 0.5, 0.0}});
    ph.setInteriorColourIndex(3);  // wholly behind the back plane
    ph.fillArea3({{0.1, 0.6, 0.2}, {0.4, 0.6, 0.2}, {0.4, 0.9, 0.2}, {0.1, 0.9, 0.2}});
    ph.setPolylineColourIndex(4);
    ph.setLinewidthScaleFactor(3);
    ph.polyline3({{pixel(200), pixel(240), 0.0}, {pixel(200), pixel(360), 0.0}});  // z 0: clipped away
    ph.polyline3({{pixel(40), pixel(300), 0.0}, {pixel(360), pixel(300), 1.0}});   // z 0 to 1: its middle
    ph.setTextColourIndex(1);
    ph.setTextPrecision(TextPrecision::Stroke);
    ph.text({0.1, 0.95}, "behind");  // z 0: clipped away
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image png = s.show();
  ASSERT_EQ(at(png, 0.15, 0.3), black);
  ASSERT_EQ(at(png, 0.5, 0.3), red);
  ASSERT_EQ(at(png, 0.95, 0.3), black);
  ASSERT_EQ(count(png, green), 0);
  ASSERT_EQ(count(png, white), 0);
  ASSERT_EQ(png.at(200, 300), blue);
  ASSERT_EQ(png.at(60, 300), black);
  for (const std::string name : {"z.svg", "z.pdf"}) {
    ASSERT_EQ(s.ws().writeVector(dir / name), "");
    EXPECT_EQ(interiorMismatches(png, rasterise(dir / name)), 0) << name;
  }
  EXPECT_EQ(readAll(dir / "z.svg").find("#00ff00"), std::string::npos);
  EXPECT_EQ(readAll(dir / "z.svg").find("<text"), std::string::npos);
}

TEST(VectorOutput, PaintersOrderDrawsInterpenetratingAreasWholeOneOverTheOther) {
  // The limit of painter's order (docs/vtk.md): the PNG's depth buffer splits two areas that
  // pass through each other; the vector file draws the later of two equally deep ones on top.
  Scratch dir;
  Session s(small());
  s.open();
  s.depthSorted(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);  // red: far on the left, near on the right
    ph.fillArea3({{0.2, 0.2, 0.2}, {0.8, 0.2, 0.8}, {0.8, 0.8, 0.8}, {0.2, 0.8, 0.2}});
    ph.setInteriorColourIndex(3);  // green: near on the left, far on the right
    ph.fillArea3({{0.2, 0.2, 0.8}, {0.8, 0.2, 0.2}, {0.8, 0.8, 0.2}, {0.2, 0.8, 0.8}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image png = s.show();
  EXPECT_EQ(at(png, 0.3, 0.5), green);
  EXPECT_EQ(at(png, 0.7, 0.5), red);
  const std::string pdf = dir / "i.pdf";
  ASSERT_EQ(s.ws().writeVector(pdf), "");
  const Image raster = rasterise(pdf);
  EXPECT_TRUE(near(at(raster, 0.3, 0.5), green));
  EXPECT_TRUE(near(at(raster, 0.7, 0.5), green));
}

TEST(VectorOutput, IsTheDisplaySurfaceWhateverTheCamera) {
  Scratch dir;
  Session s(small());
  s.open();
  testScene(s);
  s.show();
  ASSERT_EQ(s.ws().writeVector(dir / "before.svg"), "");
  s.ws().rotateCamera(30, 20);
  s.ws().zoomCamera(2);
  s.show();
  ASSERT_EQ(s.ws().writeVector(dir / "after.svg"), "");
  EXPECT_EQ(readAll(dir / "before.svg"), readAll(dir / "after.svg"));
}

TEST(VectorOutput, AnOffscreenWorkstationWhoseConnectionNamesAVectorFileWritesItAtEachUpdate) {
  Scratch dir;
  Session s;
  const std::string pdf = dir / "hardcopy.pdf";
  s.open(W1, pdf + "@300x200");
  testScene(s);
  s.phigs.updateWorkstation(W1);
  EXPECT_EQ(s.ws().lastError(), "");
  EXPECT_EQ(readAll(pdf).substr(0, 5), "%PDF-");
  EXPECT_NE(run("pdfinfo '" + pdf + "'").find(" 300 x 200 pts"), std::string::npos);
  EXPECT_EQ(run("pdftotext '" + pdf + "' -").substr(0, slovak.size()), slovak);
}

TEST(VectorOutput, RefusesAnotherExtensionAndReportsAnUnwritablePath) {
  Session s(small());
  s.open();
  testScene(s);
  EXPECT_EQ(s.ws().writeVector("picture.png"),
            "cannot write 'picture.png': a vector file must end in .svg, .pdf or .eps");
  EXPECT_EQ(
      writeVector(s.ws(), "/nonexistent-dir/p.pdf"),
      "cannot write '/nonexistent-dir/p.pdf': cannot create a temporary file in '/nonexistent-dir': No such file or "
      "directory");
}

TEST(VectorOutput, TheBackgroundIsColourIndexZeroAsAFilledRectangle) {
  Scratch dir;
  Options o = small();
  o.background = Colour{1, 1, 1};
  Session s(o);
  s.open();
  const std::string svg = dir / "b.svg";
  ASSERT_EQ(s.ws().writeVector(svg), "");
  EXPECT_NE(readAll(svg).find("<rect width=\"400\" height=\"400\" fill=\"#ffffff\"/>"), std::string::npos);
  s.phigs.setColourRepresentation(W1, 0, {0, 0, 1});
  const std::string pdf = dir / "b.pdf";
  ASSERT_EQ(s.ws().writeVector(pdf), "");
  EXPECT_EQ(rasterise(pdf).at(200, 200), blue);
}
