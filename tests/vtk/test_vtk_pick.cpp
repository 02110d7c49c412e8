// Picking on the VTK workstation: PHIGS pick paths (structure, pick id, element per level),
// pick filter (ISO: empty inclusion set = nothing pickable), invisibility, priority, depth.
#include "vtk_test_support.hpp"

#include <phigs/matrix.hpp>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

constexpr StructureId S1{1}, S2{2}, S3{3};

/// S1 executes the shared leaf S2 twice (elements 4 and 7) with different pick identifiers.
void sharedNetwork(Session& s) {
  s.structure(2, [](Phigs& ph) {
    ph.setPickIdentifier(9);                    // 1
    ph.setInteriorStyle(InteriorStyle::Solid);  // 2
    ph.fillArea(square(0.1, 0.1, 0.4, 0.4));    // 3
  });
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});                                                      // 1
    ph.setPickIdentifier(5);                                                    // 2
    ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);             // 3
    ph.executeStructure(S2);                                                    // 4
    ph.setPickIdentifier(6);                                                    // 5
    ph.setLocalTransformation3(translate3({0.5, 0, 0}), ComposeType::Replace);  // 6
    ph.executeStructure(S2);                                                    // 7
  });
  s.phigs.postStructure(W1, S1, 0.5);
}

Filter include(std::vector<int> names) { return Filter{NameSet::of(names), {}}; }

}  // namespace

TEST(VtkPick, ReturnsThePathThroughTheInstanceOfASharedStructureUnderThePoint) {
  Session s;
  s.open();
  sharedNetwork(s);
  s.phigs.setPickFilter(W1, include({1}));
  const auto first = s.phigs.pick(W1, 0.25, 0.25);
  ASSERT_EQ(first.error, ErrorCode::None);
  ASSERT_TRUE(first.value.has_value());
  EXPECT_EQ(*first.value, (PickPath{{S1, 5, 4}, {S2, 9, 3}}));
  const auto second = s.phigs.pick(W1, 0.75, 0.25);
  ASSERT_TRUE(second.value.has_value());
  EXPECT_EQ(*second.value, (PickPath{{S1, 6, 7}, {S2, 9, 3}}));
  EXPECT_FALSE(s.phigs.pick(W1, 0.5, 0.8).value.has_value());
}

TEST(VtkPick, EmptyPickFilterInclusionSetMakesNothingPickable) {
  Session s;
  s.open();
  sharedNetwork(s);
  const auto result = s.phigs.pick(W1, 0.25, 0.25);
  EXPECT_EQ(result.error, ErrorCode::None);
  EXPECT_FALSE(result.value.has_value());
}

TEST(VtkPick, PickFilterExclusionAndInvisibilityMakePrimitivesUnpickable) {
  Session s;
  s.open();
  sharedNetwork(s);
  s.phigs.setPickFilter(W1, Filter{NameSet::of({1}), NameSet::of({1})});
  EXPECT_FALSE(s.phigs.pick(W1, 0.25, 0.25).value.has_value());
  s.phigs.setPickFilter(W1, include({1}));
  s.phigs.setInvisibilityFilter(W1, include({1}));
  EXPECT_FALSE(s.phigs.pick(W1, 0.25, 0.25).value.has_value());
}

TEST(VtkPick, HigherPriorityNetworkWinsOverlap) {
  Session s;
  s.open();
  sharedNetwork(s);
  s.structure(3, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setPickIdentifier(33);
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.fillArea(square(0.2, 0.2, 0.3, 0.3));
  });
  s.phigs.setPickFilter(W1, include({1}));
  s.phigs.postStructure(W1, S3, 0.9);
  EXPECT_EQ(*s.phigs.pick(W1, 0.25, 0.25).value, (PickPath{{S3, 33, 4}}));
  s.phigs.postStructure(W1, S3, 0.1);
  EXPECT_EQ(*s.phigs.pick(W1, 0.25, 0.25).value, (PickPath{{S1, 5, 4}, {S2, 9, 3}}));
}

TEST(VtkPick, NearestPrimitiveInDepthWinsWithinANetwork) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setHlhsrIdentifier(hlhsrIdentifierOn);
    ph.fillArea3({{0.1, 0.1, 0.9}, {0.6, 0.1, 0.9}, {0.6, 0.6, 0.9}, {0.1, 0.6, 0.9}});  // 4
    ph.fillArea3({{0.1, 0.1, 0.2}, {0.6, 0.1, 0.2}, {0.6, 0.6, 0.2}, {0.1, 0.6, 0.2}});  // 5
  });
  s.phigs.setHlhsrMode(W1, hlhsrModeZbuffer);
  s.phigs.postStructure(W1, S1, 0.5);
  s.phigs.setPickFilter(W1, include({1}));
  s.phigs.updateWorkstation(W1);
  EXPECT_EQ(*s.phigs.pick(W1, 0.3, 0.3).value, (PickPath{{S1, 0, 4}}));
}

TEST(VtkPick, InHlhsrModeNoneTheLastTraversedPrimitiveIsPicked) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.fillArea3({{0.1, 0.1, 0.9}, {0.6, 0.1, 0.9}, {0.6, 0.6, 0.9}, {0.1, 0.6, 0.9}});  // 3: nearer
    ph.fillArea3({{0.1, 0.1, 0.2}, {0.6, 0.1, 0.2}, {0.6, 0.6, 0.2}, {0.1, 0.6, 0.2}});  // 4: drawn over it
  });
  s.phigs.postStructure(W1, S1, 0.5);
  s.phigs.setPickFilter(W1, include({1}));
  EXPECT_EQ(*s.phigs.pick(W1, 0.3, 0.3).value, (PickPath{{S1, 0, 4}}));
}

TEST(VtkPick, PolylinesAndMarkersArePickedWithinAFewPixels) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({4});
    ph.setPickIdentifier(1);
    ph.polyline({{0.1, 0.5}, {0.9, 0.5}});  // 3
    ph.setPickIdentifier(2);
    ph.polymarker({{0.5, 0.8}});  // 5
  });
  s.phigs.postStructure(W1, S1, 0.5);
  s.phigs.setPickFilter(W1, include({4}));
  EXPECT_EQ(*s.phigs.pick(W1, 0.5, 0.5 + 2.0 / 600).value, (PickPath{{S1, 1, 3}}));
  EXPECT_FALSE(s.phigs.pick(W1, 0.5, 0.5 + 10.0 / 600).value.has_value());
  EXPECT_EQ(*s.phigs.pick(W1, 0.5 + 3.0 / 600, 0.8).value, (PickPath{{S1, 2, 5}}));
}

TEST(VtkPick, PickFollowsTheCameraOfTheWindow) {
  Session s;
  s.open();
  sharedNetwork(s);
  s.phigs.setPickFilter(W1, include({1}));
  EXPECT_TRUE(s.phigs.pick(W1, 0.35, 0.2).value.has_value());
  EXPECT_FALSE(s.phigs.pick(W1, 0.75, 0.05).value.has_value());
  s.ws().zoomCamera(2.0);  // about the centre: screen point p shows NPC 0.5 + (p − 0.5) / 2
  EXPECT_FALSE(s.phigs.pick(W1, 0.35, 0.2).value.has_value());  // NPC (0.425, 0.35): the gap
  EXPECT_EQ(*s.phigs.pick(W1, 0.75, 0.05).value, (PickPath{{S1, 6, 7}, {S2, 9, 3}}));
}

TEST(VtkPick, PickAfterAnEditSeesTheEditedNetworkWithoutAnUpdate) {
  Session s;
  s.open();
  sharedNetwork(s);
  s.phigs.setPickFilter(W1, include({1}));
  s.phigs.openStructure(S1);
  s.phigs.setEditMode(EditMode::Replace);
  s.phigs.setElementPointer(6);
  s.phigs.setLocalTransformation3(translate3({0.5, 0.5, 0}), ComposeType::Replace);
  s.phigs.closeStructure();
  EXPECT_FALSE(s.phigs.pick(W1, 0.75, 0.25).value.has_value());
  EXPECT_EQ(*s.phigs.pick(W1, 0.75, 0.75).value, (PickPath{{S1, 6, 7}, {S2, 9, 3}}));
}

TEST(VtkPick, ThePickEchoHighlightsThePickedInstanceOnlyUntilTheNextEcho) {
  Session s;
  VtkWorkstation& ws = s.open();
  sharedNetwork(s);
  s.phigs.setPickFilter(W1, include({1}));
  const auto first = s.phigs.pick(W1, 0.25, 0.25).value;
  ASSERT_TRUE(first.has_value());
  ws.echoPick(first);
  EXPECT_EQ(ws.pickEcho(), first);
  Image image = s.show();
  EXPECT_EQ(at(image, 0.25, 0.25), orange);  // the picked instance of S2 ...
  EXPECT_EQ(at(image, 0.75, 0.25), white);   // ... not the other instance of the same structure
  ws.echoPick(s.phigs.pick(W1, 0.75, 0.25).value);
  image = s.show();
  EXPECT_EQ(at(image, 0.25, 0.25), white);
  EXPECT_EQ(at(image, 0.75, 0.25), orange);
  ws.echoPick(std::nullopt);
  image = s.show();
  EXPECT_EQ(at(image, 0.75, 0.25), white);
  EXPECT_EQ(ws.lastUpdate().retraversedRoots, 1);
}

TEST(VtkPick, FillAreasArePickedByTheOddEvenRule) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setPickIdentifier(1);
    std::vector<Point3> star;
    for (const Point2& p : pentagram(0.5, 0.5, 0.4)) star.emplace_back(p.x, p.y, 0.5);
    ph.fillArea3(star);  // 4: in front of the square, which is larger than the centre pentagon
    ph.setPickIdentifier(2);
    ph.fillArea3({{0.45, 0.45, 0.1}, {0.55, 0.45, 0.1}, {0.55, 0.55, 0.1}, {0.45, 0.55, 0.1}});  // 6
  });
  s.phigs.postStructure(W1, S1, 0.5);
  s.phigs.setPickFilter(W1, include({1}));
  EXPECT_EQ(*s.phigs.pick(W1, 0.5, 0.8).value, (PickPath{{S1, 1, 4}}));  // a point of the star
  // In the star's empty centre the square below it is picked, not the star.
  EXPECT_EQ(*s.phigs.pick(W1, 0.5, 0.5).value, (PickPath{{S1, 2, 6}}));
  EXPECT_FALSE(s.phigs.pick(W1, 0.5, 0.58).value.has_value());  // centre pentagon, off the square
  EXPECT_EQ(*s.phigs.pick(W1, 0.5, 0.68).value, (PickPath{{S1, 1, 4}}));
}
