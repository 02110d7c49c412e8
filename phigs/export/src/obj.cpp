// Wavefront OBJ + MTL: the scene flattened, every mesh instance in world coordinates.
#include <phigs/export/obj.hpp>
#include <phigs/files/output_file.hpp>
#include <phigs/number_text.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace phigs::exporting {

namespace {

std::string number(double v) { return significantText(v, 9); }

}  // namespace

std::string mtlPathOf(const std::string& objPath) {
  return std::filesystem::path(objPath).replace_extension(".mtl").string();
}

ObjFiles objText(const Scene& scene, const std::string& mtlName) {
  ObjFiles files;
  std::ostringstream mtl;
  mtl << "# phigs export: one material per colour (Kd in linear light, as glTF's baseColorFactor)\n";
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const auto c = linearColour(scene.materials[i].colour);
    mtl << "newmtl colour" << i << "\nKd " << number(c[0]) << ' ' << number(c[1]) << ' ' << number(c[2])
        << "\nKa 0 0 0\nillum 0\n";
  }
  files.mtl = mtl.str();

  std::ostringstream obj;
  obj << "# phigs export: the posted networks flattened (world coordinates)\nmtllib " << mtlName << '\n';
  std::size_t vertices = 0;  // OBJ numbers vertices from 1, over the whole file
  for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
    const Node& node = scene.nodes[n];
    if (!node.mesh) continue;
    const Matrix4 world = worldMatrix(scene, n);
    const Mesh& mesh = scene.meshes.at(*node.mesh);
    const Geometry& geometry = scene.geometries.at(mesh.geometry);
    obj << "o " << node.name << '\n';
    for (std::size_t k = 0; k < geometry.parts.size(); ++k) {
      const Part& part = scene.parts.at(geometry.parts[k]);
      obj << "usemtl colour" << mesh.materials.at(k) << '\n';
      for (const Point3& p : part.positions) {
        const glm::dvec4 w = world * glm::dvec4(p, 1.0);  // node matrices are affine
        obj << "v " << number(w.x) << ' ' << number(w.y) << ' ' << number(w.z) << '\n';
      }
      const auto at = [&](std::uint32_t i) { return vertices + i + 1; };
      switch (part.mode) {
        case PartMode::Points:
          for (std::uint32_t i = 0; i < part.positions.size(); ++i) obj << "p " << at(i) << '\n';
          break;
        case PartMode::Lines:
          for (std::size_t i = 0; i + 1 < part.indices.size(); i += 2)
            obj << "l " << at(part.indices[i]) << ' ' << at(part.indices[i + 1]) << '\n';
          break;
        case PartMode::Triangles:
          for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3)
            obj << "f " << at(part.indices[i]) << ' ' << at(part.indices[i + 1]) << ' ' << at(part.indices[i + 2])
                << '\n';
          break;
      }
      vertices += part.positions.size();
    }
  }
  files.obj = obj.str();
  return files;
}

std::string writeObj(const Scene& scene, const std::string& path) {
  const std::string mtlPath = mtlPathOf(path);
  if (mtlPath == path) return "cannot write '" + path + "': the OBJ file must not end in .mtl";
  const ObjFiles files = objText(scene, std::filesystem::path(mtlPath).filename().string());
  std::error_code ec;
  const bool mtlExisted = std::filesystem::exists(mtlPath, ec);
  if (std::string error = files::writeFile(mtlPath, files.mtl); !error.empty()) return error;
  if (std::string error = files::writeFile(path, files.obj); !error.empty()) {
    if (!mtlExisted) std::filesystem::remove(mtlPath, ec);
    return error;
  }
  return {};
}

}  // namespace phigs::exporting
