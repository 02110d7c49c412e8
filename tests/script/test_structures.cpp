// The shipped structure programs draw well: every primitive of the numeric programs lies in
// the unit NPC cube that the default view shows, and every program uses colours, polylines,
// fill areas, markers and text.
#include "script_test_support.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace phigs;
using namespace phigs::script;

namespace {

/// 2D primitives are embedded at z = 0.
template <class T>
Point3 lift(const T& point) {
  if constexpr (requires { point.z; }) return Point3(point.x, point.y, point.z);
  else return Point3(point.x, point.y, 0);
}

/// Records the primitive types drawn and every point that lands outside [0,1]^3.
struct Extent : TraversalObserver {
  std::set<ElementType> primitiveTypes;
  std::vector<std::string> outside;

  void check(const Point3& p, const TraversalState& s, const TraversalContext& at) {
    const auto r = transformPoint3(p, s.composite());
    for (double v : {r.value.x, r.value.y, r.value.z})
      if (!r || v < 0.0 || v > 1.0)
        outside.push_back("structure " + std::to_string(toInt(at.structure)) + " element " + std::to_string(at.element));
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

} // namespace

class NumericProgram : public ::testing::TestWithParam<const char*> {};

TEST_P(NumericProgram, EveryPrimitiveLiesInsideTheUnitNpcCube) {
  test::ScriptRun run;
  run(test::sourceFile(std::string("structures/") + GetParam() + ".phs"));
  ASSERT_EQ(run.err.str(), "");
  ASSERT_NE(run.phigs.workstation(WorkstationId{1}), nullptr);
  Extent extent;
  Traverser(run.phigs.store()).traversePosted(*run.phigs.workstation(WorkstationId{1}), extent);
  EXPECT_TRUE(extent.outside.empty()) << extent.outside.size() << " points outside, first in " << extent.outside.front();
  EXPECT_TRUE(extent.primitiveTypes.contains(ElementType::Polyline3));
  EXPECT_TRUE(extent.primitiveTypes.contains(ElementType::Polymarker3));
  EXPECT_TRUE(extent.primitiveTypes.contains(ElementType::FillArea3));
  EXPECT_TRUE(extent.primitiveTypes.contains(ElementType::Text3));
  EXPECT_FALSE(run.phigs.workstation(WorkstationId{1})->colourTable().empty());
}

INSTANTIATE_TEST_SUITE_P(Structures, NumericProgram,
                         ::testing::Values("example_19_1_numeric", "human_body", "car", "robot_arm"));
