// Interior styles HATCH and PATTERN on the VTK workstations: hatch lines counted across a
// square (spacing and angle per style), clipped to the odd-even region, kept at their pixel
// spacing under zoom and drawn over a coincident fill; pattern cells' colours, the pattern
// moving with its structure, pattern 1 for undefined indices, and the cap on cells per area.
// Offscreen, supersampling 1 (exact colours), 600 × 600: pixel = NPC × 600.
#include "scene_builder.hpp"
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>

#include <chrono>
#include <cmath>
#include <numbers>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

/// Structure 1: a red-hatched square from pixel 60 to 540 (NPC 0.1 to 0.9), hatch style `style`.
Image hatchedSquare(int style) {
  Session s;
  s.open();
  s.structure(1, [&](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorStyleIndex(style);
    ph.setInteriorColourIndex(2);
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  return s.show();
}

/// Red pixels with a diagonal neighbour up and to the right (+45°) or up and to the left (−45°).
std::pair<int, int> diagonalNeighbours(const Image& image) {
  int rising = 0, falling = 0;
  for (int y = 100; y < 500; ++y)
    for (int x = 100; x < 500; ++x) {
      if (image.at(x, y) != red) continue;
      rising += image.at(x + 1, y + 1) == red;
      falling += image.at(x - 1, y + 1) == red;
    }
  return {rising, falling};
}

/// Distance from p to the nearest edge of the contours.
double distanceToBoundary(const std::vector<std::vector<Point2>>& contours, Point2 p) {
  double best = INFINITY;
  for (const auto& c : contours)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
      const Point2 d = c[i] - c[j];
      const double t = std::clamp(((p - c[j]).x * d.x + (p - c[j]).y * d.y) / (d.x * d.x + d.y * d.y), 0.0, 1.0);
      const Point2 q = c[j] + t * d;
      best = std::min(best, std::hypot(p.x - q.x, p.y - q.y));
    }
  return best;
}

}  // namespace

TEST(VtkHatch, HorizontalAndVerticalStylesDrawALineEveryEightPixels) {
  // 480 px across: 60 lines 8 px apart, each one pixel wide, so 60 runs of length 1.
  const Image horizontal = hatchedSquare(1);
  const std::vector<int> across = columnRuns(horizontal, 300, red);
  EXPECT_NEAR(static_cast<double>(across.size()), 480.0 / detail::hatchSpacing, 1.0);
  for (int length : across) EXPECT_EQ(length, 1);
  EXPECT_TRUE(runs(horizontal, 300 + 4, red).empty());  // a row between two lines

  const Image vertical = hatchedSquare(2);
  EXPECT_NEAR(static_cast<double>(runs(vertical, 300, red).size()), 60.0, 1.0);
  EXPECT_LE(columnRuns(vertical, 300 + 4, red).size(), 1u);

  const Image cross = hatchedSquare(5);  // both families; sampled between lines of the other
  EXPECT_NEAR(static_cast<double>(runs(cross, 8 * 37 + 4, red).size()), 60.0, 1.0);
  EXPECT_NEAR(static_cast<double>(columnRuns(cross, 8 * 37 + 4, red).size()), 60.0, 1.0);
  // The spacing: consecutive lines 8 px apart.
  std::vector<int> rows;
  for (int y = 60; y < 540; ++y)
    if (horizontal.at(300, y) == red) rows.push_back(y);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i] - rows[i - 1], 8);
}

TEST(VtkHatch, DiagonalStylesRunAtPlusAndMinusFortyFiveDegrees) {
  // Along a row, lines 8 px apart at 45° are 8 √2 px apart: 480 / 11.3 ≈ 42 of them.
  const double expected = 480.0 / (detail::hatchSpacing * std::numbers::sqrt2);
  const Image rising = hatchedSquare(3);
  EXPECT_NEAR(static_cast<double>(runs(rising, 300, red).size()), expected, 1.5);
  const auto [r1, f1] = diagonalNeighbours(rising);
  EXPECT_GT(r1, 10 * f1 + 100) << "style 3 rises to the right";
  const Image falling = hatchedSquare(4);
  EXPECT_NEAR(static_cast<double>(runs(falling, 300, red).size()), expected, 1.5);
  const auto [r2, f2] = diagonalNeighbours(falling);
  EXPECT_GT(f2, 10 * r2 + 100) << "style 4 falls to the right";
  const Image both = hatchedSquare(6);
  const auto [r3, f3] = diagonalNeighbours(both);
  EXPECT_GT(r3, 1000);
  EXPECT_GT(f3, 1000);
}

TEST(VtkHatch, AnUnavailableStyleIsDrawnAsStyleOne) {
  const Image one = hatchedSquare(1);
  for (int style : {0, -2, 7, 1000}) EXPECT_EQ(hatchedSquare(style).rgb, one.rgb) << style;
}

TEST(VtkHatch, NoHatchPixelLiesOutsideThePentagramsOddEvenRegion) {
  const std::vector<std::vector<Point2>> star{pentagram(0.5, 0.5, 0.4)};
  for (int style : {1, 3, 5, 6}) {
    Session s;
    s.open();
    s.structure(1, [&](Phigs& ph) {
      ph.setInteriorStyle(InteriorStyle::Hatch);
      ph.setInteriorStyleIndex(style);
      ph.setInteriorColourIndex(2);
      ph.fillArea(star[0]);
    });
    s.phigs.postStructure(W1, StructureId{1}, 0.5);
    const Image image = s.show();
    int drawn = 0, outside = 0;
    for (int y = 0; y < 600; ++y)
      for (int x = 0; x < 600; ++x) {
        if (image.at(x, y) != red) continue;
        ++drawn;
        const Point2 centre((x + 0.5) / 600, (y + 0.5) / 600);
        // A line's pixel may be a pixel off its exact end: only those farther out count.
        if (!insideOddEven(star, centre) && distanceToBoundary(star, centre) > 1.5 / 600) ++outside;
      }
    EXPECT_GT(drawn, 2000) << style;
    EXPECT_EQ(outside, 0) << style;
    // The centre pentagon (radius about 0.4 · 0.38) is background.
    EXPECT_EQ(count(image, red, 270, 270, 330, 330), 0) << style;
  }
}

TEST(VtkHatch, TheHoleOfAFillAreaSetIsNotHatched) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorStyleIndex(5);
    ph.setInteriorColourIndex(2);
    ph.fillAreaSet({square(0.1, 0.1, 0.9, 0.9), square(0.3, 0.3, 0.7, 0.7)});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(count(image, red, 182, 182, 418, 418), 0);
  EXPECT_GT(count(image, red, 60, 60, 170, 540), 1000);
}

TEST(VtkHatch, SpacingStaysEightPixelsWhenTheCameraZooms) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorColourIndex(2);
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.show();
  s.ws().zoomCamera(2.0);  // the square now covers the whole surface
  const Image zoomed = s.ws().capture();
  std::vector<int> rows;
  for (int y = 0; y < 600; ++y)
    if (zoomed.at(300, y) == red) rows.push_back(y);
  ASSERT_GE(rows.size(), 70u);  // 600 / 8, not 30 lines magnified
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_NEAR(rows[i] - rows[i - 1], 8, 1);
}

TEST(VtkHatch, HatchOverACoincidentSolidFillStaysVisible) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(4);
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorStyleIndex(1);
    ph.setInteriorColourIndex(2);
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  const std::vector<int> across = columnRuns(image, 300, red);
  EXPECT_NEAR(static_cast<double>(across.size()), 60.0, 1.0);
  EXPECT_GT(count(image, blue, 60, 60, 540, 540), 6 * count(image, red, 60, 60, 540, 540));
}

TEST(VtkHatch, LinesArePolylineCellsOfTheAreasRecordAndPickTheArea) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({4});
    ph.setPickIdentifier(3);
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));  // element 4
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.phigs.setPickFilter(W1, Filter{NameSet::of({4}), {}});
  s.show();
  detail::GeometryCache cache;
  detail::DeviceSetup setup;
  setup.workstation = &s.ws();
  setup.width = setup.height = 600;
  const detail::RootScene scene = detail::SceneBuilder(setup, cache).build(s.phigs.store(), StructureId{1});
  EXPECT_TRUE(scene.screenSized);
  int lines = 0;
  for (const auto& [key, chunks] : scene.batches) {
    EXPECT_EQ(key.kind, detail::BatchKind::Lines) << "a hatch draws no triangles";
    for (const auto& chunk : chunks)
      for (std::size_t c = 0; c < chunk.cells(); ++c) {
        EXPECT_EQ(scene.records[static_cast<std::size_t>(chunk.records[c])].element, 4);
        EXPECT_EQ(chunk.offsets[c + 1] - chunk.offsets[c], 2);  // one segment
        ++lines;
      }
  }
  EXPECT_NEAR(lines, 60, 1);
  const auto picked = s.phigs.pick(W1, 0.5, 64.5 / 600);  // on the line y = 64
  ASSERT_TRUE(picked.value.has_value());
  EXPECT_EQ(*picked.value, (PickPath{{StructureId{1}, 3, 4}}));
}

// ---- PATTERN

namespace {

/// Structure 1: a square from NPC 0.1 to 0.9 in pattern 2 = [red green; blue yellow] (row 0 red
/// green), pattern box 0.4 × 0.4 at the reference point (0.1, 0.1): cells 0.2 wide, so red at
/// [0.1, 0.3]², green right of it, blue above it.
void patternedSquare(Session& s, const Matrix4& placement = Matrix4(1.0), int index = 2) {
  s.phigs.setPatternRepresentation(W1, 2, {2, 2, {2, 3, 4, 5}});
  s.structure(1, [&](Phigs& ph) {
    ph.setLocalTransformation3(placement, ComposeType::Replace);
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(index);
    ph.setPatternSize({0.4, 0.4});
    ph.setPatternReferencePoint({0.1, 0.1});
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
}

}  // namespace

TEST(VtkPattern, EachCellHasItsColourIndexColour) {
  Session s;
  s.open();
  patternedSquare(s);
  const Image image = s.show();
  for (const double y : {0.2, 0.6})
    for (const double x : {0.2, 0.6}) {
      EXPECT_EQ(at(image, x, y), red) << x << " " << y;
      EXPECT_EQ(at(image, x + 0.2, y), green) << x << " " << y;
      EXPECT_EQ(at(image, x, y + 0.2), blue) << x << " " << y;
      EXPECT_EQ(at(image, x + 0.2, y + 0.2), yellow) << x << " " << y;
    }
  EXPECT_EQ(at(image, 0.05, 0.5), black);  // outside the area
  EXPECT_EQ(at(image, 0.95, 0.5), black);
  // Every pixel of the square is one of the four colours: the cells tile it without gaps.
  const int inside = 480 * 480;
  EXPECT_EQ(count(image, red, 60, 60, 539, 539) + count(image, green, 60, 60, 539, 539) +
                count(image, blue, 60, 60, 539, 539) + count(image, yellow, 60, 60, 539, 539),
            inside);
}

TEST(VtkPattern, ThePatternMovesAndScalesWithItsStructure) {
  Session s;
  s.open();
  patternedSquare(s, translate3({0.05, 0.05, 0}) * scale3({0.5, 0.5, 1}));
  // The square now spans 0.1 ... 0.5 from 0.1; its cells are 0.1 wide and start at 0.1.
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.15, 0.15), red);
  EXPECT_EQ(at(image, 0.25, 0.15), green);
  EXPECT_EQ(at(image, 0.15, 0.25), blue);
  EXPECT_EQ(at(image, 0.25, 0.25), yellow);
  EXPECT_EQ(at(image, 0.35, 0.35), red);
  EXPECT_EQ(at(image, 0.6, 0.6), black);
}

TEST(VtkPattern, AnUndefinedPatternIndexDrawsPatternOneTheCheckerboardOfColoursOneAndZero) {
  Session s;
  s.open();
  patternedSquare(s, Matrix4(1.0), 9);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.2, 0.2), white);  // colour 1 at the reference point
  EXPECT_EQ(at(image, 0.4, 0.2), black);
  EXPECT_EQ(at(image, 0.2, 0.4), black);
  EXPECT_EQ(at(image, 0.4, 0.4), white);
}

TEST(VtkPattern, ReferenceVectorsTurnThePattern) {
  Session s;
  s.open();
  s.phigs.setPatternRepresentation(W1, 2, {2, 1, {2, 3}});  // red then green along the x vector
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(2);
    ph.setPatternSize({0.4, 0.4});
    // x of the pattern along +y: red below 0.3, green from 0.3 to 0.5, whatever x is.
    ph.setPatternReferencePointAndVectors({0.1, 0.1, 0}, {Vector3(0, 1, 0), Vector3(-1, 0, 0)});
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  for (const double x : {0.15, 0.5, 0.85}) {
    EXPECT_EQ(at(image, x, 0.2), red) << x;
    EXPECT_EQ(at(image, x, 0.4), green) << x;
    EXPECT_EQ(at(image, x, 0.6), red) << x;
  }
}

TEST(VtkPattern, ATinyPatternOverAHugeAreaIsCappedAndFilledInTheAverageColour) {
  Session s;
  s.open();
  s.phigs.setPatternRepresentation(W1, 2, {2, 1, {2, 3}});  // red and green: average (0.5, 0.5, 0)
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(2);
    ph.setPatternSize({1e-5, 1e-5});  // 10^10 cells over the square
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const auto start = std::chrono::steady_clock::now();
  const Image image = s.show();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(at(image, 0.5, 0.5), (Rgb{128, 128, 0}));
  EXPECT_EQ(count(image, Rgb{128, 128, 0}), 480 * 480);
  // The builder emitted the area's own two triangles, not cells.
  detail::GeometryCache cache;
  detail::DeviceSetup setup;
  setup.workstation = &s.ws();
  const detail::RootScene scene = detail::SceneBuilder(setup, cache).build(s.phigs.store(), StructureId{1});
  std::size_t triangles = 0;
  for (const auto& [key, chunks] : scene.batches)
    for (const auto& chunk : chunks) triangles += chunk.cells();
  EXPECT_EQ(triangles, 2u);
}

TEST(VtkPattern, JustUnderTheCapEveryCellIsDrawn) {
  // 0.8 / 0.004 = 200 cells a side: 40 000 cells (the cap counts the two triangles' boxes,
  // 2 · 201², under 65 536) are drawn, in their own colours.
  Session s;
  s.open();
  s.phigs.setPatternRepresentation(W1, 2, {2, 1, {2, 3}});
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(2);
    ph.setPatternSize({0.008, 0.008});
    ph.setPatternReferencePoint({0.1, 0.1});
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_GT(count(image, red), 100000);
  EXPECT_GT(count(image, green), 100000);
}

TEST(VtkPattern, HighlightedPatternIsDrawnInTheHighlightColour) {
  Session s;
  s.open();
  s.phigs.setHighlightingFilter(W1, Filter{NameSet::of({1}), {}});
  s.phigs.setPatternRepresentation(W1, 2, {2, 2, {2, 3, 4, 5}});
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(2);
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(count(image, orange, 60, 60, 539, 539), 480 * 480);
}

TEST(VtkHatch, AbuttingAreasHatchAsOneBecauseTheLinesAreAnchoredAtTheDeviceOrigin) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorStyleIndex(3);
    ph.setInteriorColourIndex(2);
    ph.fillArea(square(0.1, 0.1, 0.5, 0.9));
    ph.setInteriorColourIndex(4);
    ph.fillArea(square(0.5, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  // A +45° line lit at (298, y) continues at (302, y + 4) in the other area.
  int continued = 0, lit = 0;
  for (int y = 100; y < 500; ++y)
    if (image.at(298, y) == red) {
      ++lit;
      continued += image.at(302, y + 4) == blue;
    }
  EXPECT_GT(lit, 30);
  EXPECT_EQ(continued, lit);
}

TEST(VtkHatch, HighlightingAndAnEditOfTheColourReachTheHatchLines) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorColourIndex(2);  // element 2
    ph.addNamesToSet({1});
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  EXPECT_NEAR(static_cast<double>(columnRuns(s.show(), 300, red).size()), 60.0, 1.0);
  s.phigs.openStructure(StructureId{1});
  s.phigs.setEditMode(EditMode::Replace);
  s.phigs.setElementPointer(2);
  s.phigs.setInteriorColourIndex(3);
  s.phigs.closeStructure();
  const Image edited = s.show();
  EXPECT_EQ(count(edited, red), 0);
  EXPECT_NEAR(static_cast<double>(columnRuns(edited, 300, green).size()), 60.0, 1.0);
  s.phigs.setHighlightingFilter(W1, Filter{NameSet::of({1}), {}});
  const Image highlighted = s.show();
  EXPECT_EQ(count(highlighted, green), 0);
  EXPECT_NEAR(static_cast<double>(columnRuns(highlighted, 300, orange).size()), 60.0, 1.0);
}

TEST(VtkPattern, AnUndefinedColourIndexInAPatternIsDrawnWithColourOne) {
  Session s;
  s.open();
  s.phigs.setPatternRepresentation(W1, 2, {2, 1, {300, 2}});
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(2);
    ph.setPatternSize({0.4, 0.4});
    ph.setPatternReferencePoint({0.1, 0.1});
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.2, 0.2), white);
  EXPECT_EQ(at(image, 0.4, 0.2), red);
}

TEST(VtkPattern, ADegeneratePatternBoxFillsInTheAverageColour) {
  for (const auto& vectors : {std::array<Vector3, 2>{Vector3(1, 0, 0), Vector3(2, 0, 0)},     // parallel
                              std::array<Vector3, 2>{Vector3(0, 0, 0), Vector3(0, 1, 0)},     // zero
                              std::array<Vector3, 2>{Vector3(0, 0, 1), Vector3(0, 1, 0)}}) {  // x along the normal
    Session s;
    s.open();
    s.phigs.setPatternRepresentation(W1, 2, {2, 1, {2, 3}});
    s.structure(1, [&](Phigs& ph) {
      ph.setInteriorStyle(InteriorStyle::Pattern);
      ph.setInteriorStyleIndex(2);
      ph.setPatternReferencePointAndVectors({0, 0, 0}, vectors);
      ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
    });
    s.phigs.postStructure(W1, StructureId{1}, 0.5);
    EXPECT_EQ(count(s.show(), Rgb{128, 128, 0}), 480 * 480);
  }
  Session s;
  s.open();
  s.phigs.setPatternRepresentation(W1, 2, {2, 1, {2, 3}});
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(2);
    ph.setPatternSize({0, 1});
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  EXPECT_EQ(count(s.show(), Rgb{128, 128, 0}), 480 * 480);
}

TEST(VtkHatch, LinesLieOnTheAreasPlaneInDepth) {
  // FILL AREA 3 in the tilted plane z = 0.5 + 0.25 x (NPC = MC under the default tables):
  // device z = 300 + 0.25 x, and the hatch lines' points are there plus small lifts.
  Session s;
  s.open();
  s.depthSorted(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorStyleIndex(6);
    ph.fillArea3({{0.1, 0.1, 0.525}, {0.9, 0.1, 0.725}, {0.9, 0.9, 0.725}, {0.1, 0.9, 0.525}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.show();
  detail::GeometryCache cache;
  detail::DeviceSetup setup;
  setup.workstation = &s.ws();
  const detail::RootScene scene = detail::SceneBuilder(setup, cache).build(s.phigs.store(), StructureId{1});
  std::size_t points = 0;
  for (const auto& [key, chunks] : scene.batches)
    for (const auto& chunk : chunks)
      for (std::size_t i = 0; i + 2 < chunk.points.size(); i += 3) {
        const double x = chunk.points[i], z = chunk.points[i + 2];
        EXPECT_NEAR(z, 300 + 0.25 * x + 0.025, 0.01) << "at x = " << x;
        EXPECT_GE(z, 300 + 0.25 * x) << "not lifted towards the viewer";
        ++points;
      }
  EXPECT_GT(points, 100u);
}

TEST(VtkPerspective, HatchOfAnAreaReachingBehindTheEyeIsCutAtTheNearClip) {
  Session s;
  s.open();
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, perspectiveView()), ErrorCode::None);
  s.structure(1, [](Phigs& ph) {
    ph.setViewIndex(1);
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorStyleIndex(2);
    ph.setInteriorColourIndex(2);
    // The floor of VtkPerspective.LineAndAreaReachingBehindTheEye..., hatched.
    ph.fillArea3({{-0.6, -0.4, -1.5}, {0.6, -0.4, -1.5}, {0.6, -0.4, 4}, {-0.6, -0.4, 4}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(count(image, red, 0, 236, 599, 599), 0);  // nothing above the floor's far edge, mirrored or not
  EXPECT_GT(static_cast<double>(runs(image, 100, red).size()),
            600.0 / detail::hatchSpacing - 2);  // the near part spans the width
  detail::GeometryCache cache;
  detail::DeviceSetup setup;
  setup.workstation = &s.ws();
  const detail::RootScene scene = detail::SceneBuilder(setup, cache).build(s.phigs.store(), StructureId{1});
  for (const auto& [key, chunks] : scene.batches)
    for (const auto& chunk : chunks)
      for (float v : chunk.points) ASSERT_TRUE(std::isfinite(v));
}

TEST(VtkHatch, AnExtremeZoomCutsAtMostMaxHatchLinesPerFamily) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hatch);
    ph.setInteriorStyleIndex(5);
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const auto segments = [&](double screenScale) {
    detail::GeometryCache cache;
    detail::DeviceSetup setup;
    setup.workstation = &s.ws();
    setup.screenScale = screenScale;
    const detail::RootScene scene = detail::SceneBuilder(setup, cache).build(s.phigs.store(), StructureId{1});
    std::size_t n = 0;
    for (const auto& [key, chunks] : scene.batches)
      for (const auto& chunk : chunks) n += chunk.cells();
    return n;
  };
  EXPECT_NEAR(static_cast<double>(segments(1.0 / 100)), 2 * 480 / (8.0 / 100), 4);  // 100× zoom: still 8 px
  // 10^6× zoom: 8 · 10^-6 px apart would be 10^8 lines; the clip box's diagonal (600 √2 px and a
  // 0.6 px margin each side) / 20 000 caps them.
  const double capped = 2 * 480 / (601.2 * std::numbers::sqrt2 / detail::maxHatchLines);
  EXPECT_NEAR(static_cast<double>(segments(1e-6)), capped, 4);
  EXPECT_LE(static_cast<double>(segments(1e-6)), 2 * detail::maxHatchLines);
}

TEST(VtkPattern, AReferencePointFarOutFillsInTheAverageColourInsteadOfCuttingForever) {
  Session s;
  s.open();
  s.phigs.setPatternRepresentation(W1, 2, {2, 1, {2, 3}});
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Pattern);
    ph.setInteriorStyleIndex(2);
    ph.setPatternReferencePoint({1e300, 0});  // the square lies 10^300 cells from the box
    ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  EXPECT_EQ(count(s.show(), Rgb{128, 128, 0}), 480 * 480);
}
