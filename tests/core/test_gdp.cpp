// The registered GDPs (<phigs/gdp.hpp>): each identifier's points and data record give its conic;
// a form that is not the registered one gives none (stored, not drawn); the outline keeps its
// chords within the tolerance asked for, ends at the arc's end points and closes pies through
// the centre.
#include <phigs/gdp.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using namespace phigs;
constexpr double pi = std::numbers::pi;

double distance(const Point3& a, const Point3& b) { return glm::length(a - b); }

}  // namespace

TEST(Gdp, TheRegisteredIdentifiersAreSunPhigssWithTheirFormsAndAttributeSets) {
  std::vector<int> ids;
  for (const RegisteredGdp& g : registeredGdps()) ids.push_back(g.identifier);
  EXPECT_EQ(ids, (std::vector<int>{-2, -3, -4, -8, -9, -10}));
  EXPECT_EQ(registeredGdp(-2)->points, 1u);
  EXPECT_EQ(registeredGdp(-2)->data, 1u);
  EXPECT_EQ(registeredGdp(-10)->points, 3u);
  EXPECT_EQ(registeredGdp(-10)->data, 3u);
  EXPECT_EQ(registeredGdp(-1), nullptr);
  EXPECT_EQ(registeredGdp(0), nullptr);
  const auto sets = [](int id) {
    const auto s = registeredGdp(id)->attributeSets();
    return std::vector<GdpAttributeSet>(s.begin(), s.end());
  };
  const std::vector<GdpAttributeSet> area{GdpAttributeSet::Interior, GdpAttributeSet::Edge},
      curve{GdpAttributeSet::Polyline};
  for (int id : {-2, -4, -8, -10}) EXPECT_EQ(sets(id), area) << id;
  for (int id : {-3, -9}) EXPECT_EQ(sets(id), curve) << id;
}

TEST(Gdp, ACircleIsItsCentreAndRadiusInThePlaneParallelToModellingXy) {
  const auto c = gdpConic(GeneralizedDrawingPrimitive3{-2, {2}, {{1, 2, 3}}});
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->area);
  EXPECT_TRUE(c->fullTurn());
  EXPECT_EQ(c->centre, Point3(1, 2, 3));
  EXPECT_EQ(c->u, Vector3(2, 0, 0));
  EXPECT_EQ(c->v, Vector3(0, 2, 0));
  for (const Point3& p : gdpOutline(*c, 64)) {
    EXPECT_NEAR(distance(p, c->centre), 2.0, 1e-12);
    EXPECT_EQ(p.z, 3.0);
  }
  EXPECT_EQ(gdpOutline(*c, 64).size(), 64u);  // a full turn: no repeated first point
}

TEST(Gdp, AnArcRunsCounterClockwiseFromItsStartToItsEndAngle) {
  const auto c = gdpConic(GeneralizedDrawingPrimitive{-3, {1, pi / 2, pi}, {{0, 0}}});
  ASSERT_TRUE(c);
  EXPECT_FALSE(c->area);
  EXPECT_NEAR(c->sweep, pi / 2, 1e-15);
  const std::vector<Point3> o = gdpOutline(*c, 10);
  ASSERT_EQ(o.size(), 11u);
  EXPECT_NEAR(distance(o.front(), {0, 1, 0}), 0, 1e-12);
  EXPECT_NEAR(distance(o.back(), {-1, 0, 0}), 0, 1e-12);
  // The end before the start goes on the long way round, through 0.
  const auto wrap = gdpConic(GeneralizedDrawingPrimitive{-3, {1, pi, pi / 2}, {{0, 0}}});
  ASSERT_TRUE(wrap);
  EXPECT_NEAR(wrap->sweep, 1.5 * pi, 1e-12);
}

TEST(Gdp, AClosedArcIsAPieThroughTheCentreOrAChord) {
  const auto pie = gdpConic(GeneralizedDrawingPrimitive{-4, {1, 0, pi / 2, 0}, {{5, 5}}});
  const auto chord = gdpConic(GeneralizedDrawingPrimitive{-4, {1, 0, pi / 2, 1}, {{5, 5}}});
  ASSERT_TRUE(pie && chord);
  EXPECT_EQ(pie->closure, GdpClosure::Pie);
  EXPECT_EQ(chord->closure, GdpClosure::Chord);
  const std::vector<Point3> p = gdpOutline(*pie, 8), q = gdpOutline(*chord, 8);
  EXPECT_EQ(p.size(), 10u);
  EXPECT_EQ(p.back(), Point3(5, 5, 0));
  EXPECT_EQ(q.size(), 9u);  // the area's closing edge is the chord
  EXPECT_FALSE(gdpConic(GeneralizedDrawingPrimitive{-4, {1, 0, pi / 2, 2}, {{5, 5}}}));  // no closure 2
}

TEST(Gdp, AnEllipseIsItsCentreAndTheEndsOfTwoConjugateSemiAxes) {
  const auto e = gdpConic(GeneralizedDrawingPrimitive3{-8, {}, {{0, 0, 0}, {3, 0, 0}, {1, 1, 1}}});
  ASSERT_TRUE(e);
  EXPECT_TRUE(e->area && e->fullTurn());
  EXPECT_EQ(e->u, Vector3(3, 0, 0));
  EXPECT_EQ(e->v, Vector3(1, 1, 1));  // conjugate, not perpendicular: any ellipse in any plane
  const auto arc = gdpConic(GeneralizedDrawingPrimitive{-9, {0, pi}, {{0, 0}, {2, 0}, {0, 1}}});
  ASSERT_TRUE(arc);
  const std::vector<Point3> o = gdpOutline(*arc, 4);
  EXPECT_NEAR(distance(o[2], {0, 1, 0}), 0, 1e-12);
  EXPECT_NEAR(distance(o.back(), {-2, 0, 0}), 0, 1e-12);
  EXPECT_TRUE(gdpConic(GeneralizedDrawingPrimitive{-10, {0, pi, 1}, {{0, 0}, {2, 0}, {0, 1}}}));
}

TEST(Gdp, FormsThatAreNotTheRegisteredOneGiveNoConic) {
  using G = GeneralizedDrawingPrimitive;
  EXPECT_FALSE(gdpConic(G{7, {1}, {{0, 0}}}));                   // not registered
  EXPECT_FALSE(gdpConic(G{-2, {}, {{0, 0}}}));                   // no radius
  EXPECT_FALSE(gdpConic(G{-2, {1}, {{0, 0}, {1, 1}}}));          // two points
  EXPECT_FALSE(gdpConic(G{-2, {0}, {{0, 0}}}));                  // radius 0
  EXPECT_FALSE(gdpConic(G{-2, {-1}, {{0, 0}}}));                 // radius < 0
  EXPECT_FALSE(gdpConic(G{-8, {}, {{0, 0}, {1, 0}, {2, 0}}}));   // collinear axes
  EXPECT_FALSE(gdpConic(G{-9, {0}, {{0, 0}, {1, 0}, {0, 1}}}));  // one angle
  EXPECT_FALSE(gdpConic(G{-3, {1, 0, 1, 0}, {{0, 0}}}));         // a closure on an open arc
}

TEST(Gdp, TheSegmentCountKeepsEveryChordWithinTheTolerance) {
  const auto c = gdpConic(GeneralizedDrawingPrimitive{-2, {1}, {{0, 0}}});
  ASSERT_TRUE(c);
  for (const double radius : {2.0, 10.0, 100.0, 300.0, 2000.0}) {
    const double tolerance = 0.25;
    const int n = gdpSegments(*c, radius, tolerance);
    // The chord's midpoint is the farthest from the circle: r·(1 − cos(π/n)).
    EXPECT_LE(radius * (1 - std::cos(pi / n)), tolerance) << radius;
    EXPECT_GT(radius * (1 - std::cos(pi / (n - 1))), tolerance) << radius;  // and no more chords than that
  }
  EXPECT_EQ(gdpSegments(*c, 0.1, 0.25), 4);      // smaller than the tolerance: the least
  EXPECT_EQ(gdpSegments(*c, 1e12, 0.25), 4096);  // the most
  // A relative outline: within 1/1000 of the radius.
  const auto big = gdpConic(GeneralizedDrawingPrimitive{-2, {50}, {{0, 0}}});
  const std::vector<Point3> o = gdpOutline(*big);
  for (std::size_t i = 0; i < o.size(); ++i)
    EXPECT_GE(glm::length((o[i] + o[(i + 1) % o.size()]) * 0.5), 50 * (1 - 1e-3)) << i;
}
