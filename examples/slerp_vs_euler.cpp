// The lecture notes' point about orientation keys, run through the structure store: two arms
// turn from 0° to 120° about (1,1,1), one by SLERP, one by interpolating roll, pitch and yaw.
// Each is a SET LOCAL TRANSFORMATION 3 after a LABEL, animated by a time sensor and an
// interpolator; the traversal tells where each arm's tip (the x axis) is at each time. SLERP's
// tip stays on the circle x + y + z = 1 (the great circle between the keys); Euler's leaves it.
#include <phigs/animation/animation.hpp>
#include <phigs/traverser.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace phigs;
using namespace phigs::animation;

constexpr StructureId kSlerpArm{1}, kEulerArm{2}, kTip{3};
constexpr int kJoint = 10;  // the label in front of each arm's joint transformation

/// Records where the tip's marker lands in world coordinates, per arm.
struct TipTracker : TraversalObserver {
  Point3 tip{0.0};
  void primitive(const TraversalContext&, const Element& e, const TraversalState& s) override {
    tip = transformPoint3(std::get<Polymarker3>(e).points[0], s.composite()).value;
  }
};

void buildArm(Phigs& ph, StructureId arm) {
  ph.openStructure(arm);
  ph.label(kJoint);
  ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);
  ph.executeStructure(kTip);
  ph.closeStructure();
}

}  // namespace

int main() {
  Phigs ph;
  ph.openStructure(kTip);
  ph.polymarker3({Point3(1, 0, 0)});
  ph.closeStructure();
  buildArm(ph, kSlerpArm);
  buildArm(ph, kEulerArm);

  const double pi = std::numbers::pi;
  Animation a;
  a.addTimeSensor("clock", TimeSensor{1.0, 0.0, 0.0, false, true});  // one second, from t = 0
  a.addInterpolator("slerp", OrientationInterpolator{{0, 1}, {{{0, 0, 1}, 0}, {{1, 1, 1}, 2 * pi / 3}}});
  // Roll 90° and yaw 90°: Rz(90°)·Rx(90°) is the same 120° about (1,1,1).
  a.addInterpolator("euler", EulerOrientationInterpolator{{0, 1}, {{0, 0, 0}, {pi / 2, 0, pi / 2}}});
  a.addTransformationTarget(ph, "slerp joint", TransformationTarget{kSlerpArm, kJoint, {}, {0, 0, 1}});
  a.addTransformationTarget(ph, "euler joint", TransformationTarget{kEulerArm, kJoint, {}, {0, 0, 1}});
  a.route("clock", "slerp");
  a.route("clock", "euler");
  a.route("slerp", "slerp joint", TransformField::Rotation);
  a.route("euler", "euler joint", TransformField::Rotation);

  std::printf("   t | SLERP tip                  off the circle | Euler tip                  off the circle\n");
  for (const double t : {0.0, 0.25, 1.0 / 3, 0.5, 0.75, 1.0}) {
    a.apply(ph, t);  // REPLACE of both joint elements, through the editing model
    std::printf("%4.2f", t);
    for (const StructureId arm : {kSlerpArm, kEulerArm}) {
      TipTracker tracker;
      Traverser(ph.store()).traverse(arm, tracker);
      const Point3 p = tracker.tip;
      std::printf(" | (%7.4f, %7.4f, %7.4f)  %12.4f", p.x, p.y, p.z, std::abs(p.x + p.y + p.z - 1) / std::sqrt(3.0));
    }
    std::printf("\n");
  }
}
