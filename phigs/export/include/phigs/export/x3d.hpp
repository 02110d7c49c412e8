#pragma once
/// \file A scene (scene.hpp: the network unfolded into a tree) as X3D 3.3 in the XML encoding
/// (profile Interchange): one Transform per node (translation, rotation as axis and angle,
/// scale), one Group per mesh, DEF'd where it is first drawn and USE'd by every other node that
/// draws it; another colouring of the same geometry USEs its IndexedLineSet, PointSet or
/// IndexedFaceSet inside Shapes of its own Appearance; the animation as a TimeSensor,
/// Position- and OrientationInterpolators and ROUTEs into the moving Transforms.
#include <phigs/export/scene.hpp>

#include <cstddef>
#include <string>

namespace phigs::exporting {

/// The X3D (XML encoding) text of `scene`. The unfolding gives every node a T·R·S matrix; in a
/// scene made otherwise, a shear is split into two Transforms (with a comment that says so) and
/// a projective matrix is an ExportError.
std::string x3dText(const Scene& scene);

/// Writes `scene` to `path` as X3D (atomically). Returns "" or the reason it could not
/// ("cannot write 'PATH': REASON"); ExportError as x3dText.
std::string writeX3d(const Scene& scene, const std::string& path);

/// The DEF name of mesh `mesh`'s Group ("M3_S12": mesh 3, of structure 12; "Sm4" for -4).
std::string x3dMeshName(const Scene& scene, std::size_t mesh);
/// The DEF name of part `part`'s geometry node ("P7_S12_E5": part 7, structure 12, element 5).
std::string x3dPartName(const Scene& scene, std::size_t part);
/// The DEF name of node `node`'s Transform, given to the nodes an animation moves ("N4_S12").
std::string x3dNodeName(const Scene& scene, std::size_t node);

} // namespace phigs::exporting
