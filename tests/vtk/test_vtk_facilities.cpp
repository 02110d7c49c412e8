// The VTK types' description table against what the workstation draws: every listed type draws
// differently, widths and sizes outside the listed range draw as the range's end, the predefined
// bundles are the tables a workstation opens with, and INQUIRE TEXT EXTENT's rectangle is where
// the text's ink is (600×600 pixels: pixel = NPC × 600).
#include "vtk_test_support.hpp"

#include <phigs/workstation_description.hpp>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

constexpr double px(int i) { return (i + 0.5) / 600.0; }

/// The picture of structure 1 built by `body` on a fresh offscreen workstation.
Image picture(const std::function<void(Phigs&)>& body) {
  Session s;
  s.open();
  s.structure(1, body);
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  return s.show();
}

/// True if no two pictures are equal.
bool allDiffer(const std::vector<Image>& images) {
  for (std::size_t i = 0; i < images.size(); ++i)
    for (std::size_t j = i + 1; j < images.size(); ++j)
      if (differingPixels(images[i], images[j]) == 0) return false;
  return true;
}

}  // namespace

TEST(VtkFacilities, EveryListedLinetypeAndEdgetypeDrawsDifferently) {
  Session s;
  const LineFacilities lines = s.phigs.inquirePolylineFacilities(offscreenType).value;
  ASSERT_EQ(lines.types, (std::vector<int>{1, 2, 3, 4}));
  std::vector<Image> images;
  for (int t : lines.types)
    images.push_back(picture([t](Phigs& ph) {
      ph.setLinetype(t);
      ph.polyline({{0.1, px(300)}, {0.9, px(300)}});
    }));
  EXPECT_TRUE(allDiffer(images));
  const LineFacilities edges = s.phigs.inquireEdgeFacilities(offscreenType).value;
  images.clear();
  for (int t : edges.types)
    images.push_back(picture([t](Phigs& ph) {
      ph.setInteriorStyle(InteriorStyle::Empty);
      ph.setEdgeFlag(EdgeFlag::On);
      ph.setEdgetype(t);
      ph.fillArea(square(px(100), px(100), px(500), px(500)));
    }));
  EXPECT_EQ(images.size(), 4u);
  EXPECT_TRUE(allDiffer(images));
}

TEST(VtkFacilities, WidthsOutsideTheListedRangeAreDrawnAtItsEnds) {
  Session s;
  const LineFacilities f = s.phigs.inquirePolylineFacilities(offscreenType).value;
  EXPECT_EQ(f.widths, 0);  // continuous
  // In DC, a pixel is 1/600 of the surface: nominal 1 px, from 1 px to 16 px.
  EXPECT_DOUBLE_EQ(f.nominalWidth * 600, 1.0);
  EXPECT_DOUBLE_EQ(f.minWidth * 600, 1.0);
  EXPECT_DOUBLE_EQ(f.maxWidth * 600, 16.0);
  const auto line = [](double scale) {
    return picture([scale](Phigs& ph) {
      ph.setLinewidthScaleFactor(scale);
      ph.polyline({{px(300), 0.1}, {px(300), 0.9}});
    });
  };
  const Image widest = line(f.maxWidth / f.nominalWidth), beyond = line(100);
  EXPECT_EQ(differingPixels(widest, beyond), 0);
  EXPECT_NEAR(count(widest, white, 0, 300, 599, 300), 16, 1);
  EXPECT_EQ(differingPixels(line(f.minWidth / f.nominalWidth), line(0.1)), 0);
  EXPECT_EQ(count(line(0.1), white, 0, 300, 599, 300), 1);
  const LineFacilities e = s.phigs.inquireEdgeFacilities(offscreenType).value;
  EXPECT_EQ(e.maxWidth, f.maxWidth);
  const auto edge = [](double scale) {
    return picture([scale](Phigs& ph) {
      ph.setInteriorStyle(InteriorStyle::Empty);
      ph.setEdgeFlag(EdgeFlag::On);
      ph.setEdgewidthScaleFactor(scale);
      ph.fillArea(square(px(100), px(100), px(500), px(500)));
    });
  };
  EXPECT_EQ(differingPixels(edge(e.maxWidth / e.nominalWidth), edge(50)), 0);
}

TEST(VtkFacilities, EveryListedMarkerTypeDrawsDifferentlyAndSizesAreClamped) {
  Session s;
  const PolymarkerFacilities f = s.phigs.inquirePolymarkerFacilities(offscreenType).value;
  ASSERT_EQ(f.types, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_DOUBLE_EQ(f.nominalSize * 600, 9.0);
  const auto marker = [](int type, double scale) {
    return picture([=](Phigs& ph) {
      ph.setMarkerType(type);
      ph.setMarkerSizeScaleFactor(scale);
      ph.polymarker({{px(300), px(300)}});
    });
  };
  std::vector<Image> images;
  for (int t : f.types) images.push_back(marker(t, 2));
  EXPECT_TRUE(allDiffer(images));
  EXPECT_EQ(differingPixels(marker(2, f.maxSize / f.nominalSize), marker(2, 1000)), 0);
  EXPECT_EQ(differingPixels(marker(2, f.minSize / f.nominalSize), marker(2, 0)), 0);
  EXPECT_GT(count(marker(2, 0), white), 0);  // the smallest size still shows
}

TEST(VtkFacilities, EveryListedHatchStyleAndFontDrawsDifferently) {
  Session s;
  const InteriorFacilities f = s.phigs.inquireInteriorFacilities(offscreenType).value;
  EXPECT_EQ(f.styles.size(), 5u);
  std::vector<Image> images;
  for (int h : f.hatchStyles)
    images.push_back(picture([h](Phigs& ph) {
      ph.setInteriorStyle(InteriorStyle::Hatch);
      ph.setInteriorStyleIndex(h);
      ph.fillArea(square(px(100), px(100), px(500), px(500)));
    }));
  EXPECT_EQ(images.size(), 6u);
  EXPECT_TRUE(allDiffer(images));
  images.clear();
  std::set<int> fonts;
  for (const TextFontPrecision& p : s.phigs.inquireTextFacilities(offscreenType).value.fontPrecisions)
    fonts.insert(p.font);
  for (int font : fonts)
    images.push_back(picture([font](Phigs& ph) {
      ph.setTextFont(font);
      ph.setCharacterHeight(0.1);
      ph.text({0.1, 0.5}, "Rag");
    }));
  EXPECT_EQ(images.size(), 3u);
  EXPECT_TRUE(allDiffer(images));
}

TEST(VtkFacilities, APredefinedBundleIsWhatAWorkstationOpensWith) {
  Session s;
  s.open();
  const BundleTables& t = s.ws().bundleTables();
  EXPECT_EQ(s.phigs.inquirePolylineFacilities(offscreenType).value.predefinedIndices,
            static_cast<int>(t.polyline.size()));
  for (const auto& [i, b] : t.polyline)
    EXPECT_EQ(s.phigs.inquirePredefinedPolylineRepresentation(offscreenType, i).value, b);
  for (const auto& [i, b] : t.interior)
    EXPECT_EQ(s.phigs.inquirePredefinedInteriorRepresentation(offscreenType, i).value, b);
  EXPECT_EQ(s.phigs.inquirePredefinedEdgeRepresentation(windowType, 3).value, t.edge.at(3));
}

namespace {

/// DejaVu Sans (font 1): the top line is 1901/1493 cap heights above the baseline, the bottom
/// line 483/1493 below it.
constexpr double top = 1901.0 / 1493, bottom = -483.0 / 1493;
constexpr double h = 0.1;

TextExtent extentOf(const std::string& text, TextPath path, TextAlignment alignment, double spacing = 0.0) {
  Session s;
  TextExtentRequest r;
  r.font = 1;
  r.height = h;
  r.spacing = spacing;
  r.path = path;
  r.alignment = alignment;
  r.text = text;
  const auto e = s.phigs.inquireTextExtent(offscreenType, r);
  EXPECT_EQ(e.error, ErrorCode::None);
  return e.value;
}

void expectNear(const TextExtent& e, Point2 lower, Point2 upper, Vector2 offset) {
  constexpr double eps = 1e-9;
  EXPECT_NEAR(e.lower.x, lower.x, eps);
  EXPECT_NEAR(e.lower.y, lower.y, eps);
  EXPECT_NEAR(e.upper.x, upper.x, eps);
  EXPECT_NEAR(e.upper.y, upper.y, eps);
  EXPECT_NEAR(e.concatenationOffset.x, offset.x, eps);
  EXPECT_NEAR(e.concatenationOffset.y, offset.y, eps);
}

using H = HorizontalAlignment;
using V = VerticalAlignment;

}  // namespace

TEST(VtkTextExtent, TheFourPathsAndTheAlignmentsPlaceTheRectangleAsComputedByHand) {
  // One "H" gives its body width w (in cap heights); "HHH" with spacing s is then computed.
  const TextExtent one = extentOf("H", TextPath::Right, {H::Normal, V::Normal});
  const double w = (one.upper.x - one.lower.x) / h;
  ASSERT_GT(w, 0.5);
  const double s = 0.25, width = 3 * w + 2 * s;
  expectNear(one, {0, bottom * h}, {w * h, top * h}, {w * h, 0});
  // RIGHT: NORMAL is LEFT, BASE; the next string starts a spacing after the last body.
  expectNear(extentOf("HHH", TextPath::Right, {H::Normal, V::Normal}, s), {0, bottom * h}, {width * h, top * h},
             {(width + s) * h, 0});
  expectNear(extentOf("HHH", TextPath::Right, {H::Right, V::Top}, s), {-width * h, (bottom - top) * h}, {0, 0},
             {(width + s) * h, 0});
  expectNear(extentOf("HHH", TextPath::Right, {H::Centre, V::Half}, s), {-width / 2 * h, (bottom - 0.5) * h},
             {width / 2 * h, (top - 0.5) * h}, {(width + s) * h, 0});
  expectNear(extentOf("HHH", TextPath::Right, {H::Left, V::Cap}, s), {0, (bottom - 1) * h}, {width * h, (top - 1) * h},
             {(width + s) * h, 0});
  expectNear(extentOf("HHH", TextPath::Right, {H::Left, V::Bottom}, s), {0, 0}, {width * h, (top - bottom) * h},
             {(width + s) * h, 0});
  // LEFT: NORMAL is RIGHT, BASE; the path goes to −x.
  expectNear(extentOf("HHH", TextPath::Left, {H::Normal, V::Normal}, s), {-width * h, bottom * h}, {0, top * h},
             {-(width + s) * h, 0});
  // UP and DOWN: bodies top − bottom + s apart, centred on the path; NORMAL is CENTRE with BASE
  // (UP) or TOP (DOWN); TOP and CAP refer to the topmost body, BASE and BOTTOM to the bottommost.
  const double step = top - bottom + s;
  expectNear(extentOf("HHH", TextPath::Up, {H::Normal, V::Normal}, s), {-w / 2 * h, bottom * h},
             {w / 2 * h, (2 * step + top) * h}, {0, 3 * step * h});
  expectNear(extentOf("HHH", TextPath::Up, {H::Left, V::Cap}, s), {0, (bottom - 2 * step - 1) * h},
             {w * h, (top - 1) * h}, {0, 3 * step * h});
  expectNear(extentOf("HHH", TextPath::Down, {H::Normal, V::Normal}, s), {-w / 2 * h, (bottom - top - 2 * step) * h},
             {w / 2 * h, 0}, {0, -3 * step * h});
  expectNear(extentOf("HHH", TextPath::Down, {H::Right, V::Half}, s), {-w * h, (bottom - 0.5 - step) * h},
             {0, (top - 0.5 + step) * h}, {0, -3 * step * h});
}

TEST(VtkTextExtent, ErrorsAreTheStandardsAndAnEmptyStringHasNoExtent) {
  Session s;
  TextExtentRequest r;
  r.text = "H";
  r.font = 4;
  EXPECT_EQ(s.phigs.inquireTextExtent(offscreenType, r).error, ErrorCode::FontNotAvailable);
  r.font = 1;
  EXPECT_EQ(s.phigs.inquireTextExtent("no such type", r).error, ErrorCode::WorkstationTypeInvalid);
  r.text.clear();
  const auto empty = s.phigs.inquireTextExtent(offscreenType, r);
  EXPECT_EQ(empty.error, ErrorCode::None);
  EXPECT_EQ(empty.value, TextExtent{});
  EXPECT_TRUE(s.errors.empty());
}

TEST(VtkTextExtent, TheDrawnInkLiesInTheInquiredRectangle) {
  // Tolerance: 1.5 px at the edges the ink reaches (the baseline and cap line of "H", the
  // rectangle's ends along the path less a side bearing of at most 0.2 character heights).
  const struct {
    TextPath path;
    TextAlignment alignment;
  } cases[] = {{TextPath::Right, {H::Normal, V::Normal}},
               {TextPath::Right, {H::Centre, V::Half}},
               {TextPath::Left, {H::Right, V::Top}},
               {TextPath::Up, {H::Normal, V::Normal}},
               {TextPath::Down, {H::Left, V::Bottom}}};
  for (const auto& c : cases) {
    const TextExtent e = extentOf("HH", c.path, c.alignment, 0.1);
    const Image image = picture([&](Phigs& ph) {
      ph.setCharacterHeight(h);
      ph.setCharacterSpacing(0.1);
      ph.setTextPath(c.path);
      ph.setTextAlignment(c.alignment);
      ph.text({0.5, 0.5}, "HH");
    });
    const InkBox ink = inkBox(image, white);
    ASSERT_FALSE(ink.empty());
    const double x0 = (0.5 + e.lower.x) * 600, x1 = (0.5 + e.upper.x) * 600;
    const double y0 = (0.5 + e.lower.y) * 600, y1 = (0.5 + e.upper.y) * 600;
    const std::string what = "path " + std::to_string(static_cast<int>(c.path));
    EXPECT_GE(ink.x0, x0 - 1.5) << what;
    EXPECT_LE(ink.x1 + 1, x1 + 1.5) << what;
    EXPECT_LE(ink.x0 - x0, 0.2 * 60 + 1.5) << what;
    EXPECT_LE(x1 - (ink.x1 + 1), 0.2 * 60 + 1.5) << what;
    // "H" sits on the baseline: the lowest ink is the bottom line's distance above the rectangle.
    EXPECT_NEAR(ink.y0, y0 - bottom * 60, 1.5) << what;
    EXPECT_NEAR(ink.y1 + 1, y1 - (top - 1) * 60, 1.5) << what;
  }
}
