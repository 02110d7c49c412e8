// CELL ARRAY (3) on the VTK workstation: each cell lands in its place in its colour index's
// colour (also rotated, and on a tilted parallelogram), the colour table decides the colours
// when the workstation draws, an undefined index draws colour 1, cells are pickable, an empty
// array draws nothing. Offscreen, supersampling 1 (exact colours), 600 × 600: pixel = NPC × 600.
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>

#include <initializer_list>
#include <numbers>
#include <tuple>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

/// Structure 1: a 2 × 2 cell array over NPC 0.2 ... 0.8, red, green (row 0), blue, yellow (row 1),
/// after a local transformation `m`, posted.
void quadrants(Session& s, const Matrix4& m = Matrix4(1.0)) {
  s.structure(1, [&](Phigs& ph) {
    ph.setLocalTransformation3(m, ComposeType::Replace);
    ph.cellArray({0.2, 0.2}, {0.8, 0.8}, {2, 2, {2, 3, 4, 5}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
}

/// The colour at each NPC point (x, y).
void expectColours(const Image& image, std::initializer_list<std::tuple<double, double, Rgb>> expected) {
  for (const auto& [x, y, colour] : expected) EXPECT_EQ(at(image, x, y), colour) << x << " " << y;
}

}  // namespace

TEST(VtkCellArray, A2x2ArrayLandsEachColourInItsQuadrant) {
  Session s;
  s.open();
  quadrants(s);
  const Image image = s.show();
  // Column 0, row 0 at P; column 1 towards Q along x; row 1 along y.
  expectColours(image, {{0.35, 0.35, red},
                        {0.65, 0.35, green},
                        {0.35, 0.65, blue},
                        {0.65, 0.65, yellow},
                        {0.1, 0.5, black},
                        {0.9, 0.5, black}});
  // The cells tile the rectangle without gaps or overlap: 180 × 180 pixels each.
  for (const Rgb& c : {red, green, blue, yellow}) EXPECT_EQ(count(image, c), 180 * 180);
}

TEST(VtkCellArray, TheCellsTurnWithTheirStructure) {
  Session s;
  s.open();
  // A quarter turn about the centre: (x, y) − c → (−y, x).
  quadrants(s, translate3({0.5, 0.5, 0}) * rotateZ(std::numbers::pi / 2) * translate3({-0.5, -0.5, 0}));
  expectColours(s.show(), {{0.65, 0.35, red}, {0.65, 0.65, green}, {0.35, 0.35, blue}, {0.35, 0.65, yellow}});
}

TEST(VtkCellArray, CellArray3DividesItsParallelogramFromPTowardsQAndR) {
  Session s;
  s.open();
  // A sheared parallelogram tilted out of the view plane: Q − P = (0.6, 0, 0.3), R − P = (0.2, 0.6, 0).
  s.structure(1, [](Phigs& ph) {
    ph.cellArray3({0.1, 0.2, 0.2}, {0.7, 0.2, 0.5}, {0.3, 0.8, 0.2}, {3, 1, {2, 3, 4}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  // Row 0 only: three columns of width 0.2 along x, shifted by y / 3 of the shear; blue near the
  // far corner Q + R − P = (0.9, 0.8), nothing left of the sheared side.
  expectColours(s.show(),
                {{0.25, 0.3, red}, {0.45, 0.3, green}, {0.65, 0.3, blue}, {0.85, 0.75, blue}, {0.15, 0.75, black}});
}

TEST(VtkCellArray, TheColourTableDecidesTheColoursWhenTheWorkstationDraws) {
  Session s;
  s.open();
  quadrants(s);
  EXPECT_EQ(at(s.show(), 0.35, 0.35), red);
  s.phigs.setColourRepresentation(W1, 2, {0, 0, 1});
  expectColours(s.show(), {{0.35, 0.35, blue}, {0.65, 0.35, green}});
}

TEST(VtkCellArray, AnUndefinedColourIndexDrawsColourOne) {
  Session s;
  s.open();
  // Indices 0 ... 255 are predefined: 300 is undefined.
  s.structure(1, [](Phigs& ph) { ph.cellArray({0.2, 0.2}, {0.8, 0.8}, {2, 1, {300, 3}}); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  expectColours(s.show(), {{0.35, 0.5, white}, {0.65, 0.5, green}});
}

TEST(VtkCellArray, ACellIsPickedWithThePathOfItsElement) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setPickIdentifier(7);
    ph.cellArray({0.2, 0.2}, {0.8, 0.8}, {2, 2, {2, 3, 4, 5}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.phigs.setPickFilter(W1, Filter{NameSet::of({1}), {}});
  const auto hit = s.phigs.pick(W1, 0.65, 0.65);
  ASSERT_EQ(hit.error, ErrorCode::None);
  ASSERT_TRUE(hit.value.has_value());
  EXPECT_EQ(*hit.value, (PickPath{{StructureId{1}, 7, 3}}));
  EXPECT_FALSE(s.phigs.pick(W1, 0.1, 0.1).value.has_value());
}

TEST(VtkCellArray, AnEmptyArrayDrawsNothingAndHighlightingDrawsTheCellsInTheHighlightColour) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.cellArray({0.2, 0.2}, {0.8, 0.8}, {0, 2, {}});
    ph.addNamesToSet({3});
    ph.cellArray({0.1, 0.1}, {0.3, 0.3}, {1, 1, {2}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  Image image = s.show();
  EXPECT_EQ(count(image, red), 120 * 120);
  EXPECT_EQ(count(image, black), 600 * 600 - 120 * 120);
  s.phigs.setHighlightingFilter(W1, Filter{NameSet::of({3}), {}});
  image = s.show();
  EXPECT_EQ(count(image, red), 0);
  EXPECT_NE(at(image, 0.2, 0.2), black);
}
