// Retained mode: an edit re-traverses only the posted networks that contain the edited
// structure, and re-uploads only the polydata chunks whose data changed.
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>

#include <functional>
#include <numbers>
#include <optional>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

constexpr StructureId Grid{1}, Cell{2}, Other{3};
constexpr int gridSide = 100;  // 10 000 instances: chunks of 8192 and 1808 instances

/// A grid of gridSide² instances of a small red square; element 2k−1 is instance k's transform.
void buildGrid(Session& s) {
  s.structure(2, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea(square(0, 0, 0.006, 0.006));
  });
  s.structure(1, [](Phigs& ph) {
    for (int i = 0; i < gridSide; ++i)
      for (int j = 0; j < gridSide; ++j) {
        ph.setLocalTransformation3(translate3({0.1 + 0.008 * j, 0.1 + 0.008 * i, 0}), ComposeType::Replace);
        ph.executeStructure(Cell);
      }
  });
}

void replaceTransform(Session& s, int instance, const Matrix4& m) {
  s.phigs.openStructure(Grid);
  s.phigs.setEditMode(EditMode::Replace);
  s.phigs.setElementPointer(2 * instance - 1);
  s.phigs.setLocalTransformation3(m, ComposeType::Replace);
  s.phigs.setEditMode(EditMode::Insert);
  s.phigs.closeStructure();
}

}  // namespace

TEST(VtkRetained, OneReplacedTransformReuploadsOnlyTheChunkHoldingThatInstance) {
  Session s;
  VtkWorkstation& ws = s.open();
  buildGrid(s);
  s.structure(3, [](Phigs& ph) { ph.polyline({{0.0, 0.95}, {1.0, 0.95}}); });
  s.phigs.postStructure(W1, Grid, 0.5);
  s.phigs.postStructure(W1, Other, 0.6);
  Image image = s.show();
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 2);
  EXPECT_EQ(ws.lastUpdate().primitives, static_cast<std::size_t>(gridSide * gridSide + 1));
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 3);  // 2 grid chunks + the polyline
  EXPECT_EQ(at(image, 0.9, 0.9), black);

  // Move the last instance to the top right corner.
  replaceTransform(s, gridSide * gridSide, translate3({0.9, 0.9, 0}));
  image = s.show();
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 1);  // "Other" does not contain structure 1
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 1);
  EXPECT_EQ(ws.lastUpdate().keptChunks, 1);
  EXPECT_EQ(at(image, 0.903, 0.903), red);
  EXPECT_EQ(at(image, 0.895, 0.895), black);  // where it was
}

TEST(VtkRetained, KeptChunksDrawFromTheArraysTheyShareWithTheSceneAsAFreshPictureDoes) {
  // The polydata share the chunks' arrays (no copy): after edits that keep one chunk and
  // replace the other, and a redraw, every chunk must still draw what a fresh workstation draws.
  Session s;
  s.open();
  buildGrid(s);
  s.phigs.postStructure(W1, Grid, 0.5);
  s.show();
  replaceTransform(s, gridSide * gridSide, translate3({0.9, 0.9, 0}));
  s.show();
  replaceTransform(s, gridSide * gridSide - 1, translate3({0.05, 0.9, 0}));
  const Image edited = s.show();
  EXPECT_EQ(s.ws().lastUpdate().keptChunks, 1);
  s.phigs.redrawAllStructures(W1);
  const Image redrawn = s.ws().capture();

  Session fresh;
  fresh.open();
  buildGrid(fresh);
  replaceTransform(fresh, gridSide * gridSide, translate3({0.9, 0.9, 0}));
  replaceTransform(fresh, gridSide * gridSide - 1, translate3({0.05, 0.9, 0}));
  fresh.phigs.postStructure(W1, Grid, 0.5);
  const Image expected = fresh.show();
  EXPECT_EQ(edited.rgb, expected.rgb);
  EXPECT_EQ(redrawn.rgb, expected.rgb);
  EXPECT_EQ(at(edited, 0.903, 0.903), red);
  EXPECT_EQ(at(edited, 0.053, 0.903), red);
}

TEST(VtkRetained, NothingIsRetraversedWhenNothingChanged) {
  Session s;
  VtkWorkstation& ws = s.open();
  buildGrid(s);
  s.phigs.postStructure(W1, Grid, 0.5);
  s.show();
  s.phigs.updateWorkstation(W1);
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 0);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 0);
  s.structure(7, [](Phigs& ph) { ph.polyline({{0, 0}, {1, 1}}); });  // not posted, not executed
  s.phigs.updateWorkstation(W1);
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 0);
}

TEST(VtkRetained, EditingASharedLeafRetraversesEveryNetworkThatExecutesIt) {
  Session s;
  VtkWorkstation& ws = s.open();
  buildGrid(s);
  s.structure(3, [](Phigs& ph) { ph.executeStructure(Cell); });
  s.phigs.postStructure(W1, Grid, 0.5);
  s.phigs.postStructure(W1, Other, 0.6);
  s.show();
  s.phigs.openStructure(Cell);
  s.phigs.setEditMode(EditMode::Replace);
  s.phigs.setElementPointer(2);
  s.phigs.setInteriorColourIndex(3);
  s.phigs.closeStructure();
  const Image image = s.show();
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 2);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 3);
  EXPECT_EQ(count(image, red), 0);
  EXPECT_EQ(at(image, 0.103, 0.103), green);
}

TEST(VtkRetained, ColourTableChangeRedrawsWithTheNewColour) {
  Session s;
  s.open();
  buildGrid(s);
  s.phigs.postStructure(W1, Grid, 0.5);
  s.show();
  s.phigs.setColourRepresentation(W1, 2, {0, 0, 1});
  const Image image = s.show();
  EXPECT_EQ(count(image, red), 0);
  EXPECT_EQ(at(image, 0.103, 0.103), blue);
}

TEST(VtkRetained, RedrawAllStructuresRetraversesEverything) {
  Session s;
  VtkWorkstation& ws = s.open();
  buildGrid(s);
  s.phigs.postStructure(W1, Grid, 0.5);
  s.show();
  s.phigs.redrawAllStructures(W1);
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 1);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 2);
}

TEST(VtkRetained, ClosingAnOffscreenWorkstationWithoutAPngPathDrawsNoUnseenFrame) {
  // CLOSE's implicit update shows the picture to nobody here: only the release (docs/vtk.md,
  // Speed at scale). With a path the PNG is written at CLOSE (VtkRender tests).
  Session s;
  VtkWorkstation& ws = s.open();
  buildGrid(s);
  s.phigs.postStructure(W1, Grid, 0.5);
  ws.close(s.phigs);
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 0);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 0);
  EXPECT_TRUE(ws.capture().rgb.empty());  // released
}

// ---- Moving instead of drawing again: a replaced transformation element gives the chunks
// under it a new actor matrix (their points stay in the GPU's buffers) where one matrix moves
// all of a chunk; every other case is drawn again. Either way the picture is the one a fresh
// workstation draws of the same network.

namespace {

constexpr StructureId Root{4};

using Calls = std::function<void(Phigs&)>;

/// Root: `rootStart`, LABEL 1, the root transform, EXECUTE Grid; the grid of buildGrid, with
/// `cellExtra` added to the end of the cell structure.
void buildMovingGrid(Session& s, const Matrix4& root, const Calls& cellExtra = {}, const Calls& rootStart = {}) {
  buildGrid(s);
  if (cellExtra) {
    s.phigs.openStructure(Cell);
    cellExtra(s.phigs);
    s.phigs.closeStructure();
  }
  s.structure(4, [&](Phigs& ph) {
    if (rootStart) rootStart(ph);
    ph.label(1);
    ph.setLocalTransformation3(root, ComposeType::Replace);
    ph.executeStructure(Grid);
  });
}

void replaceRootTransform(Session& s, const Matrix4& m) {
  s.phigs.openStructure(Root);
  s.phigs.setEditMode(EditMode::Replace);
  s.phigs.setElementPointer(0);
  s.phigs.setElementPointerAtLabel(1);
  s.phigs.offsetElementPointer(1);
  s.phigs.setLocalTransformation3(m, ComposeType::Replace);
  s.phigs.setEditMode(EditMode::Insert);
  s.phigs.closeStructure();
}

/// A turn by `degrees` about the viewing direction through the middle of the grid, then a shift.
Matrix4 turnAboutZ(double degrees, const Vector3& shift = {0, 0, 0}) {
  return translate3(shift) * translate3({0.5, 0.5, 0}) * rotateZ(degrees * std::numbers::pi / 180) *
         translate3({-0.5, -0.5, 0});
}

/// Pixels that may differ from a fresh picture after moving: the GPU transforms the float
/// points the CPU rounded, so a pixel centre on an edge can fall on the other gridSide (one such
/// pixel in 360 000 was seen after turning the 10 000 squares).
constexpr int edgeRounding = 20;

/// Opens the workstation and draws the moving grid with its root transform at `m`, in view 1 =
/// `view` when given, the names of `rootStart` added first.
Image showMovingGrid(Session& s, const Matrix4& m = Matrix4(1.0), const Calls& cellExtra = {},
                     const std::optional<ViewRepresentation3>& view = {}, const Calls& rootStart = {}) {
  s.open();
  if (view) s.phigs.setViewRepresentation3(W1, 1, *view);
  buildMovingGrid(s, m, cellExtra, [&](Phigs& ph) {
    if (view) ph.setViewIndex(1);
    if (rootStart) rootStart(ph);
  });
  s.phigs.postStructure(W1, Root, 0.5);
  return s.show();
}

/// The picture a fresh workstation draws of the moving grid with its root transform at `m`.
Image freshPicture(const Matrix4& m, const Calls& cellExtra = {}, const std::optional<ViewRepresentation3>& view = {}) {
  Session fresh;
  return showMovingGrid(fresh, m, cellExtra, view);
}

/// The first move of a network draws it again (keeping its matrices); later ones may move it.
void startMoving(Session& s) {
  replaceRootTransform(s, turnAboutZ(5));
  s.show();
}

/// Moves the posted grid through `steps` (the first one only records the matrices: the scene
/// is drawn again once), checking each picture against a fresh one; returns the chunks moved
/// by the last step.
int moveThrough(Session& s, const std::vector<Matrix4>& steps, const Calls& cellExtra = {},
                const std::optional<ViewRepresentation3>& view = {}) {
  for (const Matrix4& m : steps) {
    replaceRootTransform(s, m);
    const Image moved = s.show();
    EXPECT_LE(differingPixels(moved, freshPicture(m, cellExtra, view)), edgeRounding);
  }
  return s.ws().lastUpdate().movedChunks;
}

}  // namespace

TEST(VtkMotion, TurningTheRootAboutTheViewingDirectionMovesEveryChunkWithoutUploadingOne) {
  Session s;
  showMovingGrid(s);
  VtkWorkstation& ws = s.ws();
  replaceRootTransform(s, turnAboutZ(5));
  const Image first = s.show();
  EXPECT_EQ(ws.lastUpdate().movedChunks, 0);  // the first move draws again, keeping the matrices
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 2);
  EXPECT_EQ(differingPixels(first, freshPicture(turnAboutZ(5))), 0);  // drawn as a fresh one is
  for (double degrees : {10.0, 25.0, 40.0}) {
    replaceRootTransform(s, turnAboutZ(degrees, {0.02, -0.01, 0}));
    const Image moved = s.show();
    EXPECT_EQ(ws.lastUpdate().movedChunks, 2) << degrees;
    EXPECT_EQ(ws.lastUpdate().uploadedChunks, 0) << degrees;
    EXPECT_EQ(ws.lastUpdate().retraversedRoots, 1);
    EXPECT_LE(differingPixels(moved, freshPicture(turnAboutZ(degrees, {0.02, -0.01, 0}))), edgeRounding) << degrees;
    EXPECT_GT(count(moved, red), 100000);
  }
  // Back where it started: the placements compose back to the identity's picture.
  replaceRootTransform(s, Matrix4(1.0));
  EXPECT_LE(differingPixels(s.show(), freshPicture(Matrix4(1.0))), edgeRounding);
  EXPECT_EQ(ws.lastUpdate().movedChunks, 2);
}

TEST(VtkMotion, MovingPastTheWorkstationWindowClipsTheMovedChunksThere) {
  Session s;
  showMovingGrid(s);
  // Half the grid leaves the window to the right and then to the top; clipping planes follow.
  EXPECT_EQ(moveThrough(s, {translate3({0.1, 0, 0}), translate3({0.5, 0, 0}), translate3({0.5, 0.5, 0}),
                            translate3({0, 0, 0})}),
            2);
}

TEST(VtkMotion, ScalingInTheScreenPlaneMoves) {
  Session s;
  // By depth (ZBUFF, identifier ON): the last scaling scales device z too, which moves only
  // primitives at their own depth (in mode NONE all of them lie at one depth, drawn again).
  showMovingGrid(s, Matrix4(1.0), {}, {}, [](Phigs& ph) {
    ph.setHlhsrMode(W1, hlhsrModeZbuffer);
    ph.setHlhsrIdentifier(hlhsrIdentifierOn);
  });
  EXPECT_EQ(moveThrough(s, {scale3({0.9, 0.9, 1}), scale3({0.5, 1.2, 1}), scale3({1.5, 0.7, 3})}), 2);
}

TEST(VtkMotion, TiltingOutOfTheScreenPlaneIsDrawnAgain) {
  // A turn about x takes device z into y: the painter's-order lifts would move sideways.
  Session s;
  showMovingGrid(s);
  VtkWorkstation& ws = s.ws();
  EXPECT_EQ(moveThrough(s, {rotateX(0.2), rotateX(0.4)}), 0);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 2);
}

TEST(VtkMotion, MarkersAreDrawnAgainBecauseTheirSizeIsInPixels) {
  const auto marker = [](Phigs& ph) { ph.polymarker({{0.003, 0.003}}); };
  Session s;
  showMovingGrid(s, Matrix4(1.0), marker);
  EXPECT_EQ(moveThrough(s, {turnAboutZ(10), turnAboutZ(20), scale3({0.5, 0.5, 1})}, marker), 0);
}

TEST(VtkMotion, AChunkWhoseInstancesMoveDifferentlyIsDrawnAgain) {
  Session s;
  showMovingGrid(s);
  VtkWorkstation& ws = s.ws();
  startMoving(s);
  replaceTransform(s, gridSide * gridSide, translate3({0.9, 0.9, 0}));  // one instance of the second chunk
  s.show();
  EXPECT_EQ(ws.lastUpdate().movedChunks, 0);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 1);
  EXPECT_EQ(ws.lastUpdate().keptChunks, 1);
}

TEST(VtkMotion, AnyOtherEditInTheSameUpdateDrawsAgain) {
  Session s;
  showMovingGrid(s);
  VtkWorkstation& ws = s.ws();
  startMoving(s);
  replaceRootTransform(s, turnAboutZ(15));
  s.phigs.openStructure(Cell);
  s.phigs.setElementPointer(2);
  s.phigs.setEditMode(EditMode::Replace);
  s.phigs.setInteriorColourIndex(3);  // green
  s.phigs.setEditMode(EditMode::Insert);
  s.phigs.closeStructure();
  const Image image = s.show();
  EXPECT_EQ(ws.lastUpdate().movedChunks, 0);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 2);
  EXPECT_GT(count(image, green), 0);
  EXPECT_EQ(count(image, red), 0);
}

TEST(VtkMotion, UnderAPerspectiveViewAShiftIsDrawnAgain) {
  // Towards the eye the divide changes (projective in device pixels: not an actor matrix);
  // across the view plane the device shift depends on the depth (device x takes in z), which
  // would carry the painter's-order lifts sideways.
  Session s;
  showMovingGrid(s, Matrix4(1.0), {}, perspectiveView());
  VtkWorkstation& ws = s.ws();
  EXPECT_EQ(moveThrough(s, {translate3({-0.5, -0.5, 0}), translate3({-0.4, -0.5, 0.5}), translate3({-0.3, -0.5, 0.5})},
                        {}, perspectiveView()),
            0);
  EXPECT_EQ(ws.lastUpdate().uploadedChunks, 2);
}

TEST(VtkMotion, PickingFindsAMovedPrimitiveWhereItIsDrawn) {
  Session s;
  showMovingGrid(s, Matrix4(1.0), {}, {}, [](Phigs& ph) { ph.addNamesToSet({1}); });
  s.phigs.setPickFilter(W1, Filter{NameSet::of({1}), {}});
  replaceRootTransform(s, translate3({0.1, 0, 0}));
  s.show();
  replaceRootTransform(s, translate3({0.2, 0.05, 0}));
  s.show();
  ASSERT_EQ(s.ws().lastUpdate().movedChunks, 2);
  // Instance 1 (the square at 0.1..0.106) now lies at x 0.3..0.306, y 0.15..0.156.
  const auto picked = s.phigs.pick(W1, 0.303, 0.153);
  ASSERT_TRUE(picked.value.has_value());
  ASSERT_EQ(picked.value->size(), 3u);
  EXPECT_EQ((*picked.value)[0].structure, Root);
  EXPECT_EQ((*picked.value)[1].structure, Grid);
  EXPECT_EQ((*picked.value)[0].element, 4);                        // ADD NAMES, LABEL, transform, EXECUTE
  EXPECT_EQ((*picked.value)[1].element, 2);                        // EXECUTE of instance 1
  EXPECT_FALSE(s.phigs.pick(W1, 0.103, 0.103).value.has_value());  // where it was
}
