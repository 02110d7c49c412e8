// Pixel tests: known networks rendered offscreen (MSAA off, so colours are exact) and colours
// asserted at pixel positions computed from NPC coordinates (600×600: pixel = NPC × 600).
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <numbers>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

/// NPC coordinate of the centre of pixel i (lines drawn there light exactly that row/column).
constexpr double px(int i) { return (i + 0.5) / 600.0; }

void solidSquare(Phigs& ph, int colour, double x0, double y0, double x1, double y1) {
  ph.setInteriorStyle(InteriorStyle::Solid);
  ph.setInteriorColourIndex(colour);
  ph.fillArea(square(x0, y0, x1, y1));
}

/// A near red square (z 0.8) traversed first, then a far blue one (z 0.1) overlapping it, the
/// far one with HLHSR identifier `farIdentifier`; both ON when `nearIdentifier` is.
void nearThenFar(Session& s, int nearIdentifier, int farIdentifier) {
  s.structure(1, [&](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setHlhsrIdentifier(nearIdentifier);
    ph.setInteriorColourIndex(2);
    ph.fillArea3({{0.2, 0.2, 0.8}, {0.7, 0.2, 0.8}, {0.7, 0.7, 0.8}, {0.2, 0.7, 0.8}});
    ph.setHlhsrIdentifier(farIdentifier);
    ph.setInteriorColourIndex(4);
    ph.fillArea3({{0.4, 0.4, 0.1}, {0.9, 0.4, 0.1}, {0.9, 0.9, 0.1}, {0.4, 0.9, 0.1}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
}

}  // namespace

TEST(VtkOffscreen, DefaultViewMapsTheUnitNpcSquareOntoTheWholeSurface) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) { solidSquare(ph, 2, 0.25, 0.25, 0.75, 0.75); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  ASSERT_EQ(image.width, 600);
  EXPECT_EQ(image.at(150, 150), red);  // NPC (0.25, 0.25) is pixel 150
  EXPECT_EQ(image.at(449, 449), red);
  EXPECT_EQ(image.at(148, 300), black);
  EXPECT_EQ(image.at(451, 300), black);
  EXPECT_EQ(image.at(300, 451), black);
  EXPECT_EQ(count(image, red), 300 * 300);
}

TEST(VtkOffscreen, BackgroundIsColourZeroAndPrimitivesDefaultToColourOne) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) { ph.polyline({{0.1, px(300)}, {0.9, px(300)}}); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.phigs.setColourRepresentation(W1, 0, {0, 0, 1});
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.5), white);
  EXPECT_EQ(at(image, 0.5, 0.8), blue);
}

TEST(VtkOffscreen, UndefinedColourIndexIsDrawnWithColourOne) {
  Session s;
  s.open();
  s.phigs.setColourRepresentation(W1, 1, {1, 1, 0});
  s.structure(1, [](Phigs& ph) { solidSquare(ph, predefinedColourCount + 20, 0.2, 0.2, 0.8, 0.8); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  EXPECT_EQ(at(s.show(), 0.5, 0.5), yellow);
}

TEST(VtkOffscreen, AColourGivenInHsvIsDrawnAsItsRgbAndAChangeOfModelRecoloursNothing) {
  Session s;
  s.open();
  ASSERT_EQ(s.phigs.setColourModel(W1, ColourModel::Hsv), ErrorCode::None);
  // (hue 1/12, saturation 1, value 1) is RGB (1, 0.5, 0); colour 2 (red) was given in RGB.
  s.phigs.setColourRepresentation(W1, 20, {1.0 / 12, 1, 1});
  s.structure(1, [](Phigs& ph) {
    solidSquare(ph, 20, 0.1, 0.1, 0.4, 0.4);
    solidSquare(ph, 2, 0.6, 0.6, 0.9, 0.9);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  const Rgb hsv = at(image, 0.25, 0.25);
  EXPECT_EQ(hsv[0], 255);
  EXPECT_NEAR(hsv[1], 127.5, 1.0);  // 0.5 of 255, rounded either way
  EXPECT_EQ(hsv[2], 0);
  EXPECT_EQ(at(image, 0.75, 0.75), red);
  EXPECT_EQ(at(image, 0.5, 0.5), black);
}

TEST(VtkOffscreen, CompositeMatrixPlacesEachInstanceOfAnExecutedStructure) {
  Session s;
  s.open();
  s.structure(2, [](Phigs& ph) { solidSquare(ph, 2, 0.0, 0.0, 0.2, 0.2); });
  s.structure(1, [](Phigs& ph) {
    ph.setLocalTransformation3(translate3({0.1, 0.1, 0}), ComposeType::Replace);
    ph.executeStructure(StructureId{2});
    // POSTCONCATENATE: the scale acts after the translation, so the instance moves too.
    ph.setLocalTransformation3(scale3({3, 3, 1}), ComposeType::Postconcatenate);
    ph.executeStructure(StructureId{2});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.2, 0.2), red);    // first instance [0.1, 0.3]²
  EXPECT_EQ(at(image, 0.32, 0.32), red);  // second instance [0.3, 0.9]²
  EXPECT_EQ(at(image, 0.85, 0.85), red);
  EXPECT_EQ(at(image, 0.05, 0.05), black);
  EXPECT_EQ(at(image, 0.95, 0.95), black);
}

TEST(VtkOffscreen, HigherPriorityNetworkIsDrawnOnTopWhereverItsDepthIs) {
  Session s;
  s.open();
  // The red square is nearer the viewer (NPC z 0.9), but priority, not depth, decides.
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea3({{0.2, 0.2, 0.9}, {0.7, 0.2, 0.9}, {0.7, 0.7, 0.9}, {0.2, 0.7, 0.9}});
  });
  s.structure(2, [](Phigs& ph) { solidSquare(ph, 4, 0.4, 0.4, 0.9, 0.9); });
  s.phigs.postStructure(W1, StructureId{1}, 0.2);
  s.phigs.postStructure(W1, StructureId{2}, 0.8);
  Image image = s.show();
  EXPECT_EQ(at(image, 0.55, 0.55), blue);
  EXPECT_EQ(at(image, 0.3, 0.3), red);
  s.phigs.postStructure(W1, StructureId{1}, 0.9);  // reposting changes only the priority
  image = s.show();
  EXPECT_EQ(at(image, 0.55, 0.55), red);
  EXPECT_EQ(at(image, 0.8, 0.8), blue);
  s.phigs.unpostStructure(W1, StructureId{1});
  image = s.show();
  EXPECT_EQ(at(image, 0.3, 0.3), black);
  EXPECT_EQ(at(image, 0.55, 0.55), blue);
}

TEST(VtkOffscreen, InHlhsrModeZbufferTheNearerAreaHidesTheFartherOne) {
  Session s;
  s.open();
  EXPECT_EQ(s.phigs.setHlhsrMode(W1, hlhsrModeZbuffer), ErrorCode::None);
  nearThenFar(s, hlhsrIdentifierOn, hlhsrIdentifierOn);
  const Image image = s.show();
  if (std::getenv("PHIGS_KEEP_PNG")) writePng(image, "hlhsr_zbuffer.png");
  EXPECT_EQ(at(image, 0.55, 0.55), red);
  EXPECT_EQ(at(image, 0.8, 0.8), blue);
  EXPECT_EQ(at(image, 0.3, 0.3), red);
}

TEST(VtkOffscreen, InHlhsrModeNoneWhatIsTraversedLaterIsDrawnOverWhatWasTraversedEarlier) {
  Session s;
  s.open();  // mode NONE (0) from OPEN WORKSTATION
  nearThenFar(s, hlhsrIdentifierOn, hlhsrIdentifierOn);
  const Image image = s.show();
  if (std::getenv("PHIGS_KEEP_PNG")) writePng(image, "hlhsr_none.png");
  EXPECT_EQ(at(image, 0.55, 0.55), blue);
  EXPECT_EQ(at(image, 0.3, 0.3), red);
  EXPECT_EQ(at(image, 0.8, 0.8), blue);
  EXPECT_EQ(at(image, 0.1, 0.1), black);
}

TEST(VtkOffscreen, InHlhsrModeNoneTheBackOfTheClipBoxStillClips) {
  Session s;
  s.open();
  ViewRepresentation3 view;
  view.clipLimits = {0, 1, 0, 1, 0.5, 1};  // back plane at NPC z 0.5
  EXPECT_EQ(s.phigs.setViewRepresentation3(W1, 1, view), ErrorCode::None);
  s.structure(1, [](Phigs& ph) {
    ph.setViewIndex(1);
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea3({{0.2, 0.2, 0.8}, {0.7, 0.2, 0.8}, {0.7, 0.7, 0.8}, {0.2, 0.7, 0.8}});
    ph.setInteriorColourIndex(4);  // behind the back plane
    ph.fillArea3({{0.4, 0.4, 0.1}, {0.9, 0.4, 0.1}, {0.9, 0.9, 0.1}, {0.4, 0.9, 0.1}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.55, 0.55), red);
  EXPECT_EQ(at(image, 0.8, 0.8), black);
}

TEST(VtkOffscreen, InHlhsrModeZbufferIdentifierOffIsDrawnOverWhatWasDrawnBefore) {
  Session s;
  s.open();
  s.phigs.setHlhsrMode(W1, hlhsrModeZbuffer);
  nearThenFar(s, hlhsrIdentifierOn, hlhsrIdentifierOff);  // the far blue one does not take part
  const Image image = s.show();
  if (std::getenv("PHIGS_KEEP_PNG")) writePng(image, "hlhsr_identifier_off.png");
  EXPECT_EQ(at(image, 0.55, 0.55), blue);
  EXPECT_EQ(at(image, 0.3, 0.3), red);
}

TEST(VtkOffscreen, ANewHlhsrModeIsDrawnFromTheNextUpdate) {
  Session s;
  s.open();
  nearThenFar(s, hlhsrIdentifierOn, hlhsrIdentifierOn);
  EXPECT_EQ(at(s.show(), 0.55, 0.55), blue);
  s.phigs.setHlhsrMode(W1, hlhsrModeZbuffer);
  EXPECT_EQ(s.phigs.inquireHlhsrMode(W1).value, (HlhsrModeState{true, hlhsrModeNone, hlhsrModeZbuffer}));
  EXPECT_EQ(at(s.show(), 0.55, 0.55), red);  // UPDATE WORKSTATION made it current
  EXPECT_EQ(s.phigs.inquireHlhsrMode(W1).value, (HlhsrModeState{false, hlhsrModeZbuffer, hlhsrModeZbuffer}));
  s.phigs.setHlhsrMode(W1, hlhsrModeNone);
  s.phigs.redrawAllStructures(W1);
  EXPECT_EQ(at(s.ws(W1).capture(), 0.55, 0.55), blue);
}

TEST(VtkOffscreen, DescribesTheHlhsrModesAndIdentifiersItDraws) {
  Session s;
  const auto f = s.phigs.inquireHlhsrFacilities(offscreenType);
  ASSERT_EQ(f.error, ErrorCode::None);
  EXPECT_EQ(f.value.identifiers, (std::vector<int>{hlhsrIdentifierOff, hlhsrIdentifierOn}));
  EXPECT_EQ(f.value.modes, (std::vector<int>{hlhsrModeNone, hlhsrModeZbuffer}));
  EXPECT_EQ(s.phigs.inquireDynamicsOfWorkstationAttributes(offscreenType).value.hlhsrMode, Dynamics::Irg);
  s.open();
  EXPECT_EQ(s.phigs.setHlhsrMode(W1, 2), ErrorCode::HlhsrModeNotAvailable);
  EXPECT_EQ(s.phigs.inquireHlhsrMode(W1).value, HlhsrModeState{});
}

TEST(VtkOffscreen, SolidLinetypeHasNoGapsAndDashedDottedDashDotHaveGaps) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    for (int type = 1; type <= 4; ++type) {
      ph.setLinetype(type);
      ph.polyline({{0.1, px(60 + 120 * type)}, {0.9, px(60 + 120 * type)}});
    }
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  const auto rowOf = [](int type) { return 60 + 120 * type; };
  const auto solid = runs(image, rowOf(1), white);
  ASSERT_EQ(solid.size(), 1u);
  EXPECT_GE(solid[0], 479);
  const auto dashed = runs(image, rowOf(2), white);
  const auto dotted = runs(image, rowOf(3), white);
  const auto dashDot = runs(image, rowOf(4), white);
  EXPECT_GT(dashed.size(), 20u);  // 480 px at 18 px per period: about 27 dashes
  EXPECT_GT(dotted.size(), dashed.size());
  EXPECT_LE(*std::max_element(dotted.begin(), dotted.end()), 3);
  // Dash-dot alternates long dashes and dots.
  EXPECT_GE(*std::max_element(dashDot.begin(), dashDot.end()), 11);
  EXPECT_LE(*std::min_element(dashDot.begin() + 1, dashDot.end() - 1), 3);
  const int lit = count(image, white, 0, rowOf(2), 599, rowOf(2));
  EXPECT_GT(lit, 280);  // two thirds of 480 px are on
  EXPECT_LT(lit, 360);
}

TEST(VtkOffscreen, DashesKeepTheirScreenLengthUnderATransformation) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setLinetype(2);
    ph.polyline({{0.1, px(180)}, {0.9, px(180)}});
    // The same line, drawn at a tenth of the size and scaled up by 10.
    ph.setLocalTransformation3(scale3({10, 10, 1}), ComposeType::Replace);
    ph.polyline({{0.01, px(420) / 10}, {0.09, px(420) / 10}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(runs(image, 180, white), runs(image, 420, white));
}

TEST(VtkOffscreen, DashesStayOnTheirLineWhenTheCameraRotates) {
  // A line rising out of the display surface, seen by a camera turned about it: dashed, every
  // lit pixel is one of the solid line's (give or take the rasterisation of a cut segment).
  const auto picture = [](int linetype) {
    Session s;
    VtkWorkstation& ws = s.open();
    s.structure(1, [&](Phigs& ph) {
      ph.setLinetype(linetype);
      ph.polyline3({{0.1, 0.3, 0.2}, {0.9, 0.6, 0.8}});
    });
    s.phigs.postStructure(W1, StructureId{1}, 0.5);
    s.phigs.updateWorkstation(W1);
    ws.rotateCamera(10, 40);
    return ws.capture();
  };
  const Image solid = picture(1), dashed = picture(2);
  int lit = 0, offTheLine = 0;
  for (int y = 1; y < 599; ++y)
    for (int x = 1; x < 599; ++x) {
      if (dashed.at(x, y) != white) continue;
      ++lit;
      offTheLine += count(solid, white, x - 1, y - 1, x + 1, y + 1) == 0;
    }
  EXPECT_EQ(offTheLine, 0);
  EXPECT_GT(lit, 150);
  EXPECT_LT(lit, count(solid, white) * 4 / 5);  // with gaps
}

TEST(VtkOffscreen, LinewidthScaleFactorWidensLines) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.polyline({{px(150), 0.1}, {px(150), 0.9}});
    ph.setLinewidthScaleFactor(7);
    ph.setPolylineColourIndex(2);
    ph.polyline({{px(450), 0.1}, {px(450), 0.9}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(count(image, white, 0, 300, 599, 300), 1);
  const int wide = count(image, red, 0, 300, 599, 300);
  EXPECT_GE(wide, 6);
  EXPECT_LE(wide, 8);
}

TEST(VtkOffscreen, MarkersKeepTheirSizeOnScreenWhenTheViewZooms) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setMarkerType(2);
    ph.polymarker({{px(300), px(300)}});
    ph.setPolylineColourIndex(2);
    ph.polyline({{px(270), px(180)}, {px(330), px(180)}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image before = s.show();
  const int markerPixels = count(before, white, 280, 280, 320, 320);
  EXPECT_GE(markerPixels, 15);
  const int lineBefore = count(before, red);
  EXPECT_NEAR(lineBefore, 60, 1);

  // View 1 maps the window [0.25, 0.75]² onto the whole NPC square: a 2× zoom.
  ViewMapping3 mapping;
  mapping.umin = 0.25;
  mapping.umax = 0.75;
  mapping.vmin = 0.25;
  mapping.vmax = 0.75;
  ViewRepresentation3 view;
  view.mapping = evaluateViewMappingMatrix3(mapping).value;
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, view), ErrorCode::None);
  s.phigs.openStructure(StructureId{1});
  s.phigs.setElementPointer(0);
  s.phigs.setViewIndex(1);
  s.phigs.closeStructure();
  const Image zoomed = s.show();
  EXPECT_NEAR(count(zoomed, red), 2 * lineBefore, 2);  // the line doubled in length
  EXPECT_EQ(count(zoomed, white, 280, 280, 320, 320), markerPixels);

  // The camera zoom of the window keeps them too.
  s.ws().zoomCamera(2.0);
  const Image camera = s.ws().capture();
  EXPECT_EQ(count(camera, white, 280, 280, 320, 320), markerPixels);
}

TEST(VtkOffscreen, EachMarkerTypeHasItsOwnShape) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setMarkerSizeScaleFactor(3);
    for (int type = 1; type <= 5; ++type) {
      ph.setMarkerType(type);
      ph.polymarker({{0.1 + 0.18 * (type - 1), 0.5}});
    }
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  std::vector<int> pixels;
  for (int type = 1; type <= 5; ++type) {
    const int cx = static_cast<int>((0.1 + 0.18 * (type - 1)) * 600);
    pixels.push_back(count(image, white, cx - 20, 280, cx + 20, 320));
  }
  EXPECT_EQ(pixels[0], 9);                                            // dot: 3×3, whatever the scale factor
  EXPECT_GT(pixels[1], 40);                                           // plus: two 27 px strokes
  EXPECT_GT(pixels[2], pixels[1]);                                    // asterisk = plus + cross
  EXPECT_GT(pixels[3], 60);                                           // circle
  EXPECT_EQ(image.at(static_cast<int>(0.64 * 600), 300), black);      // circle centre is empty
  EXPECT_EQ(image.at(static_cast<int>(0.82 * 600), 300), white);      // cross centre is lit
  EXPECT_EQ(image.at(static_cast<int>(0.82 * 600) + 8, 300), black);  // ... but not its arms' axis
}

TEST(VtkOffscreen, ConcaveFillAreaLeavesItsNotchEmpty) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea({{0.2, 0.2}, {0.8, 0.2}, {0.8, 0.4}, {0.4, 0.4}, {0.4, 0.8}, {0.2, 0.8}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.6, 0.6), black);
  EXPECT_EQ(at(image, 0.3, 0.7), red);
  EXPECT_EQ(at(image, 0.7, 0.3), red);
  EXPECT_EQ(count(image, red), 360 * 120 + 120 * 240);
}

TEST(VtkOffscreen, FillAreaSetLeavesItsHoleEmpty) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(3);
    ph.fillAreaSet({square(0.2, 0.2, 0.8, 0.8), square(0.4, 0.4, 0.6, 0.6)});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.5), black);
  EXPECT_EQ(at(image, 0.3, 0.3), green);
  EXPECT_EQ(at(image, 0.7, 0.5), green);
  EXPECT_EQ(count(image, green), 360 * 360 - 120 * 120);
}

// Odd-even fill: every pixel is compared with the parity rule at its centre. GLU places
// crossings to about 1e-7 of the area's size, so only a centre within that of an edge could
// come out either way; none of these shapes has one.
namespace {

using Contours = std::vector<std::vector<Point2>>;

Image fillAreaSetImage(const Contours& contours) {
  Session s;
  s.open();
  s.structure(1, [&](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    if (contours.size() == 1)
      ph.fillArea(contours[0]);
    else
      ph.fillAreaSet(contours);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  return s.show();
}

}  // namespace

TEST(VtkOddEvenFill, PentagramFillsItsPointsAndLeavesItsCentreEmpty) {
  const Contours star{pentagram(0.5, 0.5, 0.4)};
  const Image image = fillAreaSetImage(star);
  EXPECT_EQ(at(image, 0.5, 0.5), black);  // the centre pentagon: crossed twice
  EXPECT_EQ(at(image, 0.5, 0.56), black);
  EXPECT_EQ(at(image, 0.5, 0.8), red);  // the top point
  const double s36 = std::sin(std::numbers::pi / 5), c36 = std::cos(std::numbers::pi / 5);
  EXPECT_EQ(at(image, 0.5 - 0.3 * s36, 0.5 - 0.3 * c36), red);    // the point at 234°
  EXPECT_EQ(at(image, 0.5 + 0.3 * s36, 0.5 + 0.3 * c36), black);  // between the points at 18° and 90°
  EXPECT_GT(count(image, red), 10000);
  EXPECT_EQ(parityMismatches(image, star, red), 0);
}

TEST(VtkOddEvenFill, BowTieFillsItsTwoTrianglesOnly) {
  // (No pixel centre lies on its diagonals, which cross at (0.5, 0.475).)
  const Contours bowTie{{{0.2, 0.2}, {0.8, 0.75}, {0.8, 0.2}, {0.2, 0.75}}};
  const Image image = fillAreaSetImage(bowTie);
  EXPECT_EQ(at(image, 0.3, 0.475), red);
  EXPECT_EQ(at(image, 0.7, 0.475), red);
  EXPECT_EQ(at(image, 0.5, 0.3), black);
  EXPECT_EQ(at(image, 0.5, 0.65), black);
  EXPECT_NEAR(count(image, red), 2 * 330 * 180 / 2, 330);  // two triangles, 330 px high, 180 wide
  EXPECT_EQ(parityMismatches(image, bowTie, red), 0);
}

TEST(VtkOddEvenFill, HoleIsEmptyWhicheverWayItIsWound) {
  const auto reversed = [](std::vector<Point2> c) { return std::vector<Point2>(c.rbegin(), c.rend()); };
  for (const bool sameWinding : {true, false}) {
    SCOPED_TRACE(sameWinding ? "hole wound as the outer contour" : "hole wound against it");
    const auto hole = square(0.4, 0.4, 0.6, 0.6);
    const Contours set{square(0.2, 0.2, 0.8, 0.8), sameWinding ? hole : reversed(hole)};
    const Image image = fillAreaSetImage(set);
    EXPECT_EQ(at(image, 0.5, 0.5), black);
    EXPECT_EQ(at(image, 0.3, 0.3), red);
    EXPECT_EQ(count(image, red), 360 * 360 - 120 * 120);
    EXPECT_EQ(parityMismatches(image, set, red), 0);
  }
}

TEST(VtkOddEvenFill, IslandInAHoleIsFilled) {
  const Contours set{square(0.1, 0.1, 0.9, 0.9), square(0.3, 0.3, 0.7, 0.7), square(0.4, 0.4, 0.6, 0.6)};
  const Image image = fillAreaSetImage(set);
  EXPECT_EQ(at(image, 0.2, 0.2), red);
  EXPECT_EQ(at(image, 0.35, 0.5), black);
  EXPECT_EQ(at(image, 0.5, 0.5), red);
  EXPECT_EQ(count(image, red), 480 * 480 - 240 * 240 + 120 * 120);
  EXPECT_EQ(parityMismatches(image, set, red), 0);
}

TEST(VtkOddEvenFill, OverlapOfTwoCrossingContoursIsEmpty) {
  const Contours set{square(0.1, 0.1, 0.6, 0.6), square(0.4, 0.4, 0.9, 0.9)};  // both counter-clockwise
  const Image image = fillAreaSetImage(set);
  EXPECT_EQ(at(image, 0.2, 0.2), red);
  EXPECT_EQ(at(image, 0.8, 0.8), red);
  EXPECT_EQ(at(image, 0.5, 0.5), black);
  EXPECT_EQ(count(image, red), 2 * (300 * 300 - 120 * 120));
  EXPECT_EQ(parityMismatches(image, set, red), 0);
}

TEST(VtkOddEvenFill, FillArea3InATiltedPlanePlacesTheCrossingsOnThePlane) {
  // The pentagram tilted by 60° about x: its plane's major axis is y, so it is tessellated in
  // the z-x plane and the five crossings must be carried back onto the tilted plane.
  const double c = std::cos(std::numbers::pi / 3), s = std::sin(std::numbers::pi / 3);
  std::vector<Point3> tilted;
  Contours seen(1);  // what the default (parallel, along z) view shows
  for (const Point2& p : pentagram(0.5, 0.5, 0.4)) {
    tilted.emplace_back(p.x, 0.5 + (p.y - 0.5) * c, 0.5 + (p.y - 0.5) * s);
    seen[0].emplace_back(p.x, 0.5 + (p.y - 0.5) * c);
  }
  Session session;
  session.open();
  session.structure(1, [&](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(3);
    ph.fillArea3(tilted);
  });
  session.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = session.show();
  EXPECT_EQ(at(image, 0.5, 0.5), black);
  EXPECT_EQ(at(image, 0.5, 0.5 + 0.3 * c), green);
  EXPECT_GT(count(image, green), 5000);
  EXPECT_EQ(parityMismatches(image, seen, green), 0);
}

TEST(VtkOffscreen, InteriorStylesHollowSolidAndEmptyWithEdges) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorColourIndex(2);
    ph.setEdgeColourIndex(5);
    ph.setInteriorStyle(InteriorStyle::Hollow);
    ph.fillArea(square(px(60), px(60), px(180), px(180)));  // boundary in the interior colour
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setEdgeFlag(EdgeFlag::On);
    ph.setEdgewidthScaleFactor(3);
    ph.fillArea(square(px(240), px(60), px(360), px(180)));  // red, yellow edges on top
    ph.setInteriorStyle(InteriorStyle::Empty);
    ph.fillArea(square(px(420), px(60), px(540), px(180)));  // edges only
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.2, 0.2), black);
  EXPECT_EQ(image.at(60, 120), red);
  EXPECT_EQ(at(image, 0.5, 0.2), red);
  EXPECT_EQ(image.at(240, 120), yellow);
  EXPECT_EQ(image.at(239, 120), yellow);  // 3 px wide
  EXPECT_EQ(image.at(241, 120), yellow);
  EXPECT_EQ(image.at(242, 120), red);
  EXPECT_EQ(at(image, 0.8, 0.2), black);
  EXPECT_EQ(image.at(420, 120), yellow);
  EXPECT_NEAR(count(image, red, 0, 0, 200, 599), 4 * 120, 2);  // hollow: just the boundary
}

TEST(VtkOffscreen, DashedEdgesAreDrawnOverTheHollowBoundary) {
  // Boundary and edge lie on the same pixels: the edge must win (it is drawn on the area),
  // the boundary shows in the edge's gaps. test_vtk_window compares this with GLX.
  Session s;
  VtkWorkstation& ws = s.open();
  hollowAreasWithDashedEdges(s);
  const Image image = s.show();
  EXPECT_EQ(ws.backend(), "egl");
  for (const int row : {100, 400}) {
    SCOPED_TRACE(row == 100 ? "1 px edges" : "3 px edges");
    const auto dashes = runs(image, row, yellow);
    EXPECT_GE(dashes.size(), 20u);  // 400 px at 18 px per period: 22 dashes
    for (std::size_t i = 1; i + 1 < dashes.size(); ++i) EXPECT_NEAR(dashes[i], 12, 1);
    const auto gaps = runs(image, row, red);
    EXPECT_GE(gaps.size(), 20u);
    for (std::size_t i = 1; i + 1 < gaps.size(); ++i) EXPECT_NEAR(gaps[i], 6, 1);
    EXPECT_NEAR(count(image, yellow, 0, row, 599, row), 400 * 2 / 3, 12);
  }
}

TEST(VtkOffscreen, TextIsDrawnAtItsPositionWithHeightAndUpVector) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setTextColourIndex(3);
    ph.setCharacterHeight(0.1);
    ph.text({0.2, 0.6}, "HI");
    ph.setCharacterUpVector({-1, 0});  // the baseline now points up
    ph.text({0.3, 0.1}, "HI");
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  const int total = count(image, green);
  // Upright: above the baseline y = 0.6, cap height 0.1, starting at x = 0.2.
  const int upright = count(image, green, 115, 355, 300, 425);
  EXPECT_GT(upright, 500);
  EXPECT_EQ(count(image, green, 0, 355, 117, 425), 0);
  // Rotated: to the left of x = 0.3, running up from y = 0.1.
  const int rotated = count(image, green, 110, 55, 185, 240);
  EXPECT_EQ(upright + rotated, total);
  EXPECT_EQ(rotated, upright);  // the same glyphs, turned by 90°
}

TEST(VtkOffscreen, Text3LiesInThePlaneOfItsDirectionVectors) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setCharacterHeight(0.2);
    // Text plane spanned by −x and y: the text runs to the left (mirrored).
    ph.text3({0.8, 0.4, 0.5}, {Vector3(-1, 0, 0), Vector3(0, 1, 0)}, "L");
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_GT(count(image, white, 360, 230, 480, 370), 500);
  EXPECT_EQ(count(image, white, 0, 0, 355, 599), 0);
}

namespace {

/// A picture of one TEXT at (x, y) in white, after the attribute calls in `attributes`.
Image textPicture(const std::string& text, const std::function<void(Phigs&)>& attributes = {}, double x = 0.5,
                  double y = 0.5) {
  Session s;
  s.open();
  s.structure(1, [&](Phigs& ph) {
    ph.setCharacterHeight(0.1);  // 60 px
    if (attributes) attributes(ph);
    ph.text({x, y}, text);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  return s.show();
}

}  // namespace

TEST(VtkText, CharacterHeightIsTheCapHeightOfTheFont) {
  const InkBox h = inkBox(textPicture("H"), white);
  EXPECT_NEAR(h.y0, 300, 1);            // on the baseline
  EXPECT_NEAR(h.y1 + 1 - h.y0, 60, 1);  // cap height = character height 0.1
  EXPECT_GE(h.x0, 300);                 // NORMAL = LEFT for path RIGHT: the body starts at the position
  EXPECT_LE(h.x0, 312);                 // the left side bearing only
}

TEST(VtkText, DiacriticsAreDrawnAndEveryCharacterAddsInk) {
  const auto small = [](Phigs& ph) { ph.setCharacterHeight(0.045); };  // 27 px: the string fits
  const std::string plain = "Priklad 19.1: struktura";
  const std::string accented = "Príklad 19.1: štruktúra";
  const Image a = textPicture(plain, small, 0.02);
  const Image b = textPicture(accented, small, 0.02);
  EXPECT_GT(differingPixels(a, b), 40);  // 78 measured: í, š, ú at 27 px
  const InkBox boxA = inkBox(a, white), boxB = inkBox(b, white);
  EXPECT_GT(boxB.pixels, boxA.pixels + 50);  // the acutes and the caron
  EXPECT_LT(boxB.x1, 590);                   // the whole string is in the picture
  // Each character adds ink of its own (no gaps): the picture of the first k+1 characters has
  // more ink than that of the first k, for every character but the spaces.
  const std::u32string chars = U"Príklad 19.1: štruktúra";
  std::size_t bytes = 0;
  int previous = 0;
  for (std::size_t k = 0; k < chars.size(); ++k) {
    bytes += chars[k] < 0x80 ? 1 : 2;
    const int ink = count(textPicture(accented.substr(0, bytes), small, 0.02), white);
    if (chars[k] == U' ') {
      EXPECT_EQ(ink, previous) << "character " << k;
    } else {
      EXPECT_GT(ink, previous + 8) << "character " << k << " draws no ink";
    }
    previous = ink;
  }
  EXPECT_EQ(bytes, accented.size());
  EXPECT_EQ(previous, boxB.pixels);
}

TEST(VtkText, HorizontalAlignmentPutsTheExtentsLeftCentreOrRightAtThePosition) {
  const auto align = [](HorizontalAlignment h) {
    return [h](Phigs& ph) { ph.setTextAlignment({h, VerticalAlignment::Base}); };
  };
  // "HxH": the ink starts and ends a side bearing (≤ 12 px) inside the text extent.
  const InkBox left = inkBox(textPicture("HxH", align(HorizontalAlignment::Left)), white);
  const InkBox centre = inkBox(textPicture("HxH", align(HorizontalAlignment::Centre)), white);
  const InkBox right = inkBox(textPicture("HxH", align(HorizontalAlignment::Right)), white);
  const InkBox normal = inkBox(textPicture("HxH"), white);
  EXPECT_GE(left.x0, 300);
  EXPECT_LE(left.x0, 312);
  EXPECT_LE(right.x1, 300);
  EXPECT_GE(right.x1, 288);
  EXPECT_NEAR(centre.centreX(), 300, 1.5);  // H's bearings are symmetric
  EXPECT_EQ(normal.x0, left.x0);            // NORMAL on path RIGHT is LEFT
  const int width = left.x1 - left.x0;
  EXPECT_NEAR(right.x1 - right.x0, width, 1);
  EXPECT_NEAR(centre.x1 - centre.x0, width, 1);
  // Path LEFT: NORMAL is RIGHT, the text extent ends at the position.
  const InkBox pathLeft = inkBox(textPicture("HxH", [](Phigs& ph) { ph.setTextPath(TextPath::Left); }), white);
  EXPECT_LE(pathLeft.x1, 300);
  EXPECT_GE(pathLeft.x1, 288);
}

TEST(VtkText, VerticalAlignmentPutsTopCapHalfBaseOrBottomAtThePosition) {
  const auto align = [](VerticalAlignment v) {
    return [v](Phigs& ph) { ph.setTextAlignment({HorizontalAlignment::Left, v}); };
  };
  // "H" spans exactly the baseline to the cap line (60 px); DejaVu Sans's top line (ascender)
  // is 1901/1493 cap heights up, its bottom line (descender) 483/1493 down.
  const InkBox base = inkBox(textPicture("H", align(VerticalAlignment::Base)), white);
  const InkBox cap = inkBox(textPicture("H", align(VerticalAlignment::Cap)), white);
  const InkBox half = inkBox(textPicture("H", align(VerticalAlignment::Half)), white);
  const InkBox top = inkBox(textPicture("H", align(VerticalAlignment::Top)), white);
  const InkBox bottom = inkBox(textPicture("H", align(VerticalAlignment::Bottom)), white);
  EXPECT_NEAR(base.y0, 300, 1);
  EXPECT_NEAR(cap.y1 + 1, 300, 1);
  EXPECT_NEAR(half.centreY(), 300, 1);
  EXPECT_NEAR(top.y1 + 1, 300 - 60 * (1901.0 / 1493 - 1), 1.5);
  EXPECT_NEAR(bottom.y0, 300 + 60 * 483.0 / 1493, 1.5);
  const InkBox normal = inkBox(textPicture("H"), white);
  EXPECT_EQ(normal.y0, base.y0);  // NORMAL on path RIGHT is BASE
}

TEST(VtkText, OnPathDownNormalAlignmentIsCentreTop) {
  const InkBox down = inkBox(textPicture("HH", [](Phigs& ph) { ph.setTextPath(TextPath::Down); }), white);
  EXPECT_NEAR(down.centreX(), 300, 1.5);
  EXPECT_NEAR(down.y1 + 1, 300 - 60 * (1901.0 / 1493 - 1), 1.5);  // the top line at the position
  // Two bodies one above the other: baseline to baseline is top − bottom = 2384/1493 cap heights.
  EXPECT_NEAR(down.y1 + 1 - down.y0, 60 + 60 * 2384.0 / 1493, 1.5);
  const InkBox up = inkBox(textPicture("HH", [](Phigs& ph) { ph.setTextPath(TextPath::Up); }), white);
  EXPECT_NEAR(up.y0, 300, 1);  // NORMAL on path UP is CENTRE, BASE
  EXPECT_NEAR(up.centreX(), 300, 1.5);
}

TEST(VtkText, ExpansionFactorTwoDoublesTheInkWidthAndKeepsItsHeight) {
  const InkBox normal = inkBox(textPicture("HHHH", {}, 0.1), white);
  const InkBox wide = inkBox(textPicture(
                                 "HHHH", [](Phigs& ph) { ph.setCharacterExpansionFactor(2); }, 0.1),
                             white);
  const double ratio = double(wide.x1 + 1 - wide.x0) / (normal.x1 + 1 - normal.x0);
  EXPECT_NEAR(ratio, 2.0, 0.03);
  EXPECT_EQ(wide.y1 - wide.y0, normal.y1 - normal.y0);
  EXPECT_NEAR(wide.pixels, 2 * normal.pixels, 0.03 * normal.pixels);
}

TEST(VtkText, CharacterSpacingWidensTheTextBySpacingTimesHeightPerGap) {
  const InkBox normal = inkBox(textPicture("HHHH", {}, 0.1), white);
  const InkBox spaced = inkBox(textPicture(
                                   "HHHH", [](Phigs& ph) { ph.setCharacterSpacing(0.5); }, 0.1),
                               white);
  // Three gaps of 0.5 × 60 px.
  EXPECT_NEAR((spaced.x1 - spaced.x0) - (normal.x1 - normal.x0), 90, 1);
  EXPECT_EQ(spaced.pixels, normal.pixels);
  const InkBox tight = inkBox(textPicture(
                                  "HHHH", [](Phigs& ph) { ph.setCharacterSpacing(-0.1); }, 0.1),
                              white);
  EXPECT_NEAR((normal.x1 - normal.x0) - (tight.x1 - tight.x0), 18, 1);
}

TEST(VtkText, TheThreeFontsDifferAndAnUnavailableFontDrawsFontOne) {
  const auto font = [](int f) { return [f](Phigs& ph) { ph.setTextFont(f); }; };
  const Image sans = textPicture("Ag", font(1), 0.2);
  const Image serif = textPicture("Ag", font(2), 0.2);
  const Image mono = textPicture("Ag", font(3), 0.2);
  EXPECT_GT(differingPixels(sans, serif), 300);
  EXPECT_GT(differingPixels(sans, mono), 300);
  EXPECT_GT(differingPixels(serif, mono), 300);
  EXPECT_EQ(differingPixels(textPicture("Ag", font(7), 0.2), sans), 0);
  EXPECT_EQ(differingPixels(textPicture("Ag", font(0), 0.2), sans), 0);
  EXPECT_EQ(differingPixels(textPicture("Ag", {}, 0.2), sans), 0);  // font 1 is the default
}

TEST(VtkText, InvalidUtf8DrawsTheReplacementCharacter) {
  const Image invalid = textPicture(
      "A\xff"
      "B\xc3",
      {}, 0.2);
  const Image replaced = textPicture(
      "A\xef\xbf\xbd"
      "B\xef\xbf\xbd",
      {}, 0.2);
  EXPECT_EQ(differingPixels(invalid, replaced), 0);
  EXPECT_GT(differingPixels(invalid, textPicture("AB", {}, 0.2)), 100);
  // A character the font lacks draws its .notdef box, not nothing.
  EXPECT_GT(count(textPicture("\xf4\x8f\xbf\xbd", {}, 0.2), white), 100);  // U+10FFFD
}

TEST(VtkText, PrecisionDecidesHowTextIsClippedAtTheWorkstationWindow) {
  const auto precision = [](TextPrecision p) { return [p](Phigs& ph) { ph.setTextPrecision(p); }; };
  // "HHHH" from x = 0.85: the third character crosses x = 1 (600 px), the fourth is outside.
  const InkBox stroke = inkBox(textPicture("HHHH", precision(TextPrecision::Stroke), 0.85), white);
  const InkBox character = inkBox(textPicture("HHHH", precision(TextPrecision::Char), 0.85), white);
  const InkBox string = inkBox(textPicture("HHHH", precision(TextPrecision::String), 0.85), white);
  EXPECT_EQ(stroke.x1, 599);          // cut exactly at the window
  EXPECT_LT(character.x1, 600 - 10);  // only whole characters
  EXPECT_GT(character.pixels, 0);
  EXPECT_LT(character.pixels, stroke.pixels);
  EXPECT_EQ(string.pixels, stroke.pixels);  // the position is inside: drawn, clipped exactly
  // The position outside: STRING draws nothing, STROKE what falls inside.
  const auto outside = [](TextPrecision p) {
    return [p](Phigs& ph) {
      ph.setTextPrecision(p);
      ph.setTextAlignment({HorizontalAlignment::Right, VerticalAlignment::Base});
    };
  };
  EXPECT_EQ(count(textPicture("HHHH", outside(TextPrecision::String), 1.05), white), 0);
  EXPECT_GT(count(textPicture("HHHH", outside(TextPrecision::Stroke), 1.05), white), 500);
}

TEST(VtkText, ATextPrimitiveIsPickedOnItsGlyphsIncludingTheirAccents) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});       // 1
    ph.setPickIdentifier(4);     // 2
    ph.setCharacterHeight(0.2);  // 3
    ph.text({0.2, 0.4}, "Ž");    // 4
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.phigs.setPickFilter(W1, Filter{NameSet::of({1}), {}});
  const Image image = s.show();
  const InkBox z = inkBox(image, white);
  ASSERT_FALSE(z.empty());
  const auto firstInk = [&](int y) {
    for (int x = z.x0; x <= z.x1; ++x)
      if (image.at(x, y) == white) return x;
    return -1;
  };
  const PickPath expected{{StructureId{1}, 4, 4}};
  for (const int y : {static_cast<int>(z.centreY()), z.y1}) {  // the letter, then the caron
    const int x = firstInk(y);
    ASSERT_GE(x, 0) << y;
    const auto picked = s.phigs.pick(W1, (x + 0.5) / 600, (y + 0.5) / 600);
    ASSERT_EQ(picked.error, ErrorCode::None);
    ASSERT_TRUE(picked.value.has_value()) << "row " << y;
    EXPECT_EQ(*picked.value, expected);
  }
  EXPECT_FALSE(s.phigs.pick(W1, 0.1, 0.1).value.has_value());
  EXPECT_FALSE(s.phigs.pick(W1, 0.9, 0.9).value.has_value());
}

TEST(VtkText, AnnotationTextStaysFlatAndNpcSizedAtItsReferencePointPlusOffset) {
  const auto picture = [](const Matrix4& local, int style, const Vector3& offset = {0.2, 0.3, 0}) {
    Session s;
    s.open();
    s.structure(1, [&](Phigs& ph) {
      ph.setLocalTransformation3(local, ComposeType::Replace);
      ph.setAnnotationTextCharacterHeight(0.1);
      ph.setAnnotationStyle(style);
      ph.annotationTextRelative3({0.25, 0.25, 0}, offset, "H");
    });
    s.phigs.postStructure(W1, StructureId{1}, 0.5);
    return s.show();
  };
  // Identity: the reference point is at NPC (0.25, 0.25), the annotation point at (0.45, 0.55).
  const InkBox plain = inkBox(picture(Matrix4(1.0), 1), white);
  EXPECT_NEAR(plain.y0, 330, 1);
  EXPECT_NEAR(plain.y1 + 1 - plain.y0, 60, 1);  // 0.1 NPC whatever the modelling scale
  EXPECT_GE(plain.x0, 270);
  EXPECT_LE(plain.x0, 282);
  // Scaled by 2 about the origin: the reference point moves to NPC (0.5, 0.5), the text keeps
  // its NPC size.
  const InkBox scaled = inkBox(picture(scale3({2, 2, 2}), 1), white);
  EXPECT_NEAR(scaled.y0, 480, 1);
  EXPECT_NEAR(scaled.y1 + 1 - scaled.y0, 60, 1);
  EXPECT_EQ(scaled.x1 - scaled.x0, plain.x1 - plain.x0);
  // Turned by 90° about z and moved back so that the reference point lands where it was: the
  // same picture, the text stays upright.
  const Image turned = picture(translate3({0.5, 0, 0}) * rotateZ(std::numbers::pi / 2), 1);
  EXPECT_EQ(differingPixels(turned, picture(Matrix4(1.0), 1)), 0);
  // Style 2: a lead line from the reference point (150, 150) to the annotation point (270, 330).
  const Image lead = picture(Matrix4(1.0), 2);
  EXPECT_GT(count(lead, white, 147, 147, 153, 153), 0);
  EXPECT_GT(count(lead, white, 207, 237, 213, 243), 0);  // its middle
  EXPECT_GT(count(lead, white), plain.pixels + 100);
  EXPECT_EQ(count(picture(Matrix4(1.0), 1), white, 207, 237, 213, 243), 0);
  EXPECT_EQ(differingPixels(picture(Matrix4(1.0), 5), picture(Matrix4(1.0), 1)), 0);  // unavailable: style 1
  // The reference point outside the window: nothing, though the annotation point is inside.
  EXPECT_GT(count(picture(translate3({-0.2, 0, 0}), 1, {0.3, 0.3, 0}), white), 500);
  EXPECT_EQ(count(picture(translate3({-0.3, 0, 0}), 1, {0.3, 0.3, 0}), white), 0);
}

TEST(VtkOffscreen, ViewOrientationAndSetViewIndexTransformTheStructure) {
  Session s;
  s.open();
  ViewRepresentation3 view;
  // Looking from +x onto the y-z plane: VRC u = −z... use the utility, as programs do.
  const auto orientation = evaluateViewOrientationMatrix3({0.5, 0.5, 0.5}, {0, 0, 1}, {1, 0, 0});
  ASSERT_EQ(orientation.error, ErrorCode::None);
  ViewMapping3 mapping;
  mapping.umin = -0.5;
  mapping.umax = 0.5;
  mapping.vmin = -0.5;
  mapping.vmax = 0.5;
  mapping.backPlaneDistance = -0.5;
  mapping.frontPlaneDistance = 0.5;
  view.orientation = orientation.value;
  view.mapping = evaluateViewMappingMatrix3(mapping).value;
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 3, view), ErrorCode::None);
  s.structure(1, [](Phigs& ph) {
    ph.setViewIndex(3);
    solidSquare(ph, 2, 0.6, 0.4, 0.9, 0.6);  // right of centre in world x
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  // The view up vector is world x, so world x points up on the screen and world y left.
  EXPECT_EQ(at(image, 0.5, 0.75), red);
  EXPECT_EQ(at(image, 0.75, 0.5), black);
}

TEST(VtkOffscreen, WorkstationViewportScalesUniformlyToItsLowerLeft) {
  Session s(Options{800, 600, 1, std::nullopt});
  s.open();
  s.structure(1, [](Phigs& ph) { solidSquare(ph, 2, 0.0, 0.0, 1.0, 1.0); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  Image image = s.show();
  // 800×600: the unit square becomes the largest square at the lower left, 600×600.
  EXPECT_EQ(count(image, red), 600 * 600);
  EXPECT_EQ(image.at(599, 300), red);
  EXPECT_EQ(image.at(601, 300), black);
  ASSERT_EQ(s.phigs.setWorkstationViewport3(W1, {0.5, 1.0, 0.0, 0.5, 0, 1}), ErrorCode::None);
  image = s.show();
  EXPECT_EQ(count(image, red), 300 * 300);
  EXPECT_EQ(image.at(401, 1), red);
  EXPECT_EQ(image.at(399, 1), black);
}

TEST(VtkOffscreen, WorkstationWindowSelectsAndClipsPartOfNpc) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    solidSquare(ph, 2, 0.1, 0.1, 0.3, 0.3);
    solidSquare(ph, 3, 0.4, 0.4, 0.9, 0.9);  // partly outside the window
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  ASSERT_EQ(s.phigs.setWorkstationWindow3(W1, {0, 0.5, 0, 0.5, 0, 1}), ErrorCode::None);
  const Image image = s.show();
  EXPECT_EQ(count(image, red), 240 * 240);    // magnified 2×
  EXPECT_EQ(count(image, green), 120 * 120);  // only [0.4, 0.5]² of it remains
}

TEST(VtkOffscreen, ViewClipLimitsClipWhereTheIndicatorsSaySo) {
  Session s;
  s.open();
  ViewRepresentation3 view;
  view.clipLimits = {0.0, 0.5, 0.0, 1.0, 0.0, 1.0};
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, view), ErrorCode::None);
  view.xyClip = false;
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 2, view), ErrorCode::None);
  s.structure(1, [](Phigs& ph) {
    ph.setViewIndex(1);
    solidSquare(ph, 2, 0.1, 0.1, 0.9, 0.4);
    ph.setViewIndex(2);
    solidSquare(ph, 3, 0.1, 0.6, 0.9, 0.9);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.4, 0.2), red);
  EXPECT_EQ(at(image, 0.6, 0.2), black);
  EXPECT_EQ(at(image, 0.6, 0.7), green);
}

TEST(VtkPerspective, LineAndAreaReachingBehindTheEyeAreDrawnUpToTheNearClip) {
  Session s;
  s.open();
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, perspectiveView()), ErrorCode::None);
  s.structure(1, [](Phigs& ph) {
    ph.setViewIndex(1);
    // A line beside the eye, from in front (z = −1) to behind it (z = 4): on screen it runs
    // from NPC (2/3, 0.6) out through the right edge at (1, 0.8).
    ph.setPolylineColourIndex(3);
    ph.polyline3({{0.5, 0.3, -1}, {0.5, 0.3, 4}});
    // A floor below the eye reaching behind it: a trapezoid from NPC y 0.386 down to the bottom.
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea3({{-0.6, -0.4, -1.5}, {0.6, -0.4, -1.5}, {0.6, -0.4, 4}, {-0.6, -0.4, 4}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  const auto near = [&](int x, int y, const Rgb& colour) {
    return count(image, colour, x - 2, y - 2, x + 2, y + 2) > 0;
  };
  EXPECT_TRUE(near(400, 360, green));        // z = −1
  EXPECT_TRUE(near(450, 390, green));        // z = 0
  EXPECT_TRUE(near(525, 435, green));        // z = 2/3
  EXPECT_NEAR(count(image, green), 200, 6);  // one pixel per column from x = 400 to the edge
  // The part behind the eye would project mirrored, from (2/3, 0.6) back towards (1/4, 0.35).
  EXPECT_EQ(count(image, green, 0, 0, 396, 599), 0);
  EXPECT_EQ(at(image, 0.5, 0.2), red);
  EXPECT_EQ(at(image, 0.02, 0.04), red);              // z ≈ 1.2: the floor has spread past the sides
  EXPECT_EQ(at(image, 0.1, 0.3), black);              // beside the floor (its sides are at x = 0.2, 0.8 there)
  EXPECT_EQ(count(image, red, 0, 236, 599, 599), 0);  // nothing above its far edge (y = 231.4)
  EXPECT_GT(count(image, red, 0, 0, 599, 228), 100000);
}

TEST(VtkOffscreen, InvisibilityFilterHidesAndHighlightingFilterHighlights) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    solidSquare(ph, 2, 0.1, 0.1, 0.4, 0.4);
    ph.removeNamesFromSet({1});
    ph.addNamesToSet({2});
    solidSquare(ph, 3, 0.6, 0.6, 0.9, 0.9);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  Image image = s.show();
  EXPECT_EQ(at(image, 0.2, 0.2), red);
  EXPECT_EQ(at(image, 0.7, 0.7), green);
  s.phigs.setInvisibilityFilter(W1, Filter{NameSet::of({1}), {}});
  s.phigs.setHighlightingFilter(W1, Filter{NameSet::of({2}), {}});
  image = s.show();
  EXPECT_EQ(at(image, 0.2, 0.2), black);
  EXPECT_EQ(at(image, 0.7, 0.7), orange);
  s.phigs.setHighlightingFilter(W1, Filter{NameSet::of({2}), NameSet::of({2})});  // exclusion wins
  image = s.show();
  EXPECT_EQ(at(image, 0.7, 0.7), green);
}

TEST(VtkOffscreen, SeveralWorkstationsKeepTheirOwnColourTablesAndPostings) {
  Session s;
  s.open(W1);
  s.open(W2);
  s.phigs.setColourRepresentation(W2, 2, {0, 1, 0});
  s.structure(1, [](Phigs& ph) { solidSquare(ph, 2, 0.2, 0.2, 0.8, 0.8); });
  s.structure(2, [](Phigs& ph) { solidSquare(ph, 4, 0.0, 0.0, 0.1, 0.1); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.phigs.postStructure(W2, StructureId{1}, 0.5);
  s.phigs.postStructure(W2, StructureId{2}, 0.5);
  const Image one = s.show(W1);
  const Image two = s.show(W2);
  EXPECT_EQ(at(one, 0.5, 0.5), red);
  EXPECT_EQ(at(two, 0.5, 0.5), green);
  EXPECT_EQ(at(one, 0.05, 0.05), black);
  EXPECT_EQ(at(two, 0.05, 0.05), blue);
}

TEST(VtkOffscreen, UpdateAndCloseWriteThePngNamedByTheConnection) {
  const auto dir = std::filesystem::temp_directory_path() / "phigs_vtk_png_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string updated = (dir / "update.png").string(), closed = (dir / "close.png").string();
  Session s;
  s.open(W1, updated + "@320x200");
  s.open(W2, closed);
  EXPECT_EQ(s.ws(W1).width(), 320);
  EXPECT_EQ(s.ws(W1).height(), 200);
  EXPECT_EQ(s.ws(W1).outputPath(), updated);
  s.structure(1, [](Phigs& ph) { solidSquare(ph, 2, 0.2, 0.2, 0.8, 0.8); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.phigs.postStructure(W2, StructureId{1}, 0.5);
  EXPECT_FALSE(std::filesystem::exists(updated));
  s.phigs.updateWorkstation(W1);
  EXPECT_TRUE(std::filesystem::exists(updated));
  EXPECT_FALSE(std::filesystem::exists(closed));
  s.phigs.closeWorkstation(W2);
  EXPECT_TRUE(std::filesystem::exists(closed));
  // A PNG starts with its 8-byte signature.
  std::ifstream png(closed, std::ios::binary);
  char signature[8] = {};
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

TEST(VtkOffscreen, UnwritablePngIsReportedAsTheDeviceError) {
  Session s;
  s.open(W1, "/nonexistent-dir/out.png");
  s.phigs.updateWorkstation(W1);
  EXPECT_EQ(s.ws().lastError(),
            "cannot write '/nonexistent-dir/out.png': cannot create a temporary file in "
            "'/nonexistent-dir': No such file or directory");
}

TEST(VtkOffscreen, OutOfRangeSizeInTheConnectionCannotOpen) {
  Session s;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(s.phigs.openWorkstation(W1, offscreenType, "x.png@0x100"), ErrorCode::WorkstationCannotOpen);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "vtk-offscreen: cannot open workstation 1: workstation size out of range\n");
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0], std::make_pair(ErrorCode::WorkstationCannotOpen, std::string("OPEN WORKSTATION")));
  EXPECT_EQ(s.phigs.workstation(W1), nullptr);
}

TEST(VtkWindow, WithoutADisplayOpenWorkstationFailsWithError55InsteadOfAborting) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  EXPECT_FALSE(displayAvailable());
  EXPECT_EQ(displayUnavailableReason(), "DISPLAY is not set");
  Session s;
  EXPECT_EQ(s.phigs.openWorkstation(W1, windowType), ErrorCode::WorkstationCannotOpen);
  ASSERT_EQ(s.errors.size(), 1u);
  EXPECT_EQ(s.errors[0].first, ErrorCode::WorkstationCannotOpen);
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
}

TEST(VtkOffscreen, RendersWithNoXServerAtAll) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  unsetenv("DISPLAY");
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) { solidSquare(ph, 2, 0.2, 0.2, 0.8, 0.8); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  EXPECT_EQ(at(s.show(), 0.5, 0.5), red);
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
}

TEST(VtkOffscreen, AnExponentialNetworkIsSizedFirstAndNotDrawnWithAWarning) {
  // 60 structures each executing the next twice: 2^60 paths. Structure 2 posted next to it
  // (a square) must still be drawn: the limit is per posted structure.
  Session s;
  s.open();
  for (int i = 10; i < 70; ++i)
    s.structure(i, [i](Phigs& ph) {
      ph.executeStructure(StructureId{i + 1});
      ph.executeStructure(StructureId{i + 1});
    });
  s.structure(2, [](Phigs& ph) { solidSquare(ph, 2, 0.25, 0.25, 0.75, 0.75); });
  s.phigs.postStructure(W1, StructureId{10}, 0.5);
  s.phigs.postStructure(W1, StructureId{2}, 0.4);
  ::testing::internal::CaptureStderr();
  const Image image = s.show();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err,
            "phigs: warning: structure 10 is not drawn: its traversal visits 2.30584e+18 elements "
            "(2.30584e+18 structure instances), more than the 20000000 a picture can hold\n");
  EXPECT_EQ(at(image, 0.5, 0.5), red);
  EXPECT_EQ(s.ws().lastUpdate().primitives, 1u);
}

// ---- Colour table, background and antialiasing

TEST(VtkOffscreen, PredefinedColourTableDrawsTheTraditionalColoursWithoutSetup) {
  Session s;
  ASSERT_EQ(s.phigs.openWorkstation(W1, offscreenType, ""), ErrorCode::None);  // no colours set
  s.structure(1, [](Phigs& ph) {
    solidSquare(ph, 2, 0.0, 0.0, 0.5, 0.5);
    solidSquare(ph, 3, 0.5, 0.0, 1.0, 0.5);
    solidSquare(ph, 4, 0.0, 0.5, 0.5, 1.0);
    solidSquare(ph, 16 + 36 * 5 + 6 * 5, 0.5, 0.5, 1.0, 1.0);  // cube (5, 5, 0): yellow
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.25, 0.25), red);
  EXPECT_EQ(at(image, 0.75, 0.25), green);
  EXPECT_EQ(at(image, 0.25, 0.75), blue);
  EXPECT_EQ(at(image, 0.75, 0.75), yellow);
}

TEST(VtkOffscreen, BackgroundOptionPredefinesIndexZeroAndAContrastingForeground) {
  Options light;
  light.background = Colour{1, 1, 1};
  Session s(light);
  s.open();
  s.structure(1, [](Phigs& ph) { ph.polyline({{0.1, px(300)}, {0.9, px(300)}}); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  Image image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.8), white);
  EXPECT_EQ(at(image, 0.5, 0.5), black);  // index 1 is black on a light background
  EXPECT_EQ(s.phigs.inquireColourRepresentation(W1, 1).value, (Colour{0, 0, 0}));
  // A program's own colour 0 still decides.
  s.phigs.setColourRepresentation(W1, 0, {0, 0, 1});
  image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.8), blue);

  Options dark;
  dark.background = Colour{0.2, 0.2, 0.4};
  Session d(dark);
  d.open();
  EXPECT_EQ(d.phigs.inquireColourRepresentation(W1, 1).value, (Colour{1, 1, 1}));
  EXPECT_EQ(d.show().at(10, 10), (Rgb{51, 51, 102}));
}

TEST(VtkOffscreen, TheDescriptionTableIsWhatTheWorkstationDraws) {
  Options options;
  options.width = 320;
  options.height = 200;
  options.background = Colour{0.2, 0.2, 0.4};
  Session s(options);
  for (const char* type : {offscreenType, windowType}) {
    EXPECT_EQ(s.phigs.inquireWorkstationCategory(type).value, WorkstationCategory::Outin);
    EXPECT_EQ(s.phigs.inquireWorkstationClassification(type).value, WorkstationClassification::Raster);
  }
  const DisplaySpaceSize size = s.phigs.inquireDisplaySpaceSize3(offscreenType).value;
  EXPECT_EQ(size.rasterUnits[0], 320);
  EXPECT_EQ(size.rasterUnits[1], 200);
  ASSERT_EQ(s.phigs.openWorkstation(W1, offscreenType, ""), ErrorCode::None);
  VtkWorkstation& ws = s.ws();
  const Image image = s.show();
  EXPECT_EQ(image.width, size.rasterUnits[0]);
  EXPECT_EQ(image.height, size.rasterUnits[1]);
  // The device coordinates are the surface normalised: a viewport past 1 is outside it.
  const auto dc = size.deviceCoordinates;
  EXPECT_EQ(s.phigs.setWorkstationViewport3(W1, {0, dc[0], 0, dc[1], 0, dc[2]}), ErrorCode::None);
  EXPECT_EQ(s.phigs.setWorkstationViewport3(W1, {0, dc[0] * 1.01, 0, dc[1], 0, dc[2]}),
            ErrorCode::WorkstationViewportOutsideDisplay);
  // Colour 0 (the background every pixel shows) and 1 are the predefined ones.
  const Colour background = s.phigs.inquirePredefinedColourRepresentation(offscreenType, 0).value;
  EXPECT_EQ(background, *options.background);
  EXPECT_EQ(image.at(10, 10), (Rgb{51, 51, 102}));
  EXPECT_EQ(s.phigs.inquireColourRepresentation(W1, 1).value,
            s.phigs.inquirePredefinedColourRepresentation(offscreenType, 1).value);
  // The input devices are the workstation's, and OUTIN means it can pick.
  const auto devices = s.phigs.inquireNumberOfAvailableLogicalInputDevices(offscreenType).value;
  EXPECT_EQ(ws.inputDeviceCounts(), devices);
  EXPECT_EQ(devices, (std::array<int, 6>{1, 1, 1, 1, 1, 1}));
  EXPECT_TRUE(ws.hasPickDevice());
  EXPECT_EQ(s.phigs.inquireInputDeviceState(W1, InputClass::Pick, 2).error, ErrorCode::InputDeviceNotAvailable);
}

TEST(VtkOffscreen, TheDisplayShowsTheColoursItsDescriptionCounts) {
  Session s;
  const ColourFacilities facilities = s.phigs.inquireColourFacilities(offscreenType).value;
  ASSERT_EQ(facilities.colours, 256 * 256 * 256);  // 256 levels of each primary
  s.open();
  s.phigs.setColourRepresentation(W1, 6, {128 / 255.0, 1 / 255.0, 254 / 255.0});
  s.phigs.setColourRepresentation(W1, 7, {129 / 255.0, 2 / 255.0, 253 / 255.0});
  s.structure(1, [](Phigs& ph) {
    solidSquare(ph, 6, 0.0, 0.0, 0.5, 1.0);
    solidSquare(ph, 7, 0.5, 0.0, 1.0, 1.0);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.25, 0.5), (Rgb{128, 1, 254}));  // neighbouring levels stay apart
  EXPECT_EQ(at(image, 0.75, 0.5), (Rgb{129, 2, 253}));
}

TEST(VtkOffscreen, TheDisplayUpdateStateSaysWhatTheNextUpdateWillShow) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) { solidSquare(ph, 2, 0.2, 0.2, 0.8, 0.8); });
  s.phigs.updateWorkstation(W1);
  EXPECT_TRUE(s.phigs.inquireDisplayUpdateState(W1).value.displaySurfaceEmpty);  // nothing posted
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  EXPECT_EQ(s.phigs.inquireDisplayUpdateState(W1).value.visualState, VisualState::Deferred);
  Image image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.5), red);
  DisplayUpdateState state = s.phigs.inquireDisplayUpdateState(W1).value;
  EXPECT_EQ(state.visualState, VisualState::Correct);
  EXPECT_FALSE(state.displaySurfaceEmpty);
  // A change waits for the next frame the device draws (UPDATE, or a frame it draws by itself:
  // capture renders what is pending, as a window's event loop does).
  s.phigs.setColourRepresentation(W1, 2, {0, 0, 1});
  EXPECT_EQ(s.phigs.inquireDisplayUpdateState(W1).value.visualState, VisualState::Deferred);
  EXPECT_EQ(at(s.ws().capture(), 0.5, 0.5), blue);
  EXPECT_EQ(s.phigs.inquireDisplayUpdateState(W1).value.visualState, VisualState::Correct);
  s.phigs.setColourRepresentation(W1, 2, {0, 1, 0});
  EXPECT_EQ(s.phigs.inquireDisplayUpdateState(W1).value.visualState, VisualState::Deferred);
  image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.5), green);
  EXPECT_EQ(s.phigs.inquireDisplayUpdateState(W1).value.visualState, VisualState::Correct);
}

namespace {

/// The light a row (or column) of a grey image emits, in linear units of one full pixel.
double linearInk(const Image& image, int x0, int y0, int x1, int y1) {
  double sum = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      sum += linearFromSrgb(image.at(x, y)[1] / 255.0);
    }
  return sum;
}

Image lines(int supersampling) {
  Options options;
  options.supersampling = supersampling;
  Session s(options);
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.polyline({{0.1, 0.1}, {0.9, 0.6}});          // a shallow diagonal: a staircase when aliased
    ph.polyline({{0.1, px(500)}, {0.9, px(500)}});  // horizontal, 1 px
    ph.setLinewidthScaleFactor(7);
    ph.polyline({{px(100), 0.7}, {px(100), 0.95}});  // vertical, 7 px
    solidSquare(ph, 2, 0.6, 0.7, 0.9, 0.95);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  return s.show();
}

}  // namespace

TEST(VtkOffscreen, SupersamplingSmoothsLinesAndKeepsTheirWidthsLightAndFills) {
  const Image exact = lines(1);
  const Image smooth = lines(3);
  ASSERT_EQ(smooth.width, 600);
  ASSERT_EQ(smooth.height, 600);
  EXPECT_LE(distinctColours(exact), 3u);    // black, white, red
  EXPECT_GE(distinctColours(smooth), 10u);  // 3 x 3 samples: up to 9 grey levels along the diagonal
  // A 1-px line emits about one pixel of light per column either way (linear-light average).
  const double exactInk = linearInk(exact, 300, 490, 300, 510), smoothInk = linearInk(smooth, 300, 490, 300, 510);
  EXPECT_NEAR(exactInk, 1.0, 0.05);
  EXPECT_NEAR(smoothInk, 1.0, 0.2);
  // Line widths scale with the samples: the 7-px line stays about 7 px wide.
  EXPECT_NEAR(linearInk(smooth, 80, 550, 120, 550), 7.0, 1.0);
  EXPECT_NEAR(linearInk(exact, 80, 550, 120, 550), 7.0, 1.0);
  // Inside a fill, colours are exact.
  EXPECT_EQ(at(smooth, 0.75, 0.82), red);
  EXPECT_EQ(at(smooth, 0.3, 0.3), black);
}

TEST(VtkOffscreen, DownsampleAveragesInLinearLight) {
  Image big;
  big.width = 2;
  big.height = 2;
  big.rgb = {255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255, 255};
  const Image small = downsample(big, 2);
  ASSERT_EQ(small.width, 1);
  ASSERT_EQ(small.height, 1);
  EXPECT_EQ(small.at(0, 0), (Rgb{188, 188, 188}));  // half the light is sRGB 188, not 128
  EXPECT_EQ(downsample(big, 1).rgb, big.rgb);
}

// ---- Modelling clipping: primitives traversed with CLIP are cut by the WC half-spaces, which
// the composite transformation current at SET MODELLING CLIPPING VOLUME placed.

namespace {
/// Saves the frame for a person to look at (PHIGS_TEST_PICTURES=dir), as the docs pictures are.
void keepPicture(VtkWorkstation& ws, const std::string& name) {
  if (const char* dir = std::getenv("PHIGS_TEST_PICTURES")) {
    EXPECT_EQ(ws.writePng(std::string(dir) + "/" + name), "");
  }
}
/// Rotation by 90° about the NPC centre: MC (x, y) → WC (1 − y, x).
Matrix4 quarterTurnAboutTheCentre() {
  return translate3({0.5, 0.5, 0}) * rotateZ(std::numbers::pi / 2) * translate3({-0.5, -0.5, 0});
}
}  // namespace

TEST(VtkModellingClipping, AHalfSpaceSetUnderARotationCutsWhereTheRotationPutsIt) {
  Session s;
  s.open();
  s.structure(2, [](Phigs& ph) {
    // Keep MC x ≤ 0.5: under the quarter turn that is WC y ≤ 0.5 (the lower half), not x ≤ 0.5.
    ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0.5, 0, 0}, {-1, 0, 0}}});
    ph.setModellingClippingIndicator(ClippingIndicator::Clip);
    solidSquare(ph, 2, 0.1, 0.1, 0.9, 0.9);
    ph.setPolylineColourIndex(3);
    ph.polyline({{0.1, 1 - px(570)}, {0.9, 1 - px(570)}});  // WC x = pixel column 570, y 0.1 … 0.9
  });
  s.structure(1, [](Phigs& ph) {
    ph.setLocalTransformation3(quarterTurnAboutTheCentre(), ComposeType::Replace);
    ph.executeStructure(StructureId{2});
    // After the return: NOCLIP and all of WC again. Still under the quarter turn, this is WC
    // y 0.9 … 0.98, where the child's volume (WC y ≤ 0.5) would cut it all away.
    solidSquare(ph, 4, 0.9, 0.02, 0.98, 0.98);
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  keepPicture(s.ws(), "modelling_clipping_rotated.png");
  EXPECT_EQ(at(image, 0.5, 0.3), red);
  EXPECT_EQ(at(image, 0.7, 0.3), red);
  EXPECT_EQ(at(image, 0.3, 0.3), red);
  EXPECT_EQ(at(image, 0.5, 0.7), black);
  EXPECT_EQ(at(image, 0.3, 0.7), black);  // kept if the plane were not rotated
  EXPECT_EQ(at(image, 0.7, 0.7), black);
  EXPECT_EQ(at(image, 0.5, 0.49), red);  // the cut is at y = 0.5 within a pixel
  EXPECT_EQ(at(image, 0.5, 0.51), black);
  // The line x = 0.95 (the rotated MC y) is drawn below the cut only.
  EXPECT_GT(count(image, green, 565, 80, 575, 290), 150);
  EXPECT_EQ(count(image, green, 565, 310, 575, 599), 0);
  EXPECT_EQ(at(image, 0.1, 0.94), blue);  // the parent's square after the return is whole
  EXPECT_EQ(at(image, 0.9, 0.94), blue);
}

TEST(VtkModellingClipping, IntersectedHalfSpacesCutTogetherAndNoclipOrRestoreDrawsWhole) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setModellingClippingVolume(ModellingClippingOperator::Replace, {{{0.3, 0}, {1, 0}}});     // x ≥ 0.3
    ph.setModellingClippingVolume(ModellingClippingOperator::Intersect, {{{0, 0.6}, {0, -1}}});  // y ≤ 0.6
    ph.setModellingClippingIndicator(ClippingIndicator::Clip);
    solidSquare(ph, 2, 0.1, 0.1, 0.45, 0.9);
    ph.setModellingClippingIndicator(ClippingIndicator::NoClip);
    solidSquare(ph, 3, 0.55, 0.1, 0.65, 0.9);  // NOCLIP: whole
    ph.setModellingClippingIndicator(ClippingIndicator::Clip);
    ph.restoreModellingClippingVolume();  // back to all of WC: whole
    solidSquare(ph, 4, 0.75, 0.1, 0.85, 0.9);
    // Markers are clipped by their position.
    ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0, 0.95, 0}, {0, 1, 0}}});
    ph.setPolymarkerColourIndex(5);
    ph.setMarkerType(2);
    ph.polymarker({{0.2, 0.97}, {0.4, 0.93}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  keepPicture(s.ws(), "modelling_clipping_intersect.png");
  EXPECT_EQ(at(image, 0.4, 0.5), red);
  EXPECT_EQ(at(image, 0.2, 0.5), black);  // x < 0.3
  EXPECT_EQ(at(image, 0.4, 0.7), black);  // y > 0.6
  EXPECT_EQ(at(image, 0.6, 0.8), green);
  EXPECT_EQ(at(image, 0.8, 0.8), blue);
  EXPECT_GT(count(image, yellow, 105, 575, 135, 590), 5);  // the marker above y = 0.95
  EXPECT_EQ(count(image, yellow, 220, 540, 260, 575), 0);  // the one below: dropped
}

TEST(VtkOffscreen, BundledAspectsComeFromTheWorkstationsBundlesAndARedefinitionRedraws) {
  Session s;
  s.open();
  ASSERT_EQ(s.phigs.setPolylineRepresentation(W1, 7, {1, 1.0, 2}), ErrorCode::None);  // red
  s.structure(1, [](Phigs& ph) {
    ph.setPolylineIndex(7);
    ph.setPolylineColourIndex(4);  // the individual colour: blue
    ph.polyline({{0.1, px(150)}, {0.9, px(150)}});
    ph.setIndividualAsf(Aspect::PolylineColourIndex, AspectSourceFlag::Bundled);
    ph.polyline({{0.1, px(300)}, {0.9, px(300)}});  // bundle 7's colour
    ph.setPolylineIndex(99);                        // undefined: bundle 1 (colour 1, white)
    ph.polyline({{0.1, px(450)}, {0.9, px(450)}});
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  Image image = s.show();
  if (const char* dir = std::getenv("PHIGS_BUNDLES_PNG")) writePng(image, std::string(dir) + "/bundles_red.png");
  EXPECT_EQ(image.at(300, 150), blue);
  EXPECT_EQ(image.at(300, 300), red);
  EXPECT_EQ(image.at(300, 450), white);
  EXPECT_EQ(count(image, red), count(image, blue));  // the same line, only its colour differs
  // A new representation after posting: representationChanged redraws with it.
  ASSERT_EQ(s.phigs.setPolylineRepresentation(W1, 7, {1, 1.0, 3}), ErrorCode::None);  // green
  image = s.show();
  if (const char* dir = std::getenv("PHIGS_BUNDLES_PNG")) writePng(image, std::string(dir) + "/bundles_green.png");
  EXPECT_EQ(image.at(300, 300), green);
  EXPECT_EQ(count(image, red), 0);
  EXPECT_EQ(image.at(300, 150), blue);
  EXPECT_EQ(image.at(300, 450), white);
}

TEST(VtkOffscreen, BundledInteriorAndEdgeComeFromTheirBundles) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorIndex(2);  // predefined: SOLID, colour 2 (red)
    ph.setEdgeIndex(2);      // predefined: edges ON, colour 1
    for (Aspect a : {Aspect::InteriorStyle, Aspect::InteriorColourIndex, Aspect::EdgeFlag, Aspect::EdgeColourIndex})
      ph.setIndividualAsf(a, AspectSourceFlag::Bundled);
    ph.fillArea(square(0.2, 0.2, 0.8, 0.8));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image image = s.show();
  EXPECT_EQ(at(image, 0.5, 0.5), red);      // individually the area is HOLLOW: nothing inside
  EXPECT_GT(count(image, white), 4 * 300);  // the edges, in colour 1
}

namespace {
/// Pixels that differ between two pictures inside [x0, x1] × [y0, y1].
int differingIn(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) n += a.at(x, y) != b.at(x, y);
  return n;
}
}  // namespace

TEST(VtkOffscreen, AMessageIsDrawnOverThePictureUntilTheNext) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) { solidSquare(ph, 2, 0.0, 0.0, 0.5, 0.5); });  // red under the corner
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const Image before = s.show();
  ASSERT_EQ(s.phigs.message(W1, "Pick the arm"), ErrorCode::None);
  const Image shown = s.ws().capture();
  // One line of text in colour 1 (white) over the red square, in the lower left corner only.
  const int corner = differingIn(before, shown, 0, 0, 150, 30);
  EXPECT_GT(corner, 150);
  EXPECT_EQ(differingPixels(before, shown), corner);
  // Antialiased glyphs: count the pixels the text made light (all channels above half).
  int light = 0;
  for (int y = 0; y <= 30; ++y)
    for (int x = 0; x <= 150; ++x) {
      const Rgb p = shown.at(x, y);
      light += p[0] > 128 && p[1] > 128 && p[2] > 128;
    }
  EXPECT_GT(light, 40);
  // The next message replaces it; an empty one leaves the picture as it was.
  ASSERT_EQ(s.phigs.message(W1, "Go"), ErrorCode::None);
  const Image next = s.ws().capture();
  EXPECT_GT(differingPixels(before, next), 20);
  EXPECT_LT(differingPixels(before, next), corner / 2);
  ASSERT_EQ(s.phigs.message(W1, ""), ErrorCode::None);
  EXPECT_EQ(differingPixels(before, s.ws().capture()), 0);
  EXPECT_EQ(s.ws().messages(), (std::vector<std::string>{"Pick the arm", "Go", ""}));
  // The picture below still changes as structures do, and the message stays on top.
  s.phigs.openStructure(StructureId{1});
  s.phigs.emptyStructure(StructureId{1});
  solidSquare(s.phigs, 3, 0.0, 0.0, 0.5, 0.5);
  s.phigs.closeStructure();
  const Image repainted = s.show();
  EXPECT_GT(count(repainted, green), 20000);
  ASSERT_EQ(s.phigs.message(W1, "Pick the arm"), ErrorCode::None);
  const Image over = s.ws().capture();
  const int onGreen = differingIn(repainted, over, 0, 0, 150, 30);  // the same glyphs on green
  EXPECT_NEAR(onGreen, corner, corner / 10);
  EXPECT_EQ(differingPixels(repainted, over), onGreen);
}
