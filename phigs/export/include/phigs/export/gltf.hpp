#pragma once
/// \file A scene (scene.hpp: the network unfolded into a tree) as glTF 2.0: nodes with
/// translation / rotation / scale, one mesh per structure group whose primitives share their
/// accessors with every other colouring of it, LINES for polylines and edges, POINTS for
/// markers, TRIANGLES for fill areas, unlit materials (KHR_materials_unlit) in linear light.
#include <phigs/export/scene.hpp>

#include <string>
#include <string_view>

namespace phigs::exporting {

/// The glTF JSON of `scene`, its buffer embedded as a base64 data URI (a .gltf file).
std::string gltfText(const Scene& scene);
/// The binary glTF of `scene` (a .glb file: the JSON chunk and the buffer's BIN chunk).
std::string glbBytes(const Scene& scene);

/// Writes `scene` to `path` (atomically): binary when `binary`, else JSON. Returns "" or the
/// reason it could not ("cannot write 'PATH': REASON").
std::string writeGltf(const Scene& scene, const std::string& path, bool binary);

/// Base64 (RFC 4648, with padding) of `bytes`.
std::string base64(std::string_view bytes);

}  // namespace phigs::exporting
