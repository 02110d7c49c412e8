// Round trip: a written .glb (and .gltf) imported by VTK's own glTF importer (vtkGLTFImporter)
// draws what the traversal draws: the same bounds, as many triangles, line segments and points.
#include "export_test_support.hpp"

#include <phigs/export/scene.hpp>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCellArray.h>
#include <vtkGLTFImporter.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

using namespace phigs;
using namespace phigs::exporting;
using namespace phigs::exporting::test;

namespace {

struct Counts {
  std::size_t triangles = 0, segments = 0, points = 0, instances = 0;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
};

/// What VTK's importer makes of a file: its actors' cells and bounds (with their matrices).
Counts imported(const std::string& path) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  vtkNew<vtkGLTFImporter> importer;
  importer->SetFileName(path.c_str());
  importer->SetRenderWindow(window);
  importer->Update();
  Counts c;
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  if (!renderer) return c;
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* actor = actors->GetNextActor()) {
    auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    if (!data) continue;
    ++c.instances;
    c.triangles += static_cast<std::size_t>(data->GetNumberOfPolys());
    c.segments += static_cast<std::size_t>(data->GetNumberOfLines());
    c.points += static_cast<std::size_t>(data->GetNumberOfVerts());
    // The points through the actor's matrix (the node's world matrix); the actor's own bounds
    // are those of its transformed bounding box, larger under a rotation.
    vtkMatrix4x4* m = actor->GetMatrix();
    for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
      double p[4] = {0, 0, 0, 1}, w[4];
      data->GetPoint(i, p);
      m->MultiplyPoint(p, w);
      for (int k = 0; k < 3; ++k) {
        c.lo[k] = std::min(c.lo[k], w[k] / w[3]);
        c.hi[k] = std::max(c.hi[k], w[k] / w[3]);
      }
    }
  }
  return c;
}

/// What the exported scene holds, counted per drawn instance.
Counts exported(const Scene& scene) {
  Counts c;
  for (const Node& n : scene.nodes) {
    if (!n.mesh) continue;
    for (const std::size_t part : scene.geometries[scene.meshes[*n.mesh].geometry].parts) {
      const Part& p = scene.parts[part];
      ++c.instances;
      if (p.mode == PartMode::Triangles) c.triangles += p.indices.size() / 3;
      if (p.mode == PartMode::Lines) c.segments += p.indices.size() / 2;
      if (p.mode == PartMode::Points) c.points += p.positions.size();
    }
  }
  return c;
}

}  // namespace

TEST(ExportRoundTrip, VtksGltfImporterDrawsWhatTheTraversalDraws) {
  const auto dir = std::filesystem::temp_directory_path() / ("phigs_export_vtk_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* program :
       {"structures/robot_arm.phs", "structures/human_body.phs", "structures/example_19_1_numeric.phs",
        "structures/interiors.phs", "structures/car.phs", "tests/export/unfolding_cases.phs"}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
    const ReferenceObserver ref = reference(s->phigs, s->ws());
    // The traversal's own counts: markers and polyline segments, and the bounds of every point.
    std::size_t markers = 0, segments = 0;
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Drawn& d : ref.drawn) {
      if (d.mode == 0) markers += d.points.size();
      if (d.mode == 1 && !d.fillArea) segments += d.points.size() - 1;
      for (const Point3& p : d.points)
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], p[k]);
          hi[k] = std::max(hi[k], p[k]);
        }
    }
    const Counts expected = exported(scene);
    EXPECT_EQ(expected.points, markers);
    EXPECT_GE(expected.segments, segments);
    for (const bool binary : {true, false}) {
      SCOPED_TRACE(binary ? "glb" : "gltf");
      const std::string path = (dir / (binary ? "scene.glb" : "scene.gltf")).string();
      ASSERT_EQ(writeGltf(scene, path, binary), "");
      const Counts got = imported(path);
      EXPECT_EQ(got.instances, expected.instances);
      EXPECT_EQ(got.triangles, expected.triangles);
      EXPECT_EQ(got.segments, expected.segments);
      EXPECT_EQ(got.points, markers);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(got.lo[k], lo[k], 1e-5) << "axis " << k;
        EXPECT_NEAR(got.hi[k], hi[k], 1e-5) << "axis " << k;
      }
    }
  }
  std::filesystem::remove_all(dir);
}
