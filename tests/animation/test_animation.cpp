// Animations edit the store through the PHIGS editing model: routes from time sensors through
// interpolators to transformation elements (after a LABEL) and colour table entries.
#include <phigs/animation/animation.hpp>

#include <gtest/gtest.h>

#include <numbers>

using namespace phigs;
using namespace phigs::animation;

namespace {
constexpr double pi = std::numbers::pi;
constexpr StructureId Arm{1}, Hand{2};
constexpr WorkstationId W{1};

struct NullWorkstation : Workstation {
  using Workstation::Workstation;
};

/// Structure 1: LABEL 10, SET LOCAL TRANSFORMATION 3 (identity, PRECONCATENATE), EXECUTE 2.
struct Fixture {
  Phigs phigs;
  std::vector<ErrorCode> errors;
  Fixture() {
    phigs.setErrorHandler([this](ErrorCode code, std::string_view) { errors.push_back(code); });
    phigs.registerWorkstationType(
        "null", [](WorkstationId id, const std::string&) { return std::make_unique<NullWorkstation>(id, "null"); });
    phigs.openStructure(Hand);
    phigs.polyline3({Point3(0, 0, 0), Point3(1, 0, 0)});
    phigs.closeStructure();
    phigs.openStructure(Arm);
    phigs.label(10);
    phigs.setLocalTransformation3(Matrix4(1.0), ComposeType::Preconcatenate, "start");
    phigs.executeStructure(Hand);
    phigs.closeStructure();
  }
  const Element& element(StructureId id, int position) const {
    return phigs.store().find(id)->elements()[static_cast<std::size_t>(position - 1)];
  }
  Matrix4 matrixOfArm() const { return std::get<SetLocalTransformation3>(element(Arm, 2)).matrix; }
};

/// clock (2 s, from t = 1) → angle (0 → π/2) → the arm's rotation angle about z.
Animation swing(const Phigs& phigs) {
  Animation a;
  a.addTimeSensor("clock", TimeSensor{2.0, 1.0, 0.0, false, true});
  a.addInterpolator("angle", ScalarInterpolator{{0, 1}, {0, pi / 2}});
  a.addTransformationTarget(phigs, "elbow", TransformationTarget{Arm, 10, {}, {0, 0, 1}});
  a.route("clock", "angle");
  a.route("angle", "elbow", TransformField::RotationAngle);
  return a;
}

void expectMatrixNear(const Matrix4& a, const Matrix4& b) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(entry(a, r, c), entry(b, r, c), 1e-12) << r << "," << c;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const AnimationError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Animation, ARouteChainReplacesTheElementAfterTheLabelKeepingItsComposeType) {
  Fixture f;
  const Animation a = swing(f.phigs);
  a.apply(f.phigs, 2.0);  // half way: 45°
  const auto& e = std::get<SetLocalTransformation3>(f.element(Arm, 2));
  expectMatrixNear(e.matrix, rotateZ(pi / 4));
  EXPECT_EQ(e.compose, ComposeType::Preconcatenate);
  EXPECT_EQ(e.name, "elbow");  // symbolic traces show the target
  EXPECT_EQ(f.phigs.store().find(Arm)->size(), 3u);
  a.apply(f.phigs, 3.5);  // after the end: the final value holds
  expectMatrixNear(f.matrixOfArm(), rotateZ(pi / 2));
  EXPECT_TRUE(f.errors.empty());
}

TEST(Animation, TheNetworkAtATimeDependsOnlyOnThatTime) {
  Fixture a, b;
  const Animation one = swing(a.phigs), two = swing(b.phigs);
  one.apply(a.phigs, 2.6);
  one.apply(a.phigs, 1.7);
  two.apply(b.phigs, 1.7);
  EXPECT_EQ(a.element(Arm, 2), b.element(Arm, 2));
  one.apply(a.phigs, 0.5);  // before the clock starts: the element as the program made it
  EXPECT_EQ(a.element(Arm, 2), (Element{SetLocalTransformation3{Matrix4(1.0), ComposeType::Preconcatenate, "start"}}));
}

TEST(Animation, ApplyingLeavesTheOpenStructureElementPointerAndEditModeAsTheyWere) {
  Fixture f;
  const Animation a = swing(f.phigs);
  f.phigs.openStructure(Hand);
  f.phigs.setElementPointer(0);
  f.phigs.setEditMode(EditMode::Insert);
  a.apply(f.phigs, 2.0);
  EXPECT_EQ(f.phigs.inquireOpenStructure(), Hand);
  EXPECT_EQ(f.phigs.inquireElementPointer().value, 0);
  EXPECT_EQ(f.phigs.inquireEditMode(), EditMode::Insert);
  f.phigs.closeStructure();
  f.phigs.openStructure(Arm);  // the target itself open, pointer on the EXECUTE
  f.phigs.setElementPointer(3);
  a.apply(f.phigs, 3.0);
  EXPECT_EQ(f.phigs.inquireOpenStructure(), Arm);
  EXPECT_EQ(f.phigs.inquireElementPointer().value, 3);
  EXPECT_EQ(f.phigs.inquireEditMode(), EditMode::Insert);
  expectMatrixNear(f.matrixOfArm(), rotateZ(pi / 2));
  EXPECT_TRUE(f.errors.empty());
}

TEST(Animation, AnElementAlreadyHoldingItsValueIsNotEdited) {
  Fixture f;
  int edits = 0;
  struct Counting : Workstation {
    int* edits;
    Counting(WorkstationId id, int* e) : Workstation(id, "counting"), edits(e) {}
    void structureChanged(StructureId) override { ++*edits; }
  };
  f.phigs.registerWorkstationType(
      "counting", [&edits](WorkstationId id, const std::string&) { return std::make_unique<Counting>(id, &edits); });
  f.phigs.openWorkstation(W, "counting");
  f.phigs.postStructure(W, Arm, 0.5);
  const Animation a = swing(f.phigs);
  a.apply(f.phigs, 3.0);
  const int afterFirst = edits;
  EXPECT_GT(afterFirst, 0);
  a.apply(f.phigs, 4.0);  // the same final value: nothing to re-traverse
  EXPECT_EQ(edits, afterFirst);
}

TEST(Animation, TransformFieldsComposeInX3DOrderAndVectorRoutesSetThem) {
  Fixture f;
  Animation a;
  a.addTimeSensor("clock", TimeSensor{});
  a.addInterpolator("move", PositionInterpolator{{0, 1}, {{0, 0, 0}, {2, 0, 0}}});
  a.addInterpolator("turn", OrientationInterpolator{{0, 1}, {{{0, 0, 1}, 0}, {{0, 0, 1}, pi}}});
  TransformFields fields;
  fields.centre = Vector3(1, 0, 0);
  fields.scale = Vector3(2, 2, 2);
  a.addTransformationTarget(f.phigs, "joint", TransformationTarget{Arm, 10, fields, {0, 0, 1}});
  a.route("clock", "move");
  a.route("clock", "turn");
  a.route("move", "joint", TransformField::Translation);
  a.route("turn", "joint", TransformField::Rotation);
  a.apply(f.phigs, 0.5);
  // T · C · R · S · C⁻¹ with T = (1,0,0), C = (1,0,0), R = 90° about z, S = 2.
  expectMatrixNear(f.matrixOfArm(), translate3({1, 0, 0}) * translate3({1, 0, 0}) * rotateZ(pi / 2) *
                                        scale3({2, 2, 2}) * translate3({-1, 0, 0}));
  const auto values = a.valuesAt(0.5);
  ASSERT_TRUE(values.contains("joint.translation"));
  EXPECT_DOUBLE_EQ(std::get<Vector3>(values.at("joint.translation")).x, 1.0);
}

TEST(Animation, ColourTargetsSetTheWorkstationsColourTableAndGiveItBack) {
  Fixture f;
  f.phigs.openWorkstation(W, "null");
  const Colour before = f.phigs.inquireColourRepresentation(W, 2).value;
  Animation a;
  a.addTimeSensor("clock", TimeSensor{1.0, 1.0, 0.0, false, true});
  a.addInterpolator("fade", ColourInterpolator{{0, 1}, {{1, 0, 0}, {1, 1, 0}}});
  a.addColourTarget(f.phigs, "paint", ColourTarget{W, 2});
  a.route("clock", "fade");
  a.route("fade", "paint");
  a.apply(f.phigs, 2.0);
  EXPECT_EQ(f.phigs.inquireColourRepresentation(W, 2).value, (Colour{1, 1, 0}));
  a.apply(f.phigs, 0.0);
  EXPECT_EQ(f.phigs.inquireColourRepresentation(W, 2).value, before);
}

TEST(Animation, RoutesBetweenTheWrongTypesOrClosingACycleAreRefused) {
  Fixture f;
  Animation a = swing(f.phigs);
  a.addInterpolator("move", PositionInterpolator{{0, 1}, {{0, 0, 0}, {1, 0, 0}}});
  a.addInterpolator("s1", ScalarInterpolator{{0, 1}, {0, 1}});
  a.addInterpolator("s2", ScalarInterpolator{{0, 1}, {0, 1}});
  EXPECT_EQ(messageOf([&] { a.route("move", "elbow", TransformField::RotationAngle); }),
            "route move -> elbow: 'move' sends a vector, the rotation angle of 'elbow' takes a scalar");
  EXPECT_EQ(messageOf([&] { a.route("move", "s1"); }), "route move -> s1: 'move' sends a vector, 's1' takes a scalar");
  EXPECT_EQ(messageOf([&] { a.route("clock", "elbow"); }),
            "route clock -> elbow: say which field of the transformation it sets");
  EXPECT_EQ(messageOf([&] { a.route("angle", "clock"); }), "route angle -> clock: a time sensor takes no routes");
  EXPECT_EQ(messageOf([&] { a.route("elbow", "s1"); }), "route elbow -> s1: 'elbow' is a target and sends nothing");
  EXPECT_EQ(messageOf([&] { a.route("nobody", "s1"); }), "no animation node is named 'nobody'");
  a.route("s1", "s2");
  EXPECT_EQ(messageOf([&] { a.route("s2", "s1"); }), "route s2 -> s1: it would close a cycle of routes");
  EXPECT_EQ(messageOf([&] { a.route("s1", "s1"); }), "route s1 -> s1: it would close a cycle of routes");
  EXPECT_EQ(messageOf([&] { a.addTimeSensor("s1", TimeSensor{}); }), "'s1' is already the name of an animation node");
  EXPECT_EQ(messageOf([&] {
              a.addTimeSensor("t", TimeSensor{0.0, 0, 0, false, true});
            }),
            "t: the cycle interval must be a positive number of seconds");
  EXPECT_EQ(a.routes().size(), 3u);  // the refused ones were not added
}

TEST(Animation, ATargetMustExistWhenMadeAndAGoneTargetChangesNothing) {
  Fixture f;
  Animation a;
  EXPECT_EQ(messageOf([&] {
              a.addTransformationTarget(f.phigs, "x", TransformationTarget{StructureId{9}, 10, {}, {0, 0, 1}});
            }),
            "x: structure 9 does not exist");
  EXPECT_EQ(messageOf([&] {
              a.addTransformationTarget(f.phigs, "x", TransformationTarget{Arm, 11, {}, {0, 0, 1}});
            }),
            "x: structure 1 has no LABEL 11 followed by an element");
  f.phigs.openStructure(Hand);
  f.phigs.label(5);
  f.phigs.polyline3({Point3(0, 0, 0), Point3(0, 1, 0)});
  f.phigs.closeStructure();
  EXPECT_EQ(messageOf([&] {
              a.addTransformationTarget(f.phigs, "x", TransformationTarget{Hand, 5, {}, {0, 0, 1}});
            }),
            "x: element 3 of structure 2, after LABEL 5, is not a SET LOCAL or GLOBAL TRANSFORMATION");
  EXPECT_EQ(messageOf([&] { a.addColourTarget(f.phigs, "c", ColourTarget{W, 2}); }), "c: workstation 1 is not open");

  // Two targets; the second one's label is deleted: applying fails and the first is unchanged.
  f.phigs.openStructure(Hand);
  f.phigs.setElementPointer(2);
  f.phigs.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);  // LABEL 5 is now followed by it
  f.phigs.closeStructure();
  Animation two = swing(f.phigs);
  two.addTransformationTarget(f.phigs, "wrist", TransformationTarget{Hand, 5, {}, {0, 0, 1}});
  two.route("angle", "wrist", TransformField::RotationAngle);
  f.phigs.openStructure(Hand);
  f.phigs.setElementPointer(2);
  f.phigs.deleteElement();  // LABEL 5
  f.phigs.closeStructure();
  const Element before = f.element(Arm, 2);
  EXPECT_EQ(messageOf([&] { two.apply(f.phigs, 2.0); }),
            "wrist: structure 2 no longer has LABEL 5 followed by the transformation element it had when the "
            "animation was made");
  EXPECT_EQ(f.element(Arm, 2), before);
  EXPECT_TRUE(f.errors.empty());
}

TEST(Animation, TheNaturalDurationIsWhenTheLastNonLoopingSensorStops) {
  Animation a;
  EXPECT_EQ(a.naturalDuration(), 0.0);
  a.addTimeSensor("a", TimeSensor{2.0, 1.0, 0.0, false, true});
  a.addTimeSensor("b", TimeSensor{10.0, 0.0, 0.0, true, true});  // loops: no end
  a.addTimeSensor("c", TimeSensor{5.0, 0.0, 4.0, false, true});  // stopped at 4
  EXPECT_EQ(a.naturalDuration(), 4.0);
}

TEST(Animation, ATwoDimensionalElementGetsTheXyPartOfTheTransform) {
  Fixture f;
  f.phigs.openStructure(Hand);
  f.phigs.label(3);
  f.phigs.setLocalTransformation(Matrix3(1.0), ComposeType::Postconcatenate);
  f.phigs.closeStructure();
  Animation a;
  a.addTimeSensor("clock", TimeSensor{});
  a.addInterpolator("turn", ScalarInterpolator{{0, 1}, {0, pi / 2}});
  TransformFields fields;
  fields.translation = Vector3(1, 2, 5);  // z has no place in a 3×3
  a.addTransformationTarget(f.phigs, "flat", TransformationTarget{Hand, 3, fields, {0, 0, 1}});
  a.route("clock", "turn");
  a.route("turn", "flat", TransformField::RotationAngle);
  a.apply(f.phigs, 0.5);  // 45° about z, then the translation
  const auto& e = std::get<SetLocalTransformation>(f.element(Hand, 3));
  const Matrix3 expected = translate({1, 2}) * rotate(pi / 4);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(e.matrix[c][r], expected[c][r], 1e-12) << r << "," << c;
  EXPECT_EQ(e.compose, ComposeType::Postconcatenate);
  EXPECT_EQ(e.name, "flat");
}
