// The scene builder (private to phigs::vtk), checked on the arrays it hands VTK: clipping
// before the perspective divide (nothing behind the eye, nothing non-finite) and dash points.
#include "scene_builder.hpp"
#include "vector_recorder.hpp"
#include "vtk_test_support.hpp"

#include <glm/geometric.hpp>

#include <cmath>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;
using phigs::vtk::detail::BatchKind;
using phigs::vtk::detail::RootScene;

namespace {

RootScene build(Session& s) {
  detail::GeometryCache cache;
  detail::DeviceSetup setup;
  setup.workstation = &s.ws();
  setup.width = s.ws().width();
  setup.height = s.ws().height();
  detail::SceneBuilder builder(setup, cache);
  return builder.build(s.phigs.store(), StructureId{1});
}

/// The device points of the cells of `kind` drawn for element `element` of structure 1.
std::vector<Point3> pointsOf(const RootScene& scene, BatchKind kind, int element, int* cells = nullptr) {
  std::vector<Point3> out;
  if (cells) *cells = 0;
  for (const auto& [key, chunks] : scene.batches) {
    if (key.kind != kind) continue;
    for (const auto& chunk : chunks)
      for (std::size_t c = 0; c < chunk.cells(); ++c) {
        if (scene.records[static_cast<std::size_t>(chunk.records[c])].element != element) continue;
        if (cells) ++*cells;
        for (auto k = chunk.offsets[c]; k < chunk.offsets[c + 1]; ++k) {
          const auto i = static_cast<std::size_t>(chunk.connectivity[static_cast<std::size_t>(k)]);
          out.emplace_back(chunk.points[3 * i], chunk.points[3 * i + 1], chunk.points[3 * i + 2]);
        }
      }
  }
  return out;
}

bool allFinite(const RootScene& scene) {
  for (const auto& [key, chunks] : scene.batches)
    for (const auto& chunk : chunks)
      for (float v : chunk.points)
        if (!std::isfinite(v)) return false;
  return true;
}

/// Distance of p from the line through a and b.
double offLine(const Point3& p, const Point3& a, const Point3& b) {
  return glm::length(glm::cross(p - a, glm::normalize(b - a)));
}

/// Device pixels of a point of the perspective view (600 × 600, in front of the eye).
Point3 device(const ViewRepresentation3& view, const Point3& p) {
  const glm::dvec4 r = view.mapping * glm::dvec4(p, 1.0);
  return Point3(r.x / r.w, r.y / r.w, r.z / r.w) * 600.0;
}

}  // namespace

TEST(SceneBuilder, PrimitivesReachingBehindTheEyeAreClippedBeforeTheDivide) {
  Session s;
  s.open();
  const ViewRepresentation3 view = perspectiveView();
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, view), ErrorCode::None);
  s.depthSorted(1, [](Phigs& ph) {
    ph.setViewIndex(1);                             // 1
    ph.polyline3({{0.5, 0.3, -1}, {0.5, 0.3, 4}});  // 2: solid, from in front to behind
    ph.setLinetype(2);                              // 3
    ph.polyline3({{0.5, 0.3, 4}, {0.5, 0.3, -1}});  // 4: dashed, from behind to in front
    ph.setInteriorStyle(InteriorStyle::Solid);      // 5
    ph.setEdgeFlag(EdgeFlag::On);                   // 6
    ph.fillArea3({{-0.6, -0.4, -1.5}, {0.6, -0.4, -1.5}, {0.6, -0.4, 4}, {-0.6, -0.4, 4}});  // 7
    ph.polymarker3({{0.2, 0.2, 0}, {0.2, 0.2, 3}, {0.2, 0.2, 2}});  // 8: in front, behind, at the eye
  });
  const RootScene scene = build(s);
  EXPECT_TRUE(allFinite(scene));
  const Point3 a = device(view, {0.5, 0.3, -1}), b = device(view, {0.5, 0.3, 0});
  const double front = 600 * (1 + 1e-3);  // the workstation window's front, with clipBox's margin
  for (const int element : {2, 4}) {
    SCOPED_TRACE(element == 2 ? "solid" : "dashed");
    int cells = 0;
    const auto line = pointsOf(scene, BatchKind::Lines, element, &cells);
    ASSERT_FALSE(line.empty());
    double last = 0;
    for (const Point3& p : line) {
      EXPECT_LT(offLine(p, a, b), 0.1) << p.x << ", " << p.y << ", " << p.z;
      EXPECT_GE(p.x, a.x - 0.01);  // never the mirrored part, which runs left of x = 400
      EXPECT_LE(p.z, front + 0.1);
      last = std::max(last, p.z);
    }
    EXPECT_GT(last, front - 0.5);  // up to the front of the clip box, no further
    if (element == 4) {
      EXPECT_GT(cells, 20);
    }
  }
  // The area and its edges: everything on the floor plane's image, below the horizon.
  const auto area = pointsOf(scene, BatchKind::Triangles, 7);
  const auto edges = pointsOf(scene, BatchKind::Lines, 7);
  EXPECT_FALSE(area.empty());
  EXPECT_FALSE(edges.empty());
  for (const auto* pts : {&area, &edges})
    for (const Point3& p : *pts) {
      EXPECT_LT(p.y, 300);  // points behind the eye would project above the centre
      EXPECT_LE(p.z, front + 0.1);
    }
  // Markers each on their own: the one in front is drawn (type 3, four segments).
  int markerCells = 0;
  const auto marker = pointsOf(scene, BatchKind::Lines, 8, &markerCells);
  EXPECT_EQ(markerCells, 4);
  const Point3 centre = device(view, {0.2, 0.2, 0});
  for (const Point3& p : marker) EXPECT_LT(std::hypot(p.x - centre.x, p.y - centre.y), 5);
}

TEST(SceneBuilder, FrontClippingPlaneCutsLinesBeforeTheDivide) {
  Session s;
  s.open();
  ViewRepresentation3 view = perspectiveView();
  view.clipLimits.zmax = 0.5;  // front clipping is on by default
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, view), ErrorCode::None);
  view.frontClip = false;
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 2, view), ErrorCode::None);
  s.depthSorted(1, [](Phigs& ph) {
    ph.setViewIndex(1);                             // 1
    ph.polyline3({{0.1, 0.1, -1}, {0.1, 0.1, 4}});  // 2
    ph.setViewIndex(2);                             // 3
    ph.polyline3({{0.1, 0.1, -1}, {0.1, 0.1, 4}});  // 4
  });
  const RootScene scene = build(s);
  EXPECT_TRUE(allFinite(scene));
  const auto maxZ = [&](int element) {
    double z = -1e300;
    for (const Point3& p : pointsOf(scene, BatchKind::Lines, element)) z = std::max(z, p.z);
    return z;
  };
  EXPECT_NEAR(maxZ(2), 300.6, 0.2);  // NPC z 0.5: the front clipping plane
  EXPECT_NEAR(maxZ(4), 600.6, 0.2);  // front clipping off: the workstation window's front
}

TEST(SceneBuilder, DashPointsLieOnTheLineInDeviceSpace) {
  // Dashes are cut in the display surface's x-y plane, but every cut point is on the line in
  // 3D device space, so a camera rotated about the display surface shows them on the line.
  Session s;
  s.open();
  const ViewRepresentation3 view = perspectiveView();
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, view), ErrorCode::None);
  s.depthSorted(1, [](Phigs& ph) {
    ph.setLinetype(4);                                    // 1
    ph.polyline3({{0.1, 0.2, 0.1}, {0.9, 0.7, 0.9}});     // 2: default (parallel) view
    ph.setViewIndex(1);                                   // 3
    ph.polyline3({{-0.8, -0.5, -1.5}, {0.7, 0.6, 1.5}});  // 4: perspective
  });
  const RootScene scene = build(s);
  const struct {
    int element;
    Point3 a, b;
  } lines[] = {{2, Point3(60, 120, 60), Point3(540, 420, 540)},
               {4, device(view, {-0.8, -0.5, -1.5}), device(view, {0.7, 0.6, 1.5})}};
  for (const auto& line : lines) {
    int cells = 0;
    const auto pts = pointsOf(scene, BatchKind::Lines, line.element, &cells);
    EXPECT_GT(cells, 20);
    for (const Point3& p : pts) EXPECT_LT(offLine(p, line.a, line.b), 0.1) << p.x << ", " << p.y << ", " << p.z;
  }
}

TEST(SceneBuilder, MarkersAreBuiltFlatInTheDisplaySurfacePlane) {
  // Device-space symbols: around the projected position in x and y, at its depth, so a turned
  // camera sees them obliquely (and, unlike the dashes, not along any line of the model).
  Session s;
  s.open();
  s.depthSorted(1, [](Phigs& ph) {
    ph.setMarkerType(4);                // 1: circle
    ph.setMarkerSizeScaleFactor(2);     // 2: 18 px across
    ph.polymarker3({{0.5, 0.5, 0.7}});  // 3
  });
  const RootScene scene = build(s);
  const auto circle = pointsOf(scene, BatchKind::Lines, 3);
  ASSERT_GT(circle.size(), 20u);
  for (const Point3& p : circle) {
    EXPECT_NEAR(std::hypot(p.x - 300, p.y - 300), 9, 1e-3);
    EXPECT_NEAR(p.z, circle[0].z, 1e-4);
    EXPECT_NEAR(p.z, 420, 0.1);  // NPC z 0.7, plus the small painter's-order lifts
  }
}

TEST(SceneBuilder, TextCharactersWithAVertexBehindTheEyeAreDropped) {
  Session s;
  s.open();
  ASSERT_EQ(s.phigs.setViewRepresentation3(W1, 1, perspectiveView()), ErrorCode::None);
  const std::array<Vector3, 2> alongZ{Vector3(0, 0, 1), Vector3(0, 1, 0)};
  s.structure(1, [&](Phigs& ph) {
    ph.setViewIndex(1);                               // 1
    ph.setCharacterHeight(0.1);                       // 2
    ph.text3({0.1, -0.3, -1.5}, alongZ, "HHHHHHHH");  // 3: in front of the eye
    ph.text3({0.1, -0.3, 2.5}, alongZ, "HHHHHHHH");   // 4: behind it
    ph.setTextPrecision(TextPrecision::Stroke);       // 5: STRING would drop all of 6
    ph.text3({0.1, -0.3, 1.5}, alongZ, "HHHHHHHH");   // 6: from in front to behind
  });
  const RootScene scene = build(s);
  EXPECT_TRUE(allFinite(scene));
  int front = 0, behind = 0, across = 0;
  pointsOf(scene, BatchKind::Triangles, 3, &front);
  pointsOf(scene, BatchKind::Triangles, 4, &behind);
  const auto crossing = pointsOf(scene, BatchKind::Triangles, 6, &across);
  EXPECT_GT(front, 0);
  EXPECT_EQ(behind, 0);
  EXPECT_GT(across, 0);  // the characters wholly in front of the eye
  EXPECT_LT(across, front);
  // In front of the eye x = 0.1 lands right of the centre; mirrored from behind it, left.
  for (const Point3& p : crossing) EXPECT_GT(p.x, 300);
}

TEST(SceneBuilder, ChunksGrowByPowersOfTwoSoThatALargeNetworkHasAtMostMaxChunks) {
  detail::DeviceSetup setup;
  setup.chunkRecords = 8192;
  setup.maxChunks = 16;
  EXPECT_EQ(detail::chunkRecordsFor(setup, 0), 8192u);
  EXPECT_EQ(detail::chunkRecordsFor(setup, 16 * 8192), 8192u);  // 16 chunks: as they are
  EXPECT_EQ(detail::chunkRecordsFor(setup, 16 * 8192 + 1), 16384u);
  EXPECT_EQ(detail::chunkRecordsFor(setup, 1e6), 65536u);         // 16 chunks at 10^6
  EXPECT_EQ(detail::chunkRecordsFor(setup, 1e6 + 1000), 65536u);  // stable boundaries
  EXPECT_EQ(detail::chunkRecordsFor(setup, 1e300), std::size_t{1} << 30);

  // Built: 100 primitive instances, 4 records a chunk, at most 4 chunks → 32 records a chunk.
  Session s;
  s.open();
  s.structure(2, [](Phigs& ph) { ph.polyline3({Point3(0.1, 0.1, 0.5), Point3(0.9, 0.9, 0.5)}); });
  s.structure(1, [](Phigs& ph) {
    for (int i = 0; i < 100; ++i) ph.executeStructure(StructureId{2});
  });
  detail::GeometryCache cache;
  setup.workstation = &s.ws();
  setup.chunkRecords = 4;
  setup.maxChunks = 4;
  const RootScene scene = detail::SceneBuilder(setup, cache).build(s.phigs.store(), StructureId{1});
  ASSERT_EQ(scene.batches.size(), 1u);
  const auto& chunks = scene.batches.begin()->second;
  ASSERT_EQ(chunks.size(), 4u);
  EXPECT_EQ(chunks[0].cells(), 32u);
  EXPECT_EQ(chunks[3].cells(), 4u);
  for (const auto& c : chunks)  // kept as long as drawn: without growth slack
    EXPECT_LE(c.points.capacity(), c.points.size() + c.points.size() / 8);
}

TEST(SceneBuilder, AVectorRecorderChangesNothingOfWhatVtkDraws) {
  // Vector output records beside the arrays; the arrays, records and flags stay the same.
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setEdgeFlag(EdgeFlag::On);
    ph.setEdgetype(2);
    ph.fillAreaSet({pentagram(0.5, 0.5, 0.3), square(0.1, 0.1, 0.2, 0.2)});
    ph.setLinetype(3);
    ph.polyline({{0.1, 0.9}, {0.9, 0.8}});
    ph.setMarkerType(1);
    ph.polymarker({{0.3, 0.3}});
    ph.text({0.1, 0.95}, "Príklad");
  });
  const RootScene plain = build(s);
  detail::GeometryCache cache;
  detail::VectorRecorder recorder;
  recorder.beginNetwork();
  detail::DeviceSetup setup;
  setup.workstation = &s.ws();
  setup.width = s.ws().width();
  setup.height = s.ws().height();
  setup.recorder = &recorder;
  const RootScene recorded = detail::SceneBuilder(setup, cache).build(s.phigs.store(), StructureId{1});
  EXPECT_EQ(recorded.batches, plain.batches);
  EXPECT_EQ(recorded.records.size(), plain.records.size());
  EXPECT_EQ(recorded.screenSized, plain.screenSized);
  // And the recorder got one area, its dashed edges, the dotted line, the dot and the text.
  std::vector<detail::VectorItem::Kind> kinds;
  for (const detail::VectorItem* it : recorder.ordered()) kinds.push_back(it->kind);
  using K = detail::VectorItem::Kind;
  EXPECT_EQ(kinds, (std::vector<K>{K::Area, K::Stroke, K::Stroke, K::Triangles, K::Text}));
}

TEST(SceneBuilder, ACellArrayIsTwoTrianglesACellWithTheCellsCornersOnTheDevice) {
  Session s;
  s.open();
  s.structure(1, [](Phigs& ph) { ph.cellArray({0.1, 0.1}, {0.7, 0.5}, {3, 2, {2, 3, 2, 4, 2, 300}}); });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  const RootScene scene = build(s);
  int triangles = 0;
  const std::vector<Point3> points = pointsOf(scene, BatchKind::Triangles, 1, &triangles);
  EXPECT_EQ(triangles, 12);  // 3 × 2 cells, two triangles each
  // Every corner is on the grid x = 0.1 + 0.2 i, y = 0.1 + 0.2 j (NPC = device / 600).
  for (const Point3& p : points) {
    const double i = (p.x / 600 - 0.1) / 0.2, j = (p.y / 600 - 0.1) / 0.2;
    EXPECT_NEAR(i, std::round(i), 1e-4) << p.x;
    EXPECT_NEAR(j, std::round(j), 1e-4) << p.y;
  }
}
