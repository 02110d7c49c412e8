#pragma once
/// \file A scene (scene.hpp: the network unfolded into a tree) as X3D 3.3 in the XML encoding
/// (profile Interchange): one Transform per node (translation, rotation as axis and angle,
/// scale), one Group per mesh, DEF'd where it is first drawn and USE'd by every other node that
/// draws it; another colouring of the same geometry USEs its IndexedLineSet, PointSet or
/// IndexedFaceSet inside Shapes of its own Appearance; a text (when the unfolding keeps texts) as
/// a Text with its FontStyle in a Shape of an emissive Material, inside a Transform that places
/// the text plane (x3dTextFrame; the Text component, declared in the head); the animation as a TimeSensor,
/// Position- and OrientationInterpolators and ROUTEs into the moving Transforms.
#include <phigs/export/scene.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace phigs::exporting {

/// The X3D (XML encoding) text of `scene`. The unfolding gives every node a T·R·S matrix; in a
/// scene made otherwise, a shear is split into two Transforms (with a comment that says so) and
/// a projective matrix is an ExportError.
std::string x3dText(const Scene& scene);

/// Writes `scene` to `path` as X3D (atomically). Returns "" or the reason it could not
/// ("cannot write 'PATH': REASON"); ExportError as x3dText.
std::string writeX3d(const Scene& scene, const std::string& path);

/// The matrix from X3D's text frame (baseline along x from the origin, up along y, size in
/// units of the FontStyle's size) to the node's coordinates: rotation to the text plane and up
/// vector, the expansion factor as a scale along the baseline, translation to the text position;
/// nullopt when the plane is degenerate (the VTK workstation then draws nothing either).
std::optional<Matrix4> x3dTextFrame(const TextPrimitive& text);
/// The FontStyle justify values (major, minor) for the text's path and alignment (NORMAL as ISO
/// resolves it for the path): RIGHT path, LEFT/CENTRE/RIGHT → BEGIN/MIDDLE/END and
/// BASE/HALF/BOTTOM/TOP,CAP → FIRST/MIDDLE/END/BEGIN.
std::pair<std::string, std::string> x3dJustify(const TextPrimitive& text);
/// The value of a Text string field holding `text` as one MFString, for an attribute in single
/// quotes: '"' and '\\' backslash-escaped, & < > ' as XML entities, C0 controls as spaces, bytes
/// that are not UTF-8 as U+FFFD.
std::string x3dStringValue(const std::string& text);

/// The DEF name of mesh `mesh`'s Group ("M3_S12": mesh 3, of structure 12; "Sm4" for -4).
std::string x3dMeshName(const Scene& scene, std::size_t mesh);
/// The DEF name of part `part`'s geometry node ("P7_S12_E5": part 7, structure 12, element 5).
std::string x3dPartName(const Scene& scene, std::size_t part);
/// The DEF name of node `node`'s Transform, given to the nodes an animation moves ("N4_S12").
std::string x3dNodeName(const Scene& scene, std::size_t node);

}  // namespace phigs::exporting
