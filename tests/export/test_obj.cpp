// OBJ + MTL: the flattened scene read back (vertices, faces, lines, points, bounds, materials).
#include "export_test_support.hpp"

#include <phigs/export/obj.hpp>

using namespace phigs;
using namespace phigs::exporting;
using namespace phigs::exporting::test;

namespace {

/// An OBJ file read back: counts, bounds and the materials it uses.
struct ObjFile {
  std::size_t vertices = 0, faces = 0, lines = 0, points = 0;
  Point3 lo{1e300}, hi{-1e300};
  std::string mtllib;
  std::set<std::string> materials;
  bool indicesInRange = true;
  explicit ObjFile(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::vector<std::string> elementLines;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string kind;
      words >> kind;
      if (kind == "v") {
        Point3 p;
        words >> p.x >> p.y >> p.z;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        ++vertices;
      } else if (kind == "f" || kind == "l" || kind == "p") {
        (kind == "f" ? faces : kind == "l" ? lines : points) += 1;
        elementLines.push_back(line.substr(2));
      } else if (kind == "mtllib") {
        words >> mtllib;
      } else if (kind == "usemtl") {
        std::string m;
        words >> m;
        materials.insert(m);
      }
    }
    for (const std::string& e : elementLines) {
      std::istringstream words(e);
      long i = 0;
      while (words >> i) indicesInRange = indicesInRange && i >= 1 && static_cast<std::size_t>(i) <= vertices;
    }
  }
};

std::pair<Point3, Point3> bounds(const std::vector<Drawn>& drawn) {
  Point3 lo{1e300}, hi{-1e300};
  for (const Drawn& d : drawn)
    for (const Point3& p : d.points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return {lo, hi};
}

}  // namespace

TEST(ExportObj, CountsAndBoundsAgreeWithTheTraversal) {
  for (const char* program :
       {"structures/robot_arm.phs", "structures/human_body.phs", "structures/example_19_1_numeric.phs",
        "structures/interiors.phs", "structures/cell_arrays.phs"}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
    const ObjFiles files = objText(scene, "out.mtl");
    const ObjFile obj(files.obj);
    std::size_t vertices = 0, triangles = 0, lines = 0, points = 0;
    for (const Node& n : scene.nodes) {
      if (!n.mesh) continue;
      for (const std::size_t part : scene.geometries[scene.meshes[*n.mesh].geometry].parts) {
        const Part& p = scene.parts[part];
        vertices += p.positions.size();
        (p.mode == PartMode::Triangles ? triangles
         : p.mode == PartMode::Lines   ? lines
                                       : points) +=
            p.mode == PartMode::Points ? p.positions.size() : p.indices.size() / (p.mode == PartMode::Lines ? 2 : 3);
      }
    }
    EXPECT_EQ(obj.vertices, vertices);
    EXPECT_EQ(obj.faces, triangles);
    EXPECT_EQ(obj.lines, lines);
    EXPECT_EQ(obj.points, points);
    EXPECT_TRUE(obj.indicesInRange);
    // What the traversal draws: each polyline of n points is n - 1 segments, each marker a point.
    const ReferenceObserver ref = reference(s->phigs, s->ws());
    std::size_t segments = 0, markers = 0;
    for (const Drawn& d : ref.drawn) {
      if (d.mode == 0) markers += d.points.size();
      const Structure& st = *s->phigs.store().find(StructureId{d.structure});
      const ElementType t = typeOf(st.elements()[static_cast<std::size_t>(d.element - 1)]);
      if (t == elementType<Polyline3> || t == elementType<Polyline>) segments += d.points.size() - 1;
    }
    EXPECT_EQ(obj.points, markers);
    EXPECT_GE(obj.lines, segments);  // plus hollow boundaries and edges
    const auto [lo, hi] = bounds(ref.drawn);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(obj.lo[k], lo[k], 1e-6);
      EXPECT_NEAR(obj.hi[k], hi[k], 1e-6);
    }
    EXPECT_EQ(obj.mtllib, "out.mtl");
    EXPECT_EQ(obj.materials.size(), scene.materials.size());
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
      EXPECT_NE(files.mtl.find("newmtl colour" + std::to_string(i) + "\nKd "), std::string::npos);
  }
}

TEST(ExportObj, WritesTheMtlBesideTheObjAndNothingWhenItCannot) {
  const auto dir = std::filesystem::temp_directory_path() / ("phigs_export_obj_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto s = Session::ofFile("structures/robot_arm.phs");
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  const std::string obj = (dir / "arm.obj").string();
  EXPECT_EQ(writeObj(scene, obj), "");
  EXPECT_EQ(mtlPathOf(obj), (dir / "arm.mtl").string());
  EXPECT_NE(readText(obj).find("mtllib arm.mtl\n"), std::string::npos);
  EXPECT_EQ(readText((dir / "arm.mtl").string()), objText(scene, "arm.mtl").mtl);
  const std::string missing = (dir / "no" / "such" / "arm.obj").string();
  const std::string error = writeObj(scene, missing);
  EXPECT_EQ(error.rfind("cannot write '" + (dir / "no" / "such" / "arm.mtl").string() + "': ", 0), 0u) << error;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  // The OBJ cannot be written (a directory is in the way): the MTL this call made is removed.
  std::filesystem::create_directories(dir / "box.obj");
  EXPECT_NE(writeObj(scene, (dir / "box.obj").string()), "");
  EXPECT_FALSE(std::filesystem::exists(dir / "box.mtl"));
  std::filesystem::remove_all(dir);
}
