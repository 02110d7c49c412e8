// The shipped structure programs draw well: every primitive of the numeric programs lies in
// the unit NPC cube that the default view shows, and every program uses colours, polylines,
// fill areas, markers and text.
#include "script_test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <set>

using namespace phigs;
using namespace phigs::script;

namespace {

/// 2D primitives are embedded at z = 0.
template <class T>
Point3 lift(const T& point) {
  if constexpr (requires { point.z; })
    return Point3(point.x, point.y, point.z);
  else
    return Point3(point.x, point.y, 0);
}

/// Records the primitive types drawn and every point that lands outside [0,1]^3.
struct Extent : TraversalObserver {
  std::set<ElementType> primitiveTypes;
  std::vector<std::string> outside;

  void check(const Point3& p, const TraversalState& s, const TraversalContext& at) {
    const auto r = transformPoint3(p, s.composite());
    for (double v : {r.value.x, r.value.y, r.value.z})
      if (!r || v < 0.0 || v > 1.0)
        outside.push_back("structure " + std::to_string(toInt(at.structure)) + " element " +
                          std::to_string(at.element));
  }
  void primitive(const TraversalContext& at, const Element& e, const TraversalState& s) override {
    primitiveTypes.insert(typeOf(e));
    std::visit(
        [&](const auto& p) {
          if constexpr (requires { p.points; }) {
            for (const auto& point : p.points) check(lift(point), s, at);
          } else if constexpr (requires { p.sets; }) {
            for (const auto& set : p.sets)
              for (const auto& point : set) check(lift(point), s, at);
          } else if constexpr (requires { p.position; }) {
            check(lift(p.position), s, at);
          }
        },
        e);
  }
};

}  // namespace

class NumericProgram : public ::testing::TestWithParam<const char*> {};

TEST_P(NumericProgram, EveryPrimitiveLiesInsideTheUnitNpcCube) {
  test::ScriptRun run;
  run(test::sourceFile(std::string("structures/") + GetParam() + ".phs"));
  ASSERT_EQ(run.err.str(), "");
  ASSERT_NE(run.phigs.workstation(WorkstationId{1}), nullptr);
  Extent extent;
  Traverser(run.phigs.store()).traversePosted(*run.phigs.workstation(WorkstationId{1}), extent);
  EXPECT_TRUE(extent.outside.empty()) << extent.outside.size() << " points outside, first in "
                                      << extent.outside.front();
  EXPECT_TRUE(extent.primitiveTypes.contains(elementType<Polyline3>));
  EXPECT_TRUE(extent.primitiveTypes.contains(elementType<Polymarker3>));
  EXPECT_TRUE(extent.primitiveTypes.contains(elementType<FillArea3>));
  EXPECT_TRUE(extent.primitiveTypes.contains(elementType<Text3>));
  EXPECT_FALSE(run.phigs.workstation(WorkstationId{1})->colourTable().empty());
}

INSTANTIATE_TEST_SUITE_P(Structures, NumericProgram,
                         ::testing::Values("example_19_1_numeric", "human_body", "car", "robot_arm"));

// euler_vs_slerp.phs draws each tip's trail as markers: they must be where the animation puts
// the tip (the joint's matrix applied to (1, 0, 0)) at each 1/24 of its 4-second cycle.
TEST(AnimatedPrograms, TheEulerAndSlerpTrailsAreWhereTheAnimationPutsTheTips) {
  test::ScriptRun run;
  run(test::sourceFile("structures/euler_vs_slerp.phs"));
  for (const int arm : {10, 20}) {
    const auto& elements = run.phigs.store().find(StructureId{arm})->elements();
    const Polymarker3* trail = nullptr;
    int joint = 0;
    for (std::size_t i = 0; i < elements.size(); ++i) {
      if (const auto* m = std::get_if<Polymarker3>(&elements[i])) trail = m;
      if (const auto* l = std::get_if<Label>(&elements[i]); l && l->label == 1) joint = static_cast<int>(i) + 1;
    }
    ASSERT_NE(trail, nullptr);
    ASSERT_EQ(trail->points.size(), 23u);
    double offCircle = 0;
    for (int k = 1; k <= 23; ++k) {
      run.interpreter.animation().apply(run.phigs, 4.0 * k / 24);
      const Matrix4& m = std::get<SetLocalTransformation3>(elements[static_cast<std::size_t>(joint)]).matrix;
      const Point3 tip = transformPoint3(Point3(1, 0, 0), m).value;
      const Point3& marker = trail->points[static_cast<std::size_t>(k - 1)];
      EXPECT_LT(glm::length(tip - marker), 1e-4) << "structure " << arm << " at " << k << "/24";
      offCircle = std::max(offCircle, std::abs(tip.x + tip.y + tip.z - 1) / std::sqrt(3.0));
    }
    if (arm == 10)
      EXPECT_LT(offCircle, 1e-12);  // SLERP: on the circle x + y + z = 1
    else
      EXPECT_GT(offCircle, 0.4);  // Euler angles: up to 0.42 off it
  }
}

// human_body.phs: each thigh (20 left, 22 right) has its own knee above the shared shin, so
// the knees bend in turn: the right one in the first half of the 1.2-second step, the left one
// in the second, each by about 30° at its quarter and straight (4° spread) half a step later.
TEST(AnimatedPrograms, TheWalkingFigureBendsEachKneeInItsOwnHalfOfTheStep) {
  test::ScriptRun run;
  run(test::sourceFile("structures/human_body.phs"));
  const auto kneeBend = [&](int thigh) {  // the angle between the shin and the thigh, degrees
    const auto& elements = run.phigs.store().find(StructureId{thigh})->elements();
    for (std::size_t i = 0; i + 1 < elements.size(); ++i)
      if (const auto* l = std::get_if<Label>(&elements[i]); l && l->label == 1) {
        const Matrix4& m = std::get<SetLocalTransformation3>(elements[i + 1]).matrix;
        const Vector3 shin = glm::normalize(Vector3(m * glm::dvec4(0, -1, 0, 0)));
        return glm::degrees(std::acos(std::clamp(-shin.y, -1.0, 1.0)));
      }
    ADD_FAILURE() << "no knee in structure " << thigh;
    return 0.0;
  };
  run.interpreter.animation().apply(run.phigs, 0.3);  // fraction 0.25
  EXPECT_NEAR(kneeBend(22), 30.26, 0.05);
  EXPECT_NEAR(kneeBend(20), 4.0, 1e-6);
  run.interpreter.animation().apply(run.phigs, 0.9);  // fraction 0.75
  EXPECT_NEAR(kneeBend(20), 30.26, 0.05);
  EXPECT_NEAR(kneeBend(22), 4.0, 1e-6);
}

// kb_spline.phs draws each ball's path as a polyline of 41 points: they must be the values its
// interpolator sends at the fractions 0, 1/40, …, 1 of the 3-second clock.
TEST(AnimatedPrograms, TheKochanekBartelsCurvesAreThePathsTheirInterpolatorsGive) {
  test::ScriptRun run;
  run(test::sourceFile("structures/kb_spline.phs"));
  const char* names[] = {"linear", "catmull_rom", "tight", "round", "post_shoot", "pre_shoot", "box", "inverted"};
  std::vector<std::vector<Point3>> curves;
  for (int panel = 0; panel < 8; ++panel) {
    const Polyline3* curve = nullptr;
    for (const Element& e : run.phigs.store().find(StructureId{11 + panel})->elements())
      if (const auto* p = std::get_if<Polyline3>(&e); p && p->points.size() == 41) curve = p;
    ASSERT_NE(curve, nullptr) << names[panel];
    curves.push_back(curve->points);
    for (int k = 0; k <= 40; ++k) {
      const auto values = run.interpreter.animation().valuesAt(3.0 * k / 40);
      const Vector3 at = std::get<Vector3>(values.at(std::string(names[panel]) + "_ball.translation"));
      EXPECT_LT(glm::length(at - curve->points[static_cast<std::size_t>(k)]), 1e-4)
          << names[panel] << " at " << k << "/40";
    }
  }
  // The settings differ where they should: every curve but the linear one leaves the chords.
  for (std::size_t panel = 1; panel < curves.size(); ++panel) EXPECT_NE(curves[panel], curves[0]) << names[panel];
}
