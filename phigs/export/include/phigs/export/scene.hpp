#pragma once
/// \file A structure network unfolded into a scene tree, the form glTF and OBJ take it in.
///
/// glTF nodes must form trees (a node has at most one parent), a PHIGS network is a DAG. So
/// every *execution* of a structure becomes a node of its own, one chain per execution path,
/// while the geometry of a structure is built once and shared by all of its executions.
///
/// The matrices on the nodes are PHIGS's own local transformations. The composite is C = G·L,
/// and EXECUTE STRUCTURE starts the child with G ← the parent's C and L ← I, so a node per
/// structure execution whose matrix is the parent's L at the EXECUTE gives that execution's G as
/// the product of the matrices from the root (the posted root starts with G = L = I). Inside one
/// structure, the primitives after the same transformation element (SET LOCAL or SET GLOBAL
/// TRANSFORMATION, or none) form one *group*: they share one L and one G. A group's primitives
/// are one mesh on a child node of the execution's node whose matrix is that L (the group before
/// any transformation element, where L = I, puts its mesh on the execution's node itself). After
/// SET GLOBAL TRANSFORMATION, G no longer depends on the parents (it is replaced, not composed),
/// so such a group's node hangs from the posted root's node with the matrix C = G·L.
///
/// glTF allows only translation · rotation · scale on a node. An affine matrix that is not one
/// (a shear, a non-uniform scale in a rotated frame) becomes two nodes: A = U·Σ·Vᵀ (singular
/// value decomposition of the linear part), the outer node T·R(U)·S(Σ), the inner one R(Vᵀ)
/// (a mirror is a negative scale). A projective matrix (bottom row not 0 0 0 1) cannot be put
/// on a node at all: it is *baked* into the coordinates (divided by w), its node has the
/// identity, and so has every node below it, whose geometry is then baked too (and shared only
/// by executions baked with the same matrix).
#include <phigs/phigs.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace phigs::exporting {

/// How a part's vertices are drawn (glTF's primitive modes).
enum class PartMode : int { Points = 0, Lines = 1, Triangles = 4 };

/// The geometry of one glTF primitive: one piece of one output primitive (a polyline's
/// segments, a fill area's triangles or its edges, a polymarker's points), in the coordinates of
/// the node its mesh hangs on.
struct Part {
  PartMode mode = PartMode::Lines;
  std::vector<Point3> positions;
  std::vector<std::uint32_t> indices;  ///< pairs (Lines) or triples (Triangles); empty for Points
  StructureId structure{};
  int element = 0;  ///< the output primitive's element number
  bool operator==(const Part&) const = default;
};

/// A material: the colour a workstation shows (sRGB components, from its colour table) and
/// whether it fills areas (two-sided) or draws lines and points.
struct Material {
  Colour colour;
  bool area = false;
  bool operator==(const Material&) const = default;
};

/// The geometry of one group of one structure: its parts, shared by every mesh drawn from it.
struct Geometry {
  std::string name;
  std::vector<std::size_t> parts;  ///< indices into Scene::parts
};

/// A mesh: a geometry with one material per part. Executions that inherit other colours get
/// another mesh over the same geometry (the same glTF accessors).
struct Mesh {
  std::string name;
  std::size_t geometry = 0;
  std::vector<std::size_t> materials;  ///< indices into Scene::materials, one per part
};

/// A node: a translation · rotation · scale matrix (never a shear or a projection), its children
/// and at most one mesh.
struct Node {
  std::string name;
  Matrix4 matrix{1.0};
  std::optional<std::size_t> parent;
  std::vector<std::size_t> children;
  std::optional<std::size_t> mesh;
  std::vector<std::size_t> texts;  ///< indices into Scene::texts (only when the unfolding keeps texts)
  StructureId structure{};         ///< the structure this node (an execution or a group of it) belongs to
};

/// A text primitive with the attributes the traversal gives it, in the coordinates of its node.
/// TEXT 3 lies in the plane of its two direction vectors (e1 along the first, e2 the part of the
/// second orthogonal to it), the character up vector within that plane, as the VTK workstation
/// lays it out; TEXT has the plane's x and y axes. ANNOTATION TEXT RELATIVE is drawn flat in NPC
/// on a workstation: here it is placed at its reference point in the node's x-y plane, its
/// annotation character height, up vector, path and alignment taken as the text's (the NPC
/// offset is not kept).
struct TextPrimitive {
  std::string text;  ///< as the program gave it (UTF-8)
  Point3 position{0.0};
  std::array<Vector3, 2> directions{Vector3(1, 0, 0), Vector3(0, 1, 0)};
  double height = 0.01;  ///< character height, in the node's coordinates
  Vector2 up{0.0, 1.0};  ///< character up vector, in the text plane
  TextPath path = TextPath::Right;
  TextAlignment alignment;
  double expansion = 1.0;  ///< character expansion factor
  double spacing = 0.0;    ///< character spacing (in character heights)
  Colour colour;
  bool annotation = false;  ///< an ANNOTATION TEXT RELATIVE (3)
  StructureId structure{};
  int element = 0;
  bool operator==(const TextPrimitive&) const = default;
};

/// Whether the unfolding keeps text primitives: X3D has a Text node, glTF and OBJ have none (they
/// count them in Scene::skippedTexts instead, and the nodes that would hold only text are pruned).
enum class Texts : std::uint8_t { Counted, Kept };

/// How one node moves: its translation, rotation and scale at each time of its animation
/// (only the ones that change are filled, one value per time).
struct NodeChannel {
  std::size_t node = 0;
  std::vector<Vector3> translations;
  std::vector<std::array<double, 4>> rotations;  ///< unit quaternions x, y, z, w
  std::vector<Vector3> scales;
};

/// The program's animation as node channels sampled at `times` (seconds from its start),
/// interpolated linearly between them (rotations by slerp).
struct SceneAnimation {
  std::string name;
  std::vector<double> times;
  std::vector<NodeChannel> channels;
  bool loop = false;  ///< the program's animation has no natural end (its sensors loop)
};

/// One output primitive the traversal reached, in traversal order: the node whose mesh draws it
/// in this execution (nullopt when the scene leaves it out: a counted text, or hidden by the
/// invisibility filter). A trace of the same traversal has its primitive rows in this order (the HTML page
/// highlights a trace row's primitive this way).
struct DrawnPrimitive {
  StructureId structure{};
  int element = 0;
  std::optional<std::size_t> node;
  bool operator==(const DrawnPrimitive&) const = default;
};

/// The unfolded network.
struct Scene {
  std::vector<Node> nodes;
  std::vector<std::size_t> roots;  ///< one node per posted structure, in traversal order
  std::vector<Part> parts;
  std::vector<Geometry> geometries;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<TextPrimitive> texts;   ///< with Texts::Kept: one per text drawn, on its node
  std::size_t skippedTexts = 0;       ///< with Texts::Counted: the text primitives left out
  std::size_t skippedPrimitives = 0;  ///< baked primitives with a vertex at or behind w = 0
  /// Primitives traversed with modelling clipping CLIP and a volume other than all of WC: the
  /// exported geometry is shared by every instance of an element, so they are exported whole.
  std::size_t unclippedPrimitives = 0;
  std::vector<std::string> warnings;  ///< what the exporter could not keep, for the user
  std::vector<SceneAnimation> animations;
  std::vector<DrawnPrimitive> primitives;  ///< every primitive event of the traversal, in order
};

/// Unfolds the networks posted on `ws` (in traversal order: lowest priority first), colours
/// from its colour table, primitives its invisibility filter hides left out.
Scene unfoldPostedNetworks(const Phigs& phigs, const Workstation& ws, Texts texts = Texts::Counted);
/// Unfolds the network below `root` as if it were posted alone; colours from `ws`'s colour
/// table, or the predefined table when `ws` is null.
Scene unfoldNetwork(const Phigs& phigs, StructureId root, const Workstation* ws = nullptr,
                    Texts texts = Texts::Counted);

/// The matrix name of a SET LOCAL / GLOBAL TRANSFORMATION (3) element ("" when it has none or
/// `e` is no transformation element).
std::string transformationMatrixName(const Element& e);

/// The product of the node matrices from the root down to `node` (its world matrix).
Matrix4 worldMatrix(const Scene& scene, std::size_t node);

/// translation · rotation · scale of a matrix that is one (TRS split of an affine matrix).
struct TrsFields {
  Vector3 translation{0.0};
  std::array<double, 4> rotation{0.0, 0.0, 0.0, 1.0};  ///< unit quaternion x, y, z, w
  Vector3 scale{1.0};
};
/// The TRS fields of `m`, which must be translation · rotation · scale.
TrsFields trsFields(const Matrix4& m);
/// An affine `m` as outer · inner, both translation · rotation · scale (inner is a rotation:
/// the identity when `m` needs no split). Singular value decomposition of the linear part.
std::pair<Matrix4, Matrix4> splitAffine(const Matrix4& m);
/// Whether `m` is affine (its bottom row is 0 0 0 1).
bool isAffine(const Matrix4& m) noexcept;

/// The components of an sRGB colour in linear light (what glTF's baseColorFactor holds).
std::array<double, 3> linearColour(const Colour& c) noexcept;

}  // namespace phigs::exporting
