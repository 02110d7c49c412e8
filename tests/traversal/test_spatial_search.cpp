// INCREMENTAL SPATIAL SEARCH (3) against hand-computed networks: start after the start path,
// composite transformations, search ceiling, filters, modelling clipping and the distance of
// each primitive class.
#include <phigs/spatial_search.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

using namespace phigs;

namespace {

StructureId S(int id) { return StructureId{id}; }

/// Structure 1: names {1}; a marker at the origin; T(10,0,0); EXECUTE 2; a polyline
/// (10,5,0)-(20,5,0) in WC. Structure 2: the square [0,2]² at z 0 (WC [10,12]×[0,2]); names {};
/// a marker at (1,1,5) (WC (11,1,5)); a TEXT 3 at (0,0,7) (WC (10,0,7)).
struct Network {
  Phigs ph;
  Network() {
    ph.openStructure(S(1));
    ph.addNamesToSet({1});
    ph.polymarker3({{0, 0, 0}});
    ph.setLocalTransformation3(translate3({10, 0, 0}), ComposeType::Replace);
    ph.executeStructure(S(2));
    ph.polyline3({{0, 5, 0}, {10, 5, 0}});
    ph.closeStructure();
    ph.openStructure(S(2));
    ph.fillArea3({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}});
    ph.removeNamesFromSet({1});
    ph.polymarker3({{1, 1, 5}});
    ph.text3({0, 0, 7}, {Vector3(1, 0, 0), Vector3(0, 1, 0)}, "t");
    ph.closeStructure();
  }
  Inquiry<Path> search(Point3 ref, double distance, Path start, int ceiling = 1, std::vector<Filter> normal = {},
                       std::vector<Filter> inverted = {}) const {
    SpatialSearch s;
    s.reference = ref;
    s.distance = distance;
    s.startPath = std::move(start);
    s.ceiling = ceiling;
    s.normal = std::move(normal);
    s.inverted = std::move(inverted);
    return incrementalSpatialSearch3(ph.store(), s);
  }
};

const Path nothing{};

}  // namespace

TEST(SpatialSearch, FindsTheNextPrimitiveWithinTheDistanceInTraversalOrder) {
  const Network n;
  const Point3 ref(11, 1, 3);
  // The marker at the origin is √131 away; the square's interior is 3 below the reference.
  auto r = n.search(ref, 3, {{S(1), 0}});
  ASSERT_EQ(r.error, ErrorCode::None);
  EXPECT_EQ(r.value, (Path{{S(1), 4}, {S(2), 1}}));
  r = n.search(ref, 3, r.value);                     // incremental: from the found path on
  EXPECT_EQ(r.value, (Path{{S(1), 4}, {S(2), 3}}));  // the marker (11,1,5), 2 away
  r = n.search(ref, 3, r.value);                     // the text (10,0,7) is √17 away, the polyline 5: nothing
  EXPECT_EQ(r.error, ErrorCode::None);
  EXPECT_EQ(r.value, nothing);
  EXPECT_EQ(n.search(ref, 5, {{S(1), 4}, {S(2), 3}}).value, (Path{{S(1), 4}, {S(2), 4}}));  // the text, √17
  EXPECT_EQ(n.search(ref, 5, {{S(1), 4}, {S(2), 4}}).value, (Path{{S(1), 5}}));             // the polyline's (11,5,0)
  EXPECT_EQ(n.search({0, 0.5, 0}, 1, {{S(1), 0}}).value, (Path{{S(1), 2}}));                // the origin's marker
}

TEST(SpatialSearch, TheStartElementAndWhatItExecutesAreNotSearched) {
  const Network n;
  // From the EXECUTE (1,4): the square and the marker inside it are skipped.
  EXPECT_EQ(n.search({11, 1, 0}, 10, {{S(1), 4}}).value, (Path{{S(1), 5}}));
  // An area's distance is to its nearest boundary point when the foot is outside: (13,1,0) → 1.
  EXPECT_EQ(n.search({13, 1, 0}, 1, {{S(1), 0}}).value, (Path{{S(1), 4}, {S(2), 1}}));
  EXPECT_EQ(n.search({13, 1, 0}, 0.99, {{S(1), 3}}).value, nothing);
}

TEST(SpatialSearch, TheCeilingKeepsTheSearchInsideTheStartPathsStructureAtThatLevel) {
  const Network n;
  EXPECT_EQ(n.search({11, 1, 3}, 10, {{S(1), 4}, {S(2), 3}}, 2).value, (Path{{S(1), 4}, {S(2), 4}}));
  EXPECT_EQ(n.search({11, 1, 3}, 10, {{S(1), 4}, {S(2), 4}}, 2).value, nothing);  // the polyline is above
  EXPECT_EQ(n.search({11, 1, 3}, 10, {{S(1), 4}, {S(2), 4}}, 1).value, (Path{{S(1), 5}}));
}

TEST(SpatialSearch, NormalAndInvertedFiltersSelectByTheNameSet) {
  const Network n;
  const Filter one{NameSet::of({1}), {}};
  // The square has names {1}, the marker (11,1,5) none.
  EXPECT_EQ(n.search({11, 1, 3}, 3, {{S(1), 0}}, 1, {one}).value, (Path{{S(1), 4}, {S(2), 1}}));
  EXPECT_EQ(n.search({11, 1, 5}, 0.5, {{S(1), 0}}, 1, {one}).value, nothing);
  EXPECT_EQ(n.search({11, 1, 3}, 3, {{S(1), 0}}, 1, {}, {one}).value, (Path{{S(1), 4}, {S(2), 3}}));
}

TEST(SpatialSearch, ACellArrayIsFoundByTheParallelogramItsCellsCover) {
  Phigs ph;
  ph.openStructure(S(1));
  ph.setLocalTransformation3(translate3({0, 0, 10}), ComposeType::Replace);
  // P (0,0,0), Q (4,0,0), R (0,2,0): the cells cover [0,4]×[0,2] at z 10 in WC.
  ph.cellArray3({0, 0, 0}, {4, 0, 0}, {0, 2, 0}, {2, 1, {1, 2}});
  ph.cellArray({0, 0}, {1, 1}, {0, 0, {}});  // empty: covers nothing
  ph.closeStructure();
  SpatialSearch s;
  s.startPath = {{S(1), 0}};
  s.reference = {3, 1, 11};  // 1 above the interior
  s.distance = 1;
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, (Path{{S(1), 2}}));
  s.reference = {6, 1, 10};  // 2 beside its edge x = 4
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, nothing);
  s.distance = 2;
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, (Path{{S(1), 2}}));
  s.reference = {0.5, 0.5, 10};  // on the empty one's square, after the first
  s.startPath = {{S(1), 2}};
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, nothing);
}

TEST(SpatialSearch, AGdpIsFoundByItsDrawnShape) {
  Phigs ph;
  ph.openStructure(S(1));
  // A circle of radius 2 about (10, 0) stretched to an ellipse 6 × 2 by a local scale along x.
  ph.setLocalTransformation3(scale3({3, 1, 1}), ComposeType::Replace);
  ph.generalizedDrawingPrimitive({{10.0 / 3, 0}}, -2, {2});
  ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);
  ph.generalizedDrawingPrimitive({{0, 0}}, -3, {1, 0, std::numbers::pi / 2});  // the first-quadrant arc
  ph.generalizedDrawingPrimitive({{0, 0}}, 77, {1});                           // draws nothing: never found
  ph.closeStructure();
  SpatialSearch s;
  s.startPath = {{S(1), 0}};
  s.distance = 0.1;
  s.reference = {15.9, 0, 0};  // inside the ellipse's far end, outside the unscaled circle
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, (Path{{S(1), 2}}));
  s.reference = {10, 2.2, 0};  // 0.2 above the ellipse's top
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, nothing);
  s.reference = {std::sqrt(0.5), std::sqrt(0.5), 0.05};  // on the arc
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, (Path{{S(1), 4}}));
  s.reference = {0, 0, 0};  // the arc's centre is 1 from the arc: an arc is not an area
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, nothing);
  s.reference = {-0.7, -0.7, 0};  // on the circle the arc leaves out
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, nothing);
}

TEST(SpatialSearch, FilterListsOfAnyLengthAreSearchedAsInquirePhigsFacilitiesSays) {
  const Network n;
  const PhigsFacilities f = n.ph.inquirePhigsFacilities();
  EXPECT_EQ(f.maxNormalFilterListLength, std::numeric_limits<int>::max());
  EXPECT_EQ(f.maxInvertedFilterListLength, std::numeric_limits<int>::max());
  // 5,000 normal filters that all admit {1}, and 5,000 inverted ones that exclude nothing it has.
  const std::vector<Filter> normal(5000, Filter{NameSet::of({1}), {}});
  const std::vector<Filter> inverted(5000, Filter{NameSet::of({7}), {}});
  EXPECT_EQ(n.search({11, 1, 3}, 3, {{S(1), 0}}, 1, normal, inverted).value, (Path{{S(1), 4}, {S(2), 1}}));
  std::vector<Filter> oneRefuses = normal;
  oneRefuses.back() = Filter{NameSet::of({2}), {}};  // the last one admits nothing the square has
  EXPECT_EQ(n.search({11, 1, 3}, 3, {{S(1), 0}}, 1, oneRefuses).value, nothing);
}

TEST(SpatialSearch, ModellingClippingIsHonouredWhenTheFlagSaysClip) {
  Phigs ph;
  ph.openStructure(S(3));
  ph.setLocalTransformation3(rotateZ(std::acos(-1.0)), ComposeType::Replace);  // a half turn: MC x ≤ 0 is WC x ≥ 0
  ph.setModellingClippingVolume3(ModellingClippingOperator::Replace, {{{0, 0, 0}, {-1, 0, 0}}});
  ph.setModellingClippingIndicator(ClippingIndicator::Clip);
  ph.polyline3({{1, 0, 0}, {-5, 0, 0}});  // WC (-1,0,0) to (5,0,0), kept from x = 0 on
  ph.closeStructure();
  SpatialSearch s;
  s.reference = {-3, 0, 0};
  s.distance = 2.5;
  s.startPath = {{S(3), 0}};
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, (Path{{S(3), 4}}));  // NOCLIP: (-1,0,0) is 2 away
  s.modellingClipping = ClippingIndicator::Clip;
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, nothing);  // the kept part starts 3 away
  s.distance = 3;
  EXPECT_EQ(incrementalSpatialSearch3(ph.store(), s).value, (Path{{S(3), 4}}));
}

TEST(SpatialSearch, TheTwoDimensionalSearchLooksFromZZero) {
  const Network n;
  SpatialSearch s;
  s.distance = 0.01;
  s.startPath = {{S(1), 0}};
  EXPECT_EQ(incrementalSpatialSearch(n.ph.store(), {11, 1}, s).value, (Path{{S(1), 4}, {S(2), 1}}));
  EXPECT_EQ(incrementalSpatialSearch(n.ph.store(), {14, 1}, s).value, nothing);
}

TEST(SpatialSearch, AStartPathNotInTheStoreIs203AndACeilingOutOfRange204) {
  const Network n;
  EXPECT_EQ(n.search({0, 0, 0}, 1, {}).error, ErrorCode::StartPathNotFound);
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(9), 0}}).error, ErrorCode::StartPathNotFound);
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), 6}}).error, ErrorCode::StartPathNotFound);
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), -1}}).error, ErrorCode::StartPathNotFound);
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), 2}, {S(2), 0}}).error, ErrorCode::StartPathNotFound);  // not an EXECUTE
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), 4}, {S(3), 0}}).error, ErrorCode::StartPathNotFound);  // of another
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), 4}, {S(2), 5}}).error, ErrorCode::StartPathNotFound);
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), 0}}, 0).error, ErrorCode::SearchCeilingOutOfRange);
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), 0}}, 2).error, ErrorCode::SearchCeilingOutOfRange);
  EXPECT_EQ(n.search({0, 0, 0}, 1, {{S(1), 4}, {S(2), 4}}, 2).error, ErrorCode::None);
}
