// A tour of the editing model: build an arm (shoulder → elbow → hand), then move the elbow by
// replacing one SET LOCAL TRANSFORMATION element in place, found by its label — the way PHIGS
// programs animate articulated structures.
#include <phigs/phigs.hpp>
#include <phigs/traverser.hpp>

#include <iostream>
#include <numbers>

namespace {

using namespace phigs;

constexpr StructureId kArm{1}, kForearm{2}, kHand{3};
constexpr int kElbowJoint = 100;  // label in front of the elbow's joint transformation

/// Prints where the hand's marker ends up in world coordinates.
struct HandTracker : TraversalObserver {
  void primitive(const TraversalContext& at, const Element& e, const TraversalState& s) override {
    if (at.structure != kHand) return;
    const Point3 p = transformPoint3(std::get<Polymarker3>(e).points[0], s.composite()).value;
    std::cout << "hand at x=" << p.x << " y=" << p.y << '\n';
  }
};

}  // namespace

int main() {
  Phigs ph;
  ph.openStructure(kArm);
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});  // upper arm
  ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Replace);
  ph.label(kElbowJoint);
  ph.setLocalTransformation3(rotateZ(0), ComposeType::Preconcatenate, "elbow");
  ph.executeStructure(kForearm);
  ph.closeStructure();

  ph.openStructure(kForearm);
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Replace);
  ph.executeStructure(kHand);
  ph.closeStructure();

  ph.openStructure(kHand);
  ph.polymarker3({{0, 0, 0}});
  ph.closeStructure();

  HandTracker tracker;
  Traverser traverser(ph.store());
  traverser.traverse(kArm, tracker);  // straight arm: hand at x=2

  // Bend the elbow by 45°: find the joint by its label and replace the element after it.
  ph.openStructure(kArm);
  ph.setElementPointer(0);
  ph.setElementPointerAtLabel(kElbowJoint);
  ph.offsetElementPointer(1);
  ph.setEditMode(EditMode::Replace);
  ph.setLocalTransformation3(rotateZ(std::numbers::pi / 4), ComposeType::Preconcatenate, "elbow");
  ph.closeStructure();
  traverser.traverse(kArm, tracker);  // hand at (1 + cos 45°, sin 45°)

  // Errors are reported with their ISO numbers and change nothing.
  ph.setErrorHandler([](ErrorCode code, std::string_view function) {
    std::cout << "error " << static_cast<int>(code) << " in " << function << '\n';
  });
  ph.setElementPointerAtLabel(kElbowJoint);  // no structure open: error 5
  return 0;
}
