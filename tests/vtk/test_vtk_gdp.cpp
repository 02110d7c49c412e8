// GENERALIZED DRAWING PRIMITIVE (3) on the VTK workstation: a circle fills the analytic disc to
// within the chord tolerance (0.25 device pixels), an arc is a polyline between its end points,
// a circle under a local scale is drawn as the ellipse, the areas take the interior and edge
// attributes, and a GDP the workstation cannot interpret draws nothing. Offscreen, 600 × 600:
// pixel = NPC × 600, pixel (i, j) centred at (i + 0.5, j + 0.5).
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>

#include <cmath>
#include <numbers>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

constexpr double pi = std::numbers::pi;

/// Pixels of `colour` whose centre is farther than `outside` pixels from (cx, cy), and pixels not
/// of `colour` nearer than `inside`.
struct DiscMismatch {
  int outsideInk = 0, missingInside = 0;
};
DiscMismatch compareDisc(const Image& image, const Rgb& colour, double cx, double cy, double inside, double outside) {
  DiscMismatch m;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const bool ink = image.at(x, y) == colour;
      if (ink && d > outside) ++m.outsideInk;
      if (!ink && d < inside) ++m.missingInside;
    }
  return m;
}

/// `colour` within a pixel of NPC point (x, y): a line along a pixel boundary lights either side.
bool near(const Image& image, double x, double y, const Rgb& colour) {
  const int cx = static_cast<int>(x * image.width), cy = static_cast<int>(y * image.height);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (image.at(cx + dx, cy + dy) == colour) return true;
  return false;
}

void post(Session& s) { s.phigs.postStructure(W1, StructureId{1}, 0.5); }

}  // namespace

TEST(VtkGdp, ACircleFillsTheAnalyticDiscToWithinTheChordTolerance) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.generalizedDrawingPrimitive({{0.5, 0.5}}, -2, {0.45});
  });
  post(s);
  const Image image = s.show();
  // Radius 270 pixels: a chord strays at most 0.25 pixels inside, never outside; a 32-gon would
  // miss pixels 1.3 pixels inside the circle.
  const DiscMismatch m = compareDisc(image, red, 300, 300, 270 - 0.75, 270 + 0.75);
  EXPECT_EQ(m.outsideInk, 0);
  EXPECT_EQ(m.missingInside, 0);
  EXPECT_NEAR(count(image, red), pi * 270 * 270, 2 * pi * 270 * 0.5);
}

TEST(VtkGdp, AnArcIsAPolylineFromItsStartToItsEndPoint) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setPolylineColourIndex(3);
    ph.generalizedDrawingPrimitive3({{0.5, 0.5, 0}}, -3, {0.3, 0, pi / 2});  // the first quadrant
  });
  post(s);
  const Image image = s.show();
  const InkBox box = inkBox(image, green);
  ASSERT_FALSE(box.empty());
  // From (0.8, 0.5) to (0.5, 0.8): pixels 480 and 300; one pixel wide.
  EXPECT_NEAR(box.x0, 299, 1);
  EXPECT_NEAR(box.x1, 480, 1);
  EXPECT_NEAR(box.y0, 299, 1);
  EXPECT_NEAR(box.y1, 480, 1);
  // Every green pixel is on the circle of radius 180.
  const DiscMismatch m = compareDisc(image, green, 300, 300, 0, 180 + 1.5);
  EXPECT_EQ(m.outsideInk, 0);
  EXPECT_EQ(compareDisc(image, green, 300, 300, 0, 180 - 1.5).outsideInk, box.pixels);
}

TEST(VtkGdp, ACircleUnderALocalScaleIsDrawnAsTheEllipse) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(4);
    ph.setLocalTransformation3(translate3({0.5, 0.5, 0}) * scale3({1.5, 0.5, 1}), ComposeType::Replace);
    ph.generalizedDrawingPrimitive({{0, 0}}, -2, {0.2});
  });
  post(s);
  const Image image = s.show();
  const InkBox box = inkBox(image, blue);
  // Semi-axes 0.3 and 0.1: 360 × 120 pixels about the centre.
  EXPECT_NEAR(box.x1 - box.x0 + 1, 360, 2);
  EXPECT_NEAR(box.y1 - box.y0 + 1, 120, 2);
  EXPECT_NEAR(box.centreX(), 300, 1);
  EXPECT_NEAR(box.centreY(), 300, 1);
  EXPECT_NEAR(box.pixels, pi * 180 * 60, 2 * pi * 180 * 0.5);
}

TEST(VtkGdp, ClosedArcsUseTheEdgeAttributesAndAPieReachesTheCentre) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Empty);
    ph.setEdgeFlag(EdgeFlag::On);
    ph.setEdgeColourIndex(5);
    ph.generalizedDrawingPrimitive({{0.5, 0.5}}, -4, {0.3, 0, pi / 2, 0});  // pie: two radii and the arc
  });
  post(s);
  const Image image = s.show();
  // The radius along x from the centre to (0.8, 0.5), the arc, the radius down to the centre.
  EXPECT_TRUE(near(image, 0.65, 0.5, yellow));
  EXPECT_TRUE(near(image, 0.5, 0.65, yellow));
  EXPECT_TRUE(near(image, 0.5 + 0.3 * std::cos(pi / 4), 0.5 + 0.3 * std::sin(pi / 4), yellow));
  EXPECT_NE(at(image, 0.6, 0.6), yellow);  // empty inside
  const InkBox box = inkBox(image, yellow);
  EXPECT_NEAR(box.x0, 299, 1);
  EXPECT_NEAR(box.x1, 480, 1);
}

TEST(VtkGdp, AGdpTheWorkstationCannotInterpretDrawsNothing) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.setPolylineColourIndex(2);
    ph.generalizedDrawingPrimitive({{0.5, 0.5}}, 77, {0.3});              // not registered
    ph.generalizedDrawingPrimitive({{0.5, 0.5}, {0.6, 0.6}}, -2, {0.3});  // a circle with two points
    ph.generalizedDrawingPrimitive({{0.5, 0.5}}, -3, {0.3});              // an arc without angles
  });
  post(s);
  EXPECT_EQ(count(s.show(), red), 0);
  EXPECT_TRUE(s.errors.empty());
}

TEST(VtkGdp, TheWorkstationTypesListEveryRegisteredGdp) {
  Session s;
  const auto listed = s.phigs.inquireListOfAvailableGeneralizedDrawingPrimitives3(offscreenType);
  ASSERT_EQ(listed.error, ErrorCode::None);
  EXPECT_EQ(listed.value, (std::vector<int>{-2, -3, -4, -8, -9, -10}));
  EXPECT_EQ(s.phigs.inquireListOfAvailableGeneralizedDrawingPrimitives3(windowType).value, listed.value);
  EXPECT_EQ(s.phigs.inquireGeneralizedDrawingPrimitive3(offscreenType, -9).value,
            std::vector<GdpAttributeSet>{GdpAttributeSet::Polyline});
}
