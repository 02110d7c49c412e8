#pragma once
/// \file A scene flattened into Wavefront OBJ and its MTL: every mesh instance's vertices in
/// world coordinates (the node matrices applied), faces for fill areas, `l` lines for polylines
/// and edges, `p` points for markers, one material per colour.
#include <phigs/export/scene.hpp>

#include <string>

namespace phigs::exporting {

/// The texts of an OBJ file and of the MTL file it names.
struct ObjFiles {
  std::string obj, mtl;
};

/// `scene` as OBJ text that loads its materials from `mtlName` (a file name beside it).
ObjFiles objText(const Scene& scene, const std::string& mtlName);

/// Writes `path` and, beside it, the MTL file of the same name with .mtl (both atomically, the
/// MTL first; if the OBJ then cannot be written, an MTL file this call created is removed).
/// Returns "" or the reason.
std::string writeObj(const Scene& scene, const std::string& path);

/// The MTL file written beside `objPath` (its extension replaced by .mtl).
std::string mtlPathOf(const std::string& objPath);

}  // namespace phigs::exporting
