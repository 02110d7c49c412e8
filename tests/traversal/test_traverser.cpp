// The traversal state list: inheritance into EXECUTE, exact restore on return, binding of
// attributes by primitives, pick paths, posting order and deep networks.
#include <phigs/phigs.hpp>
#include <phigs/trace.hpp>
#include <phigs/traversal_size.hpp>
#include <phigs/traverser.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

using namespace phigs;

namespace {

StructureId S(int id) { return StructureId{id}; }

/// Records what each primitive bound, and every execute/return.
struct Recorder : TraversalObserver {
  struct Bound {
    StructureId structure;
    int element;
    TraversalState state;
    std::vector<PathLevel> path;
  };
  std::vector<Bound> primitives;
  std::vector<std::string> events;
  int maxDepth = 0;
  void beginPosted(StructureId root, const TraversalState&) override {
    events.push_back("post " + std::to_string(toInt(root)));
  }
  void endPosted(StructureId root) override { events.push_back("end " + std::to_string(toInt(root))); }
  void primitive(const TraversalContext& at, const Element&, const TraversalState& s) override {
    primitives.push_back({at.structure, at.element, s, {at.path.begin(), at.path.end()}});
    maxDepth = std::max(maxDepth, at.depth);
  }
  void execute(const TraversalContext& at, StructureId child, const TraversalState&) override {
    events.push_back("execute " + std::to_string(toInt(child)) + " at " + std::to_string(at.element));
  }
  void returned(const TraversalContext& at, StructureId child, const TraversalState&) override {
    events.push_back("return " + std::to_string(toInt(child)) + " to " + std::to_string(toInt(at.structure)));
  }
};

Recorder traverse(const Phigs& ph, StructureId root) {
  Recorder r;
  Traverser(ph.store()).traverse(root, r);
  return r;
}

const std::vector<Point3> kPoint{{0, 0, 0}};

}  // namespace

TEST(Traverser, ChildInheritsParentCompositeAsGlobalAndStartsWithIdentityLocal) {
  // PVT 06.01.02 P10: parent L = T1, child REPLACE L = T2 → child composite T1·T2.
  const Matrix4 t1 = translate3({1, 0, 0}), t2 = scale3({2, 2, 2});
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(t1, ComposeType::Replace);
  ph.executeStructure(S(2));
  ph.polymarker3(kPoint);
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.polymarker3(kPoint);
  ph.setLocalTransformation3(t2, ComposeType::Replace);
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 3u);
  EXPECT_EQ(r.primitives[0].state.global(), t1);
  EXPECT_EQ(r.primitives[0].state.local(), Matrix4(1.0));
  EXPECT_EQ(r.primitives[1].state.composite(), t1 * t2);
  EXPECT_EQ(r.primitives[2].state.local(), t1);  // restored after return
  EXPECT_EQ(r.primitives[2].state.composite(), t1);
}

TEST(Traverser, GlobalTransformationInAChildDiscardsTheInheritedPlacementOnlyThere) {
  const Matrix4 t1 = translate3({1, 0, 0}), tg = rotateZ(0.5), t2 = scale3({3, 3, 3});
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(t1, ComposeType::Replace);
  ph.executeStructure(S(2));
  ph.polymarker3(kPoint);
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.setLocalTransformation3(t2, ComposeType::Replace);
  ph.setGlobalTransformation3(tg);
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 2u);
  EXPECT_EQ(r.primitives[0].state.composite(), tg * t2);
  EXPECT_EQ(r.primitives[1].state.global(), Matrix4(1.0));
  EXPECT_EQ(r.primitives[1].state.composite(), t1);
}

TEST(Traverser, ComposeTypesFollowIsoInsideAStructure) {
  const Matrix4 a = translate3({1, 2, 3}), b = rotateX(0.2), c = scale3({1, 2, 1}), g = rotateY(0.1);
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(a, ComposeType::Replace);
  ph.setLocalTransformation3(b, ComposeType::Postconcatenate);
  ph.setLocalTransformation3(c, ComposeType::Preconcatenate);
  ph.setGlobalTransformation3(g);
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 1u);
  EXPECT_EQ(r.primitives[0].state.local(), b * a * c);
  EXPECT_EQ(r.primitives[0].state.composite(), g * (b * a * c));
}

TEST(Traverser, TwoDimensionalTransformationsAreEmbeddedIn3D) {
  const Matrix3 t = translate({2, 3}), g = rotate(0.3);
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation(t, ComposeType::Replace);
  ph.setGlobalTransformation(g);
  ph.polymarker({{0, 0}});
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  EXPECT_EQ(r.primitives[0].state.local(), translate3({2, 3, 0}));
  EXPECT_EQ(r.primitives[0].state.global(), expand2D(g));
}

TEST(Traverser, AttributesSetInAChildAreRestoredOnReturn) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setPolylineColourIndex(2);
  ph.addNamesToSet({1, 2});
  ph.setPickIdentifier(7);
  ph.executeStructure(S(2));
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});  // inherits
  ph.setPolylineColourIndex(5);
  ph.setLinetype(2);
  ph.setLinewidthScaleFactor(3);
  ph.setInteriorStyle(InteriorStyle::Solid);
  ph.setEdgeFlag(EdgeFlag::On);
  ph.setCharacterUpVector({1, 0});
  ph.setTextPath(TextPath::Up);
  ph.setCharacterHeight(0.5);
  ph.setTextFont(3);
  ph.setTextPrecision(TextPrecision::Stroke);
  ph.setCharacterExpansionFactor(1.5);
  ph.setCharacterSpacing(0.25);
  ph.setTextAlignment({HorizontalAlignment::Right, VerticalAlignment::Cap});
  ph.setAnnotationTextCharacterHeight(0.03);
  ph.setAnnotationTextCharacterUpVector({1, 1});
  ph.setAnnotationTextPath(TextPath::Left);
  ph.setAnnotationTextAlignment({HorizontalAlignment::Centre, VerticalAlignment::Bottom});
  ph.setAnnotationStyle(2);
  ph.setInteriorStyleIndex(4);
  ph.setPatternSize({0.25, 3});
  ph.setPatternReferencePointAndVectors({1, 2, 3}, {Vector3(0, 1, 0), Vector3(0, 0, 2)});
  ph.setMarkerType(4);
  ph.setMarkerSizeScaleFactor(2);
  ph.setPolymarkerColourIndex(3);
  ph.setInteriorColourIndex(4);
  ph.setEdgeColourIndex(6);
  ph.setEdgetype(3);
  ph.setEdgewidthScaleFactor(2.5);
  ph.setTextColourIndex(8);
  ph.addNamesToSet({3});
  ph.removeNamesFromSet({1});
  ph.setPickIdentifier(9);
  ph.setViewIndex(2);
  ph.setHlhsrIdentifier(1);
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 3u);
  const TraversalState& inherited = r.primitives[0].state;
  EXPECT_EQ(inherited.polylineColourIndex, 2);
  EXPECT_EQ(inherited.nameSet, NameSet::of({1, 2}));
  EXPECT_EQ(inherited.pickIdentifier, 7);
  const TraversalState& changed = r.primitives[1].state;
  EXPECT_EQ(changed.polylineColourIndex, 5);
  EXPECT_EQ(changed.linetype, 2);
  EXPECT_EQ(changed.interiorStyle, InteriorStyle::Solid);
  EXPECT_EQ(changed.textPath, TextPath::Up);
  EXPECT_EQ(changed.textFont, 3);
  EXPECT_EQ(changed.textPrecision, TextPrecision::Stroke);
  EXPECT_EQ(changed.characterExpansionFactor, 1.5);
  EXPECT_EQ(changed.characterSpacing, 0.25);
  EXPECT_EQ(changed.textAlignment, (TextAlignment{HorizontalAlignment::Right, VerticalAlignment::Cap}));
  EXPECT_EQ(changed.annotationCharacterHeight, 0.03);
  EXPECT_EQ(changed.annotationCharacterUpVector, Vector2(1, 1));
  EXPECT_EQ(changed.annotationTextPath, TextPath::Left);
  EXPECT_EQ(changed.annotationTextAlignment, (TextAlignment{HorizontalAlignment::Centre, VerticalAlignment::Bottom}));
  EXPECT_EQ(changed.annotationStyle, 2);
  EXPECT_EQ(changed.interiorStyleIndex, 4);
  EXPECT_EQ(changed.patternSize, Vector2(0.25, 3));
  EXPECT_EQ(changed.patternReferencePoint, Point3(1, 2, 3));
  EXPECT_EQ(changed.patternReferenceVectors[0], Vector3(0, 1, 0));
  EXPECT_EQ(changed.patternReferenceVectors[1], Vector3(0, 0, 2));
  EXPECT_EQ(changed.nameSet, NameSet::of({2, 3}));
  EXPECT_EQ(changed.viewIndex, 2);
  EXPECT_EQ(changed.hlhsrIdentifier, 1);
  // After return every entry is exactly the parent's again.
  EXPECT_EQ(r.primitives[2].state, inherited);
}

TEST(Traverser, PostedRootsStartFromTheInitialStateList) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setPolylineColourIndex(4);
  ph.setLocalTransformation3(translate3({1, 1, 1}), ComposeType::Replace);
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.closeStructure();
  ph.registerWorkstationType(
      "test", [](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, "test"); });
  ph.openWorkstation(WorkstationId{1}, "test");
  ph.postStructure(WorkstationId{1}, S(1), 0.1);
  ph.postStructure(WorkstationId{1}, S(2), 0.2);
  Recorder r;
  Traverser(ph.store()).traversePosted(*ph.workstation(WorkstationId{1}), r);
  ASSERT_EQ(r.primitives.size(), 1u);
  EXPECT_EQ(r.primitives[0].state, TraversalState{});
  EXPECT_EQ(r.events, (std::vector<std::string>{"post 1", "end 1", "post 2", "end 2"}));
}

TEST(Traverser, InitialStateHasTheIsoDefaults) {
  const TraversalState s;
  EXPECT_EQ(s.markerType, 3);
  EXPECT_EQ(s.interiorStyle, InteriorStyle::Hollow);
  EXPECT_EQ(s.edgeFlag, EdgeFlag::Off);
  EXPECT_EQ(s.characterHeight, 0.01);
  EXPECT_EQ(s.characterUpVector, Vector2(0, 1));
  EXPECT_EQ(s.polylineColourIndex, 1);
  EXPECT_TRUE(s.nameSet.empty());
  EXPECT_EQ(s.hlhsrIdentifier, 0);  // PHIGS_HLHSR_ID_OFF
  EXPECT_EQ(s.composite(), Matrix4(1.0));
}

TEST(Traverser, PathsGiveStructureElementAndPickIdentifierPerLevel) {
  // A shared leaf executed twice: each instance has its own path.
  Phigs ph;
  ph.openStructure(S(1));
  ph.setPickIdentifier(10);
  ph.executeStructure(S(2));
  ph.setPickIdentifier(11);
  ph.executeStructure(S(2));
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.label(0);
  ph.setPickIdentifier(20);
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 2u);
  EXPECT_EQ(r.primitives[0].path, (std::vector<PathLevel>{{S(1), 2, 10}, {S(2), 3, 20}}));
  EXPECT_EQ(r.primitives[1].path, (std::vector<PathLevel>{{S(1), 4, 11}, {S(2), 3, 20}}));
  EXPECT_EQ(r.events, (std::vector<std::string>{"post 1", "execute 2 at 2", "return 2 to 1", "execute 2 at 4",
                                                "return 2 to 1", "end 1"}));
}

TEST(Traverser, DeepChainsTraverseWithoutStackOverflow) {
  constexpr int depth = 20000;
  Phigs ph;
  for (int i = 0; i < depth; ++i) {
    ph.openStructure(S(i));
    ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Preconcatenate);
    ph.executeStructure(S(i + 1));
    ph.closeStructure();
  }
  ph.openStructure(S(depth));
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(0));
  ASSERT_EQ(r.primitives.size(), 1u);
  EXPECT_EQ(r.maxDepth, depth);
  EXPECT_EQ(entry(r.primitives[0].state.composite(), 0, 3), depth);
}

TEST(Traverser, EditsShowUpOnTheNextTraversal) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Replace);
  ph.polymarker3(kPoint);
  EXPECT_EQ(traverse(ph, S(1)).primitives[0].state.composite(), translate3({1, 0, 0}));
  ph.setEditMode(EditMode::Replace);
  ph.setElementPointer(1);
  ph.setLocalTransformation3(translate3({5, 0, 0}), ComposeType::Replace);
  EXPECT_EQ(traverse(ph, S(1)).primitives[0].state.composite(), translate3({5, 0, 0}));
}

TEST(Traverser, MissingRootTraversesNothing) {
  Phigs ph;
  const Recorder r = traverse(ph, S(42));
  EXPECT_TRUE(r.events.empty());
}

namespace {
/// Counts primitives and stops after `limit` of them.
struct StopAfter : TraversalObserver {
  explicit StopAfter(int max) : limit(max) {}
  int limit, primitives = 0, ends = 0;
  void primitive(const TraversalContext&, const Element&, const TraversalState&) override {
    if (++primitives == limit) stopTraversal();
  }
  void endPosted(StructureId) override { ++ends; }
};

/// Structures 1..n, each executing the next twice; n + 1 holds one polymarker.
void buildDoublingChain(Phigs& ph, int n) {
  for (int i = 1; i <= n; ++i) {
    ph.openStructure(S(i));
    ph.executeStructure(S(i + 1));
    ph.executeStructure(S(i + 1));
    ph.closeStructure();
  }
  ph.openStructure(S(n + 1));
  ph.polymarker3(kPoint);
  ph.closeStructure();
}
}  // namespace

TEST(Traverser, AnObserverCanStopATraversalOfAnExponentialNetwork) {
  Phigs ph;
  buildDoublingChain(ph, 60);  // 2^60 instances: only stopping makes this test finish
  ph.registerWorkstationType(
      "test", [](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, "test"); });
  ASSERT_EQ(ph.openWorkstation(WorkstationId{1}, "test"), ErrorCode::None);
  ph.postStructure(WorkstationId{1}, S(1), 0.5);
  ph.postStructure(WorkstationId{1}, S(2), 0.1);
  StopAfter observer(1000);
  Traverser(ph.store()).traversePosted(*ph.workstation(WorkstationId{1}), observer);
  EXPECT_EQ(observer.primitives, 1000);
  EXPECT_EQ(observer.ends, 1);  // endPosted still called; the other posted structure skipped
  EXPECT_TRUE(observer.stopped());
}

TEST(TraversalSize, AnExponentialNetworkIsSizedWithoutTraversingIt) {
  Phigs ph;
  buildDoublingChain(ph, 60);  // structure i has 2^(i-1) instances; 61 is the leaf
  const TraversalSize size = traversalSize(ph.store(), S(1));
  EXPECT_DOUBLE_EQ(size.structureInstances, std::ldexp(1.0, 61) - 1);
  // Structure i (1..60) holds two EXECUTEs: 2·2^(i-1) visits, 2^61 - 2 in all; the leaf adds
  // one element in each of its 2^60 instances.
  EXPECT_DOUBLE_EQ(size.elementVisits, std::ldexp(1.0, 61) - 2 + std::ldexp(1.0, 60));
  EXPECT_DOUBLE_EQ(size.primitiveVisits, std::ldexp(1.0, 60));  // the leaf's polymarker
}

namespace {
/// Counts what a real traversal enters and visits.
struct VisitCounter : TraversalObserver {
  double instances = 1, visits = 0, primitives = 0;  // the root is entered without an execute call
  void element(const TraversalContext&, const Element&, const TraversalState&) override { ++visits; }
  void primitive(const TraversalContext&, const Element&, const TraversalState&) override {
    ++visits;
    ++primitives;
  }
  void execute(const TraversalContext&, StructureId, const TraversalState&) override {
    ++visits;
    ++instances;
  }
};
}  // namespace

TEST(TraversalSize, AgreesWithWhatATraversalVisits) {
  Phigs ph;
  // 1 executes 2 three times and 3 once; 2 executes 3 twice and sets an attribute; 3 is a leaf.
  ph.openStructure(S(3));
  ph.polyline3({Point3(0, 0, 0), Point3(1, 0, 0)});
  ph.label(7);
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.setPolylineColourIndex(2);
  ph.executeStructure(S(3));
  ph.executeStructure(S(3));
  ph.closeStructure();
  ph.openStructure(S(1));
  for (int i = 0; i < 3; ++i) ph.executeStructure(S(2));
  ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Replace);
  ph.executeStructure(S(3));
  ph.closeStructure();
  VisitCounter counter;
  Traverser(ph.store()).traverse(S(1), counter);
  const TraversalSize size = traversalSize(ph.store(), S(1));
  EXPECT_EQ(size.structureInstances, counter.instances);
  EXPECT_EQ(size.elementVisits, counter.visits);
  EXPECT_EQ(size.primitiveVisits, counter.primitives);
  EXPECT_EQ(size.structureInstances, 1 + 3 + 6 + 1);
  EXPECT_EQ(size.elementVisits, 5 + 3 * 3 + 7 * 2);
  EXPECT_EQ(size.primitiveVisits, 6 + 1);  // the polyline of each instance of 3
}

TEST(TraversalSize, ADeepChainIsSizedWithoutTheCallStackAndAMissingRootIsEmpty) {
  Phigs ph;
  constexpr int depth = 100'000;
  for (int i = 1; i < depth; ++i) {
    ph.openStructure(S(i));
    ph.executeStructure(S(i + 1));
    ph.closeStructure();
  }
  const TraversalSize size = traversalSize(ph.store(), S(1));
  EXPECT_EQ(size.structureInstances, depth);
  EXPECT_EQ(size.elementVisits, depth - 1);
  const TraversalSize none = traversalSize(ph.store(), S(depth + 5));
  EXPECT_EQ(none.structureInstances, 0);
  EXPECT_EQ(none.elementVisits, 0);
}

TEST(Traverser, ATraceStopsAtItsRowLimitWithATruncatedRow) {
  Phigs ph;
  buildDoublingChain(ph, 60);
  const std::vector<TraceRow> rows = traceStructure(ph.store(), S(1), 500);
  ASSERT_EQ(rows.size(), 501u);
  EXPECT_TRUE(isTruncated(rows));
  EXPECT_EQ(rows.back().label, "truncated(after 500 rows)");
  for (std::size_t i = 1; i < 500; ++i)  // the rows before the marker are the ordinary trace
    ASSERT_TRUE(rows[i].op == "execute" || rows[i].op == "return" || rows[i].op == "polymarker3") << i;
  // Exactly at the limit: nothing is cut, so nothing is marked.
  Phigs small;
  buildDoublingChain(small, 1);  // post, 2 × (execute, polymarker3, return) = 7 rows
  EXPECT_EQ(traceStructure(small.store(), S(1), 7).size(), 7u);
  EXPECT_FALSE(isTruncated(traceStructure(small.store(), S(1), 7)));
  EXPECT_TRUE(isTruncated(traceStructure(small.store(), S(1), 6)));
}

TEST(Traverser, ObserversAreCalledOnlyForTheEventsTheyAskFor) {
  struct PrimitivesOnly : Recorder {
    TraversalEvents wantedEvents() const override { return TraversalEvents::Primitives; }
  } r;
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Replace);
  ph.executeStructure(S(2));
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.polymarker3(kPoint);
  ph.closeStructure();
  Traverser(ph.store()).traverse(S(1), r);
  EXPECT_EQ(r.events, (std::vector<std::string>{"post 1", "end 1"}));  // no execute/return
  ASSERT_EQ(r.primitives.size(), 1u);
  EXPECT_EQ(r.primitives[0].state.composite(), translate3({1, 0, 0}));
  EXPECT_EQ(r.primitives[0].path, (std::vector<PathLevel>{{S(1), 2, 0}, {S(2), 1, 0}}));
}

TEST(Traverser, ACopiedStateIsASnapshotThatOutlivesTheTraversal) {
  // Observers receive references into the traverser's matrix stack; copies own their matrices.
  const Matrix4 t = translate3({1, 2, 3});
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(t, ComposeType::Replace);
  ph.polymarker3(kPoint);
  ph.setLocalTransformation3(scale3({2, 2, 2}), ComposeType::Replace);
  ph.closeStructure();
  std::optional<TraversalState> copy;
  {
    Recorder r;
    Traverser(ph.store()).traverse(S(1), r);
    copy = r.primitives.at(0).state;
  }
  EXPECT_EQ(copy->local(), t);
  EXPECT_EQ(copy->composite(), t);
  TraversalState assigned;
  assigned = *copy;
  EXPECT_EQ(assigned, *copy);
  EXPECT_NE(&assigned.local(), &copy->local());
}

TEST(Traverser, PatternReferencePointResetsTheVectorsAndIsRestoredOnReturn) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setPatternReferencePointAndVectors({1, 2, 3}, {Vector3(0, 1, 0), Vector3(0, 0, 1)});
  ph.executeStructure(S(2));
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.setPatternReferencePoint({5, 6});  // (5, 6, 0), and the vectors back to (1,0,0), (0,1,0) (ISO)
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 2u);
  const TraversalState& child = r.primitives[0].state;
  EXPECT_EQ(child.patternReferencePoint, Point3(5, 6, 0));
  EXPECT_EQ(child.patternReferenceVectors[0], Vector3(1, 0, 0));
  EXPECT_EQ(child.patternReferenceVectors[1], Vector3(0, 1, 0));
  const TraversalState& parent = r.primitives[1].state;
  EXPECT_EQ(parent.patternReferencePoint, Point3(1, 2, 3));
  EXPECT_EQ(parent.patternReferenceVectors[0], Vector3(0, 1, 0));
  EXPECT_EQ(parent.patternReferenceVectors[1], Vector3(0, 0, 1));
  // The ISO initial values.
  const TraversalState initial;
  EXPECT_EQ(initial.interiorStyleIndex, 1);
  EXPECT_EQ(initial.patternSize, Vector2(1, 1));
  EXPECT_EQ(initial.patternReferencePoint, Point3(0, 0, 0));
  EXPECT_EQ(initial.patternReferenceVectors[0], Vector3(1, 0, 0));
  EXPECT_EQ(initial.patternReferenceVectors[1], Vector3(0, 1, 0));
}

// ---- Modelling clipping (ISO 9592 §4.5.3)

namespace {
std::vector<HalfSpace3> volumeOf(const Recorder::Bound& b) {
  const auto v = b.state.modellingClippingVolume();
  return {v.begin(), v.end()};
}
void expectHalfSpaceNear(const HalfSpace3& actual, const HalfSpace3& expected) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(actual.point[i], expected.point[i], 1e-12) << i;
    EXPECT_NEAR(actual.normal[i], expected.normal[i], 1e-12) << i;
  }
}
}  // namespace

TEST(ModellingClipping, TheInitialVolumeIsAllOfWorldCoordinatesAndTheIndicatorNoclip) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 1u);
  EXPECT_TRUE(r.primitives[0].state.modellingClippingVolume().empty());
  EXPECT_EQ(r.primitives[0].state.modellingClippingIndicator, ClippingIndicator::NoClip);
}

TEST(ModellingClipping, HalfSpacesGoToWorldCoordinatesByTheCompositeCurrentWhenTraversed) {
  // C = T(1,0,0)·Rz(90°): the point (1,0,0) → (1,1,0); the normal (1,0,0) → (0,1,0). A later
  // transformation does not move a volume already set.
  const Matrix4 c = translate3({1, 0, 0}) * rotateZ(std::acos(0.0));
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(c, ComposeType::Replace);
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{1, 0, 0}, {1, 0, 0}}});
  ph.setLocalTransformation3(scale3({5, 5, 5}), ComposeType::Replace);
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 1u);
  const auto v = volumeOf(r.primitives[0]);
  ASSERT_EQ(v.size(), 1u);
  expectHalfSpaceNear(v[0], {{1, 1, 0}, {0, 1, 0}});
}

TEST(ModellingClipping, NormalsTransformByTheInverseTransposeSoTheyStayPerpendicular) {
  // A shear x' = x + y: the plane y = x (normal (-1,1,0)) maps to the plane y' = x'/2, whose
  // normal is (-1,2,0) up to a positive factor. The same direction (−1,1,0)·M would be wrong.
  Matrix4 shear(1.0);
  entry(shear, 0, 1) = 1.0;
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(shear, ComposeType::Replace);
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0, 0, 0}, {-1, 1, 0}}});
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const auto v = volumeOf(traverse(ph, S(1)).primitives.at(0));
  ASSERT_EQ(v.size(), 1u);
  const double k = v[0].normal.y / 2.0;
  EXPECT_GT(k, 0.0);
  expectHalfSpaceNear(v[0], {{0, 0, 0}, {-k, 2 * k, 0}});
  // A mirror keeps the inside on the same points: x > 0 mirrored by x' = −x is x' < 0.
  EXPECT_LT(transformHalfSpace({{0, 0, 0}, {1, 0, 0}}, scale3({-1, 1, 1})).normal.x, 0.0);
}

TEST(ModellingClipping, IntersectAddsHalfSpacesReplaceStartsOverAnd2DIsTheZ0Plane) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0, 0, 0}, {1, 0, 0}}});
  ph.setModellingClippingVolume(ModellingClippingOperator::Intersect, {{{0, 2}, {0, -1}}});
  ph.polymarker3(kPoint);
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0, 0, 3}, {0, 0, 1}}});
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 2u);
  const auto both = volumeOf(r.primitives[0]);
  ASSERT_EQ(both.size(), 2u);
  expectHalfSpaceNear(both[0], {{0, 0, 0}, {1, 0, 0}});
  expectHalfSpaceNear(both[1], {{0, 2, 0}, {0, -1, 0}});
  const auto replaced = volumeOf(r.primitives[1]);
  ASSERT_EQ(replaced.size(), 1u);
  expectHalfSpaceNear(replaced[0], {{0, 0, 3}, {0, 0, 1}});
}

TEST(ModellingClipping, VolumeAndIndicatorAreInheritedRestoredOnReturnAndRestoreGoesBackToTheInherited) {
  // 1 sets A and CLIP, executes 2 (which executes the leaf 3) and then draws: A, CLIP again.
  // 2 intersects B, draws (A,B), executes 3, draws (A,B), RESTOREs (A), draws.
  // 3 (a leaf) replaces by C, draws (C), RESTOREs to what it inherited (A,B), draws, NOCLIP.
  const HalfSpace3 a{{0, 0, 0}, {1, 0, 0}}, b{{0, 0, 0}, {0, 1, 0}}, c{{0, 0, 0}, {0, 0, 1}};
  Phigs ph;
  ph.openStructure(S(1));
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {a});
  ph.setModellingClippingIndicator(ClippingIndicator::Clip);
  ph.executeStructure(S(2));
  ph.polymarker3(kPoint);
  ph.restoreModellingClippingVolume();  // the root inherited all of WC
  ph.polymarker3(kPoint);
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.setModellingClippingVolume3(ModellingClippingOperator::Intersect, {b});
  ph.polymarker3(kPoint);
  ph.executeStructure(S(3));
  ph.polymarker3(kPoint);
  ph.restoreModellingClippingVolume();
  ph.polymarker3(kPoint);
  ph.closeStructure();
  ph.openStructure(S(3));
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {c});
  ph.polymarker3(kPoint);
  ph.restoreModellingClippingVolume();
  ph.setModellingClippingIndicator(ClippingIndicator::NoClip);
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 7u);
  using V = std::vector<HalfSpace3>;
  EXPECT_EQ(volumeOf(r.primitives[0]), (V{a, b}));  // 2
  EXPECT_EQ(volumeOf(r.primitives[1]), (V{c}));     // 3
  EXPECT_EQ(volumeOf(r.primitives[2]), (V{a, b}));  // 3 after RESTORE
  EXPECT_EQ(r.primitives[2].state.modellingClippingIndicator, ClippingIndicator::NoClip);
  EXPECT_EQ(volumeOf(r.primitives[3]), (V{a, b}));  // 2 after 3 returned
  EXPECT_EQ(r.primitives[3].state.modellingClippingIndicator, ClippingIndicator::Clip);
  EXPECT_EQ(volumeOf(r.primitives[4]), (V{a}));  // 2 after RESTORE
  EXPECT_EQ(volumeOf(r.primitives[5]), (V{a}));  // 1 after 2 returned
  EXPECT_EQ(r.primitives[5].state.modellingClippingIndicator, ClippingIndicator::Clip);
  EXPECT_EQ(volumeOf(r.primitives[6]), V{});  // 1 after RESTORE: all of WC
}

TEST(ModellingClipping, AVolumeSetManyTimesInAChildCostsNoMemoryAfterItReturns) {
  // Each instance of the child sets its volume; the traverser's arena is a stack, so the
  // root's volume is still the one it set and later instances see it.
  Phigs ph;
  ph.openStructure(S(1));
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{1, 0, 0}, {1, 0, 0}}});
  for (int i = 0; i < 100; ++i) ph.executeStructure(S(2));
  ph.polymarker3(kPoint);
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.setModellingClippingVolume3(ModellingClippingOperator::Intersect, {{{2, 0, 0}, {0, 1, 0}}});
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 101u);
  EXPECT_EQ(volumeOf(r.primitives[99]).size(), 2u);
  EXPECT_EQ(volumeOf(r.primitives[100]), (std::vector<HalfSpace3>{{{1, 0, 0}, {1, 0, 0}}}));
}

TEST(ModellingClipping, ACopiedStateOwnsItsVolume) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{1, 2, 3}, {0, 0, 1}}});
  ph.polymarker3(kPoint);
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  const TraversalState copy = r.primitives.at(0).state;
  Recorder other = traverse(ph, S(1));  // a second traversal reuses nothing of the copy
  EXPECT_EQ(copy.modellingClippingVolume().size(), 1u);
  EXPECT_EQ(copy.modellingClippingVolume()[0].point, Point3(1, 2, 3));
  EXPECT_EQ(copy, other.primitives.at(0).state);
}

TEST(ModellingClipping, ManyVolumesSetInOneStructureEachSeeTheirOwn) {
  // 2000 INTERSECTs in the posted structure: the n-th primitive's volume has n half-spaces
  // (the arena grows by doubling, not by one copy of itself per element).
  Phigs ph;
  ph.openStructure(S(1));
  for (int i = 0; i < 2000; ++i) {
    ph.setModellingClippingVolume3(ModellingClippingOperator::Intersect, {{{double(i), 0, 0}, {1, 0, 0}}});
    ph.polymarker3(kPoint);
  }
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 2000u);
  EXPECT_EQ(volumeOf(r.primitives[0]).size(), 1u);
  const auto last = volumeOf(r.primitives[1999]);
  ASSERT_EQ(last.size(), 2000u);
  EXPECT_EQ(last[1999].point.x, 1999.0);
  EXPECT_EQ(last[0].point.x, 0.0);
}

TEST(Traverser, BundleIndicesAndAspectSourceFlagsAreInheritedAndRestoredOnReturn) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setPolylineIndex(2);
  ph.setIndividualAsf(Aspect::PolylineColourIndex, AspectSourceFlag::Bundled);
  ph.executeStructure(S(2));
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.closeStructure();
  ph.openStructure(S(2));
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});  // inherits
  ph.setPolylineIndex(3);
  ph.setPolymarkerIndex(4);
  ph.setTextIndex(5);
  ph.setInteriorIndex(6);
  ph.setEdgeIndex(7);
  ph.setIndividualAsf(Aspect::PolylineColourIndex, AspectSourceFlag::Individual);
  ph.setIndividualAsf(Aspect::EdgeColourIndex, AspectSourceFlag::Bundled);
  ph.polyline3({{0, 0, 0}, {1, 0, 0}});
  ph.closeStructure();
  const Recorder r = traverse(ph, S(1));
  ASSERT_EQ(r.primitives.size(), 3u);
  const TraversalState& inherited = r.primitives[0].state;
  EXPECT_EQ(inherited.polylineIndex, 2);
  EXPECT_EQ(inherited.flag(Aspect::PolylineColourIndex), AspectSourceFlag::Bundled);
  const TraversalState& child = r.primitives[1].state;
  EXPECT_EQ(child.polylineIndex, 3);
  EXPECT_EQ(child.polymarkerIndex, 4);
  EXPECT_EQ(child.textIndex, 5);
  EXPECT_EQ(child.interiorIndex, 6);
  EXPECT_EQ(child.edgeIndex, 7);
  EXPECT_EQ(child.flag(Aspect::PolylineColourIndex), AspectSourceFlag::Individual);
  EXPECT_EQ(child.flag(Aspect::EdgeColourIndex), AspectSourceFlag::Bundled);
  EXPECT_EQ(child.flag(Aspect::Linetype), AspectSourceFlag::Individual);  // only the named flag changes
  const TraversalState& parent = r.primitives[2].state;
  EXPECT_EQ(parent.polylineIndex, 2);
  EXPECT_EQ(parent.polymarkerIndex, 1);
  EXPECT_EQ(parent.edgeIndex, 1);
  EXPECT_EQ(parent.flag(Aspect::PolylineColourIndex), AspectSourceFlag::Bundled);
  EXPECT_EQ(parent.flag(Aspect::EdgeColourIndex), AspectSourceFlag::Individual);
  // The ISO initial values: every index 1, every flag INDIVIDUAL.
  const TraversalState initial;
  EXPECT_EQ(initial.textIndex, 1);
  EXPECT_EQ(initial.interiorIndex, 1);
  for (std::size_t a = 0; a < aspectCount; ++a)
    EXPECT_EQ(initial.flag(static_cast<Aspect>(a)), AspectSourceFlag::Individual);
}

namespace {
/// The modelling factors of a state, level by level: "instance g=S.E: S.E S.E | ...".
std::string factorsText(const TraversalState& s) {
  const ModellingFactors* f = s.modellingFactors();
  if (!f) return "none";
  std::string out;
  for (std::size_t d = 0; d < f->levels.size(); ++d) {
    const ModellingLevel& level = f->levels[d];
    const std::size_t end = d + 1 < f->levels.size() ? f->levels[d + 1].firstLocal : f->local.size();
    if (d > 0) out += " | ";
    out += std::to_string(level.instance) + " g=";
    out += level.global.source
               ? std::to_string(toInt(level.global.structure)) + "." + std::to_string(level.global.element)
               : "-";
    out += ":";
    for (std::size_t i = level.firstLocal; i < end; ++i)
      out += " " + std::to_string(toInt(f->local[i].structure)) + "." + std::to_string(f->local[i].element);
  }
  return out;
}
}  // namespace

TEST(Traverser, TheModellingFactorsNameTheElementsOfLAndGLevelByLevelOnlyForAnObserverThatAsks) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(translate3({1, 0, 0}), ComposeType::Replace);     // 1.1
  ph.setLocalTransformation3(scale3({2, 2, 2}), ComposeType::Preconcatenate);  // 1.2
  ph.executeStructure(S(2));                                                   // 1.3
  ph.setLocalTransformation3(translate3({0, 1, 0}), ComposeType::Replace);     // 1.4: drops 1.1, 1.2
  ph.polymarker3(kPoint);                                                      // 1.5
  ph.closeStructure();
  ph.openStructure(S(2));                                                       // executes a structure: it has a frame
  ph.setGlobalTransformation3(translate3({0, 0, 1}));                           // 2.1
  ph.setLocalTransformation3(scale3({3, 3, 3}), ComposeType::Postconcatenate);  // 2.2
  ph.executeStructure(S(3));                                                    // 2.3
  ph.polymarker3(kPoint);                                                       // 2.4
  ph.closeStructure();
  ph.openStructure(S(3));  // a leaf: run inside its parent's EXECUTE
  ph.setLocalTransformation3(translate3({5, 0, 0}), ComposeType::Preconcatenate);  // 3.1
  ph.polymarker3(kPoint);                                                          // 3.2
  ph.closeStructure();
  struct FactorRecorder : TraversalObserver {
    TraversalEvents wantedEvents() const override { return TraversalEvents::All | TraversalEvents::ModellingFactors; }
    std::vector<std::string> seen;
    std::optional<TraversalState> copy;
    void beginPosted(StructureId, const TraversalState& s) override { seen.push_back("post " + factorsText(s)); }
    void primitive(const TraversalContext& at, const Element&, const TraversalState& s) override {
      seen.push_back("prim " + std::to_string(toInt(at.structure)) + " " + factorsText(s));
      copy = s;
    }
    void execute(const TraversalContext&, StructureId child, const TraversalState& s) override {
      seen.push_back("exec " + std::to_string(toInt(child)) + " " + factorsText(s));
    }
    void returned(const TraversalContext&, StructureId child, const TraversalState& s) override {
      seen.push_back("ret " + std::to_string(toInt(child)) + " " + factorsText(s));
    }
  } r;
  Traverser(ph.store()).traverse(S(1), r);
  EXPECT_EQ(r.seen, (std::vector<std::string>{
                        "post 0 g=-:",
                        "exec 2 0 g=-: 1.1 1.2 | 1 g=-:",
                        "exec 3 0 g=-: 1.1 1.2 | 1 g=2.1: 2.2 | 2 g=-:",
                        "prim 3 0 g=-: 1.1 1.2 | 1 g=2.1: 2.2 | 2 g=-: 3.1",
                        "ret 3 0 g=-: 1.1 1.2 | 1 g=2.1: 2.2",
                        "prim 2 0 g=-: 1.1 1.2 | 1 g=2.1: 2.2",
                        "ret 2 0 g=-: 1.1 1.2",
                        "prim 1 0 g=-: 1.4",
                    }));
  EXPECT_EQ(factorsText(*r.copy), "none");  // a copy outlives the traverser's factors

  struct Check : Recorder {  // every event, but not the factors
    bool sawFactors = false;
    void primitive(const TraversalContext& at, const Element& e, const TraversalState& s) override {
      sawFactors = sawFactors || s.modellingFactors() != nullptr;
      Recorder::primitive(at, e, s);
    }
  } check;
  Traverser(ph.store()).traverse(S(1), check);
  EXPECT_FALSE(check.sawFactors);
  EXPECT_EQ(check.primitives.size(), 3u);
}
