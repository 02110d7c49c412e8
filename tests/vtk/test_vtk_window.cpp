// The interactive vtk-window workstation. Needs an X display: CTest runs this executable
// under `xvfb-run -a` (see CMakeLists.txt); the rest of the VTK tests need no display. The
// display also lets the offscreen workstation take its GLX path, compared here with EGL.
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>

#include <cstdlib>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

VtkWorkstation& openWindow(Session& s) {
  EXPECT_TRUE(displayAvailable()) << displayUnavailableReason();
  EXPECT_EQ(s.phigs.openWorkstation(W1, windowType), ErrorCode::None);
  s.phigs.setColourRepresentation(W1, 2, {1, 0, 0});
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea(square(0.4, 0.4, 0.6, 0.6));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  return s.ws();
}

}  // namespace

TEST(VtkWindow, ShowsThePostedNetworkInAnXWindow) {
  Session s;
  VtkWorkstation& ws = openWindow(s);
  EXPECT_EQ(ws.mode(), Mode::Window);
  EXPECT_EQ(ws.type(), "vtk-window");
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.5), red);
  EXPECT_EQ(count(image, red), 120 * 120);
}

TEST(VtkWindow, AMessageIsShownInTheWindowUntilTheNext) {
  Session s;
  VtkWorkstation& ws = openWindow(s);
  const Image before = s.show();
  ASSERT_EQ(s.phigs.message(W1, "Pick the square"), ErrorCode::None);
  const Image shown = ws.capture();  // the window was drawn again at once
  const int changed = differingPixels(before, shown);
  EXPECT_GT(changed, 150);
  EXPECT_EQ(count(shown, red), 120 * 120);  // over the picture, not instead of it
  int corner = 0;
  for (int y = 0; y <= 30; ++y)
    for (int x = 0; x <= 150; ++x) corner += before.at(x, y) != shown.at(x, y);
  EXPECT_EQ(corner, changed);  // only in the lower left corner
  ASSERT_EQ(s.phigs.message(W1, ""), ErrorCode::None);
  EXPECT_EQ(differingPixels(before, ws.capture()), 0);
}

TEST(VtkWindow, EventLoopRunsTicksThatEditAndTheEditsAreShown) {
  Session s;
  VtkWorkstation& ws = openWindow(s);
  int ticks = 0;
  ws.interact(
      [&] {
        if (++ticks == 1) {  // a program editing while the window is open: REPLACE the square
          s.phigs.openStructure(StructureId{1});
          s.phigs.setEditMode(EditMode::Replace);
          s.phigs.setElementPointer(4);
          s.phigs.fillArea(square(0.0, 0.0, 0.2, 0.2));
          s.phigs.setEditMode(EditMode::Insert);
          s.phigs.closeStructure();
        }
        return ticks < 3;
      },
      5, {});
  EXPECT_EQ(ticks, 3);
  EXPECT_FALSE(ws.closedByUser());
  const Image image = ws.capture();
  EXPECT_EQ(at(image, 0.1, 0.1), red);
  EXPECT_EQ(at(image, 0.5, 0.5), black);
}

TEST(VtkWindow, TrackballRotationFitAllAndHome) {
  Session s;
  VtkWorkstation& ws = openWindow(s);
  s.show();
  ws.rotateCamera(90, 0);  // edge-on: the square is a line
  EXPECT_LT(count(ws.capture(), red), 10 * 120);
  ws.resetCamera();
  EXPECT_EQ(count(ws.capture(), red), 120 * 120);
  ws.fitAll();  // the square fills the window
  EXPECT_GT(count(ws.capture(), red), 300 * 300);
}

TEST(VtkWindow, PickUsesTheCurrentCamera) {
  Session s;
  VtkWorkstation& ws = openWindow(s);
  s.phigs.setPickFilter(W1, Filter{NameSet::of({1}), {}});
  EXPECT_FALSE(s.phigs.pick(W1, 0.2, 0.2).value.has_value());
  ws.fitAll();
  EXPECT_EQ(*s.phigs.pick(W1, 0.2, 0.2).value, (PickPath{{StructureId{1}, 0, 4}}));
}

TEST(VtkWindow, ProcessEventsReturnsAfterItsTime) {
  Session s;
  VtkWorkstation& ws = openWindow(s);
  ws.processEvents(30);
  EXPECT_FALSE(ws.closedByUser());
  EXPECT_EQ(at(ws.capture(), 0.5, 0.5), red);
}

TEST(VtkOffscreen, GlxDrawsDashedEdgesOverAHollowBoundaryExactlyAsEgl) {
  // The two offscreen paths (PHIGS_VTK_OFFSCREEN chooses) must give the same pixels where an
  // edge and the hollow boundary coincide: the edge on top, the boundary in its gaps.
  const auto picture = [](const char* path) {
    EXPECT_EQ(setenv("PHIGS_VTK_OFFSCREEN", path, 1), 0);
    Session s;
    VtkWorkstation& ws = s.open();
    unsetenv("PHIGS_VTK_OFFSCREEN");
    EXPECT_EQ(ws.backend(), path);
    hollowAreasWithDashedEdges(s);
    return s.show();
  };
  const Image glx = picture("glx");
  const Image egl = picture("egl");
  for (const Image* image : {&glx, &egl})
    for (const int row : {100, 400}) {
      EXPECT_GE(runs(*image, row, yellow).size(), 20u);
      EXPECT_GE(runs(*image, row, red).size(), 20u);
    }
  EXPECT_EQ(compare(glx, egl, 0).differingPixels, 0u);
  EXPECT_EQ(glx.rgb, egl.rgb);
}

TEST(VtkOffscreen, GlxDrawsAHatchOverACoincidentSolidFillExactlyAsEgl) {
  // Hatch lines lie in the plane of their area, lifted as a HOLLOW boundary is: over a solid
  // fill in the same plane they must win the depth test on both offscreen paths.
  const auto picture = [](const char* path) {
    EXPECT_EQ(setenv("PHIGS_VTK_OFFSCREEN", path, 1), 0);
    Session s;
    VtkWorkstation& ws = s.open();
    unsetenv("PHIGS_VTK_OFFSCREEN");
    EXPECT_EQ(ws.backend(), path);
    s.structure(1, [](Phigs& ph) {
      ph.setInteriorStyle(InteriorStyle::Solid);
      ph.setInteriorColourIndex(4);
      ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
      ph.setInteriorStyle(InteriorStyle::Hatch);
      ph.setInteriorStyleIndex(5);
      ph.setInteriorColourIndex(2);
      ph.fillArea(square(0.1, 0.1, 0.9, 0.9));
    });
    s.phigs.postStructure(W1, StructureId{1}, 0.5);
    return s.show();
  };
  const Image glx = picture("glx");
  const Image egl = picture("egl");
  for (const Image* image : {&glx, &egl}) {
    EXPECT_NEAR(static_cast<double>(runs(*image, 8 * 37 + 4, red).size()), 60.0, 1.0);
    EXPECT_GT(count(*image, blue), 100000);
  }
  EXPECT_EQ(compare(glx, egl, 0).differingPixels, 0u);
}
