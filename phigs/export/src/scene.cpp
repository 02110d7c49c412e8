// The network unfolded into a scene tree (scene.hpp has the rule): a traversal observer that
// gives every structure execution a node and shares the geometry of a structure's groups.
#include <phigs/export/export_error.hpp>
#include <phigs/export/scene.hpp>
#include <phigs/gdp.hpp>
#include <phigs/geometry/plane.hpp>
#include <phigs/geometry/tessellation.hpp>
#include <phigs/traverser.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <type_traits>

namespace phigs::exporting {

namespace {

/// More executions or output primitives than this in one export are refused: a few lines of
/// program can build 2^50 instances, and every one of them would be a node.
constexpr std::size_t maxNodes = 2'000'000;

bool isIdentity(const Matrix4& m) noexcept { return m == Matrix4(1.0); }

bool isTransformation(const Element& e) noexcept {
  return std::holds_alternative<SetLocalTransformation3>(e) || std::holds_alternative<SetLocalTransformation>(e) ||
         std::holds_alternative<SetGlobalTransformation3>(e) || std::holds_alternative<SetGlobalTransformation>(e);
}
bool isGlobal(const Element& e) noexcept {
  return std::holds_alternative<SetGlobalTransformation3>(e) || std::holds_alternative<SetGlobalTransformation>(e);
}
/// What one output primitive contributes to a group: which piece, drawn how, in which colour.
/// Cells: the cells of a cell array in one colour index (`cellColour`), two triangles each.
enum class PieceKind : std::uint8_t { Polyline, Markers, Interior, Boundary, Edges, Cells };

struct Piece {
  const Element* element = nullptr;
  int elementNumber = 0;
  PieceKind kind = PieceKind::Polyline;
  Material material;
  int cellColour = -1;
};

/// The cells of a CELL ARRAY (3) in colour index `colour`: four corners and two triangles a cell.
void addCellTriangles(const CellParallelogram& paral, const ColourIndexArray& a, int colour, Part& part) {
  for (int row = 0; row < a.dy; ++row)
    for (int column = 0; column < a.dx; ++column) {
      if (a.at(column, row) != colour) continue;
      const auto base = static_cast<std::uint32_t>(part.positions.size());
      part.positions.insert(part.positions.end(),
                            {paral.corner(a, column, row), paral.corner(a, column + 1, row),
                             paral.corner(a, column + 1, row + 1), paral.corner(a, column, row + 1)});
      part.indices.insert(part.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
}

std::vector<Point3> lift(const std::vector<Point2>& points) {
  std::vector<Point3> out;
  out.reserve(points.size());
  for (const Point2& p : points) out.emplace_back(p.x, p.y, 0.0);
  return out;
}

/// The points of a polyline or polymarker, and the contours of a fill area, in 3D.
std::vector<std::vector<Point3>> contoursOf(const Element& e) {
  return std::visit(
      [](const auto& p) -> std::vector<std::vector<Point3>> {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polymarker3> || std::is_same_v<T, FillArea3>)
          return {p.points};
        else if constexpr (std::is_same_v<T, Polyline> || std::is_same_v<T, Polymarker> || std::is_same_v<T, FillArea>)
          return {lift(p.points)};
        else if constexpr (std::is_same_v<T, FillAreaSet3>)
          return p.sets;
        else if constexpr (std::is_same_v<T, FillAreaSet>) {
          std::vector<std::vector<Point3>> sets;
          for (const auto& s : p.sets) sets.push_back(lift(s));
          return sets;
        } else if constexpr (std::is_same_v<T, GeneralizedDrawingPrimitive3> ||
                             std::is_same_v<T, GeneralizedDrawingPrimitive>) {
          const std::optional<GdpConic> c = gdpConic(p);
          if (!c) return {};
          return {gdpOutline(*c)};  // within 1/1000 of its size: a page has no device pixels
        } else
          return {};
      },
      e);
}

/// The bake of a projective matrix: K·p divided by w; false when w ≤ 0 or not finite.
bool bakePoint(const std::optional<Matrix4>& bake, Point3& p) {
  if (bake) {
    const glm::dvec4 r = *bake * glm::dvec4(p, 1.0);
    if (!(r.w > 0) || !std::isfinite(r.w)) return false;
    p = Point3(r.x / r.w, r.y / r.w, r.z / r.w);
  }
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// The geometry of one piece; nullopt when it draws nothing or cannot be placed (a vertex at
/// infinity, or behind w = 0 of a baked projection).
std::optional<Part> buildPart(const Piece& piece, StructureId structure, const std::optional<Matrix4>& bake,
                              bool& unplaceable) {
  Part part;
  part.structure = structure;
  part.element = piece.elementNumber;
  std::vector<std::vector<Point3>> sets = contoursOf(*piece.element);
  const auto place = [&](std::vector<Point3>& points) {
    for (Point3& p : points)
      if (!bakePoint(bake, p)) return false;
    return true;
  };
  switch (piece.kind) {
    case PieceKind::Polyline: {
      part.mode = PartMode::Lines;
      if (sets.empty() || sets[0].size() < 2) return std::nullopt;
      part.positions = sets[0];
      for (std::uint32_t i = 0; i + 1 < part.positions.size(); ++i) part.indices.insert(part.indices.end(), {i, i + 1});
      break;
    }
    case PieceKind::Markers:
      part.mode = PartMode::Points;
      if (sets.empty() || sets[0].empty()) return std::nullopt;
      part.positions = sets[0];
      break;
    case PieceKind::Boundary:
    case PieceKind::Edges: {
      part.mode = PartMode::Lines;
      for (const auto& s : sets) {
        if (s.size() < 2) continue;
        const auto base = static_cast<std::uint32_t>(part.positions.size());
        part.positions.insert(part.positions.end(), s.begin(), s.end());
        const auto n = static_cast<std::uint32_t>(s.size());
        for (std::uint32_t i = 0; i < n; ++i) part.indices.insert(part.indices.end(), {base + i, base + (i + 1) % n});
      }
      if (part.indices.empty()) return std::nullopt;
      break;
    }
    case PieceKind::Cells: {
      part.mode = PartMode::Triangles;
      std::visit(
          [&](const auto& p) {
            using T = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<T, CellArray3> || std::is_same_v<T, CellArray>)
              addCellTriangles(cellParallelogram(p), p.colours, piece.cellColour, part);
          },
          *piece.element);
      if (part.indices.empty()) return std::nullopt;
      break;
    }
    case PieceKind::Interior: {
      part.mode = PartMode::Triangles;
      // Odd-even fill of the projection along the plane's major axis (an affine map of the plane:
      // the region and the crossings' weights carry over), as the VTK workstation fills it.
      std::vector<Point3> vertices;
      for (const auto& s : sets) vertices.insert(vertices.end(), s.begin(), s.end());
      const Vector3 n = glm::abs(geometry::areaNormal(sets));
      if (!(n.x + n.y + n.z > 1e-300)) return std::nullopt;
      const int axis = n.x >= n.y && n.x >= n.z ? 0 : (n.y >= n.z ? 1 : 2);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::vector<std::vector<Point2>> contours;
      for (const auto& s : sets) {
        std::vector<Point2> c;
        for (const Point3& p : s) c.emplace_back(p[u], p[v]);
        contours.push_back(std::move(c));
      }
      geometry::Tessellation t = geometry::tessellate(contours, geometry::WindingRule::OddEven);
      geometry::extendToAddedVertices(t, vertices);
      if (t.triangles.empty()) return std::nullopt;
      part.positions = std::move(vertices);
      for (const std::int32_t i : t.triangles) part.indices.push_back(static_cast<std::uint32_t>(i));
      break;
    }
  }
  if (!place(part.positions)) {
    unplaceable = true;
    return std::nullopt;
  }
  return part;
}

/// Unfolds the traversal into a Scene.
class Unfolder final : public TraversalObserver {
 public:
  Unfolder(const Phigs& phigs, const Workstation* ws, Scene& scene, Texts texts)
      : phigs_(phigs), ws_(ws), scene_(scene), texts_(texts) {}

  TraversalEvents wantedEvents() const override {
    return TraversalEvents::Elements | TraversalEvents::Primitives | TraversalEvents::Executes |
           TraversalEvents::Returns;
  }

  void beginPosted(StructureId root, const TraversalState&) override {
    root_ = addNode(std::nullopt, nameOf(root) + " (posted)", Matrix4(1.0), root);
    scene_.roots.push_back(root_);
    frames_.clear();
    frames_.push_back(Frame{root, root_});
  }

  void endPosted(StructureId) override {
    while (!frames_.empty()) finish();
  }

  void element(const TraversalContext& at, const Element& e, const TraversalState& state) override {
    if (!isTransformation(e)) return;
    Frame& f = frames_.back();
    f.local = state.local();
    f.global = state.global();
    f.lastTransformation = at.element;
    f.transformationName = transformationMatrixName(e);
    if (isGlobal(e)) f.globalReplaced = true;
  }

  void execute(const TraversalContext& at, StructureId child, const TraversalState&) override {
    Frame& f = frames_.back();
    std::string name =
        nameOf(child) + " from " + std::to_string(toInt(at.structure)) + "/" + std::to_string(at.element);
    if (!f.transformationName.empty()) name += " · " + f.transformationName;
    Frame next{child, 0};
    if (f.globalReplaced) {
      // G was replaced by SET GLOBAL TRANSFORMATION: the child's G is C, whatever the parents.
      place(next, root_, f.global * f.local, std::nullopt, name);
    } else {
      place(next, f.node, f.local, f.bake, name);
    }
    frames_.push_back(std::move(next));
  }

  void returned(const TraversalContext&, StructureId, const TraversalState&) override { finish(); }

  void primitive(const TraversalContext& at, const Element& e, const TraversalState& state) override {
    scene_.primitives.push_back(DrawnPrimitive{at.structure, at.element, std::nullopt});
    // BUNDLED aspects: the workstation's bundles, or the predefined ones without a workstation.
    std::optional<TraversalState> bundled;
    const TraversalState& s = drawnState(state, ws_ ? ws_->bundleTables() : predefinedBundles(), bundled);
    if (ws_ && ws_->invisibilityFilter().eligible(s.nameSet)) return;
    if (s.modellingClippingIndicator == ClippingIndicator::Clip && !s.modellingClippingVolume().empty())
      ++scene_.unclippedPrimitives;
    // The group of every primitive that is not text, which also names the node that draws it.
    const auto drawn = [&]() -> Group& {
      Group& g = group(frames_.back(), s);
      scene_.primitives.back().node = g.node;
      return g;
    };
    const auto add = [&](Group& g, PieceKind kind, int colourIndex, bool area) {
      g.pieces.push_back(Piece{&e, at.element, kind, Material{colour(colourIndex), area}});
    };
    const auto fill = [&] {
      Group& g = drawn();
      switch (s.interiorStyle) {
        case InteriorStyle::Empty:
          break;
        case InteriorStyle::Hollow:
          add(g, PieceKind::Boundary, s.interiorColourIndex, false);
          break;
        case InteriorStyle::Pattern:
          g.pieces.push_back(
              Piece{&e, at.element, PieceKind::Interior, Material{patternColour(s.interiorStyleIndex), true}});
          break;
        default:
          add(g, PieceKind::Interior, s.interiorColourIndex, true);
          break;  // SOLID, HATCH
      }
      if (s.edgeFlag == EdgeFlag::On) add(g, PieceKind::Edges, s.edgeColourIndex, false);
    };
    visitPrimitive(e, [&](const auto& p) {
      using T = std::decay_t<decltype(p)>;
      if constexpr (std::is_same_v<T, Text3> || std::is_same_v<T, Text> || std::is_same_v<T, AnnotationText3> ||
                    std::is_same_v<T, AnnotationText>) {
        // Kept texts join the execution's group but name no drawn node: the page's rows skip them.
        if (texts_ == Texts::Counted)
          ++scene_.skippedTexts;
        else
          addText(at, e, s, group(frames_.back(), s));
      } else if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polyline>)
        add(drawn(), PieceKind::Polyline, s.polylineColourIndex, false);
      else if constexpr (std::is_same_v<T, Polymarker3> || std::is_same_v<T, Polymarker>)
        add(drawn(), PieceKind::Markers, s.polymarkerColourIndex, false);
      else if constexpr (std::is_same_v<T, FillArea3> || std::is_same_v<T, FillArea> ||
                         std::is_same_v<T, FillAreaSet3> || std::is_same_v<T, FillAreaSet>)
        fill();
      else if constexpr (std::is_same_v<T, CellArray3> || std::is_same_v<T, CellArray>) {
        // One piece per colour index, in the order the cells first use them: exact face colours.
        Group& g = drawn();
        std::set<int> seen;
        for (const int index : p.colours.colours) {
          if (!seen.insert(index).second) continue;
          g.pieces.push_back(Piece{&e, at.element, PieceKind::Cells, Material{colour(index), true}, index});
        }
      } else if constexpr (std::is_same_v<T, GeneralizedDrawingPrimitive3> ||
                           std::is_same_v<T, GeneralizedDrawingPrimitive>) {
        const std::optional<GdpConic> c = gdpConic(p);
        if (!c)
          return;  // not drawn by the workstation either
        else if (c->area)
          fill();
        else
          add(drawn(), PieceKind::Polyline, s.polylineColourIndex, false);
      } else
        static_assert(alwaysFalse<T>, "every output primitive is exported or counted as skipped");
    });
  }

 private:
  /// The primitives of one execution that follow the same transformation element.
  struct Group {
    std::size_t node = 0;
    std::optional<Matrix4> bake;
    int after = 0;  ///< the transformation element they follow (0: none)
    std::vector<Piece> pieces;
  };
  /// One structure execution on the traversal's path.
  struct Frame {
    Frame(StructureId s, std::size_t n) : structure(s), node(n) {}
    StructureId structure{};
    std::size_t node = 0;             ///< its node: the world matrix is this execution's G (times bake)
    std::optional<Matrix4> bake;      ///< a projective part of G below the node, baked into coordinates
    Matrix4 local{1.0}, global{1.0};  ///< L and G after the last transformation element
    int lastTransformation = 0;
    std::string transformationName;
    bool globalReplaced = false;
    std::map<int, Group> groups;
  };

  /// A text primitive on its group's node (a text has no geometry to share: each execution
  /// draws its own, in the colour it inherits).
  void addText(const TraversalContext& at, const Element& e, const TraversalState& s, const Group& g) {
    if (scene_.texts.size() >= maxNodes)
      throw ExportError("the network draws more than " + std::to_string(maxNodes) + " texts: too many to export");
    TextPrimitive t;
    t.structure = at.structure;
    t.element = at.element;
    t.colour = colour(s.textColourIndex);
    t.height = s.characterHeight;
    t.up = s.characterUpVector;
    t.path = s.textPath;
    t.alignment = s.textAlignment;
    t.expansion = s.characterExpansionFactor;
    t.spacing = s.characterSpacing;
    const auto annotate = [&t, &s](const Point3& referencePoint, const std::string& text) {
      t.annotation = true;
      t.position = referencePoint;
      t.text = text;
      t.height = s.annotationCharacterHeight;
      t.up = s.annotationCharacterUpVector;
      t.path = s.annotationTextPath;
      t.alignment = s.annotationTextAlignment;
    };
    if (const auto* p = std::get_if<Text3>(&e)) {
      t.position = p->position;
      t.directions = p->directions;
      t.text = p->text;
    } else if (const auto* q = std::get_if<Text>(&e)) {
      t.position = Point3(q->position, 0.0);
      t.text = q->text;
    } else if (const auto* a = std::get_if<AnnotationText3>(&e)) {
      annotate(a->referencePoint, a->text);
    } else if (const auto* b = std::get_if<AnnotationText>(&e)) {
      annotate(Point3(b->referencePoint, 0.0), b->text);
    }
    if (g.bake) {  // a projective group: the position and the plane's ends baked (exact at the position)
      Point3 ends[2] = {t.position + t.directions[0], t.position + t.directions[1]};
      if (!bakePoint(g.bake, t.position) || !bakePoint(g.bake, ends[0]) || !bakePoint(g.bake, ends[1])) {
        ++scene_.skippedPrimitives;
        return;
      }
      t.directions = {ends[0] - t.position, ends[1] - t.position};
    }
    scene_.primitives.back().node = g.node;
    scene_.texts.push_back(std::move(t));
    scene_.nodes[g.node].texts.push_back(scene_.texts.size() - 1);
  }

  /// "structure 4 [label 10, 20]": its identifier and labels (found once per structure).
  const std::string& nameOf(StructureId id) {
    const auto known = names_.find(id);
    if (known != names_.end()) return known->second;
    std::string name = "structure " + std::to_string(toInt(id));
    if (const Structure* s = phigs_.store().find(id)) {
      std::string labels;
      for (const Element& e : s->elements())
        if (const auto* l = std::get_if<Label>(&e)) labels += (labels.empty() ? "" : ", ") + std::to_string(l->label);
      if (!labels.empty()) name += " [label " + labels + "]";
    }
    return names_.emplace(id, std::move(name)).first->second;
  }

  Colour colour(int index) const {
    if (ws_) return ws_->realizedColour(index);
    return predefinedColour(index >= 0 && index < predefinedColourCount ? index : 1);
  }
  /// Interior style PATTERN: the pattern's average colour (as the VTK workstation fills an area
  /// whose pattern cells it cannot draw).
  Colour patternColour(int index) const {
    const PatternRepresentation pattern = ws_ ? ws_->realizedPattern(index) : predefinedPattern();
    Colour sum;
    for (const int i : pattern.colours) {
      const Colour c = colour(i);
      sum.red += c.red;
      sum.green += c.green;
      sum.blue += c.blue;
    }
    const auto n = static_cast<double>(std::max<std::size_t>(1, pattern.colours.size()));
    return Colour{sum.red / n, sum.green / n, sum.blue / n};
  }

  std::size_t addNode(std::optional<std::size_t> parent, std::string name, const Matrix4& matrix, StructureId s) {
    if (scene_.nodes.size() >= maxNodes)
      throw ExportError("the network unfolds into more than " + std::to_string(maxNodes) +
                        " nodes (structure executions and primitive groups): too many to export");
    Node n;
    n.name = std::move(name);
    n.matrix = matrix;
    n.parent = parent;
    n.structure = s;
    scene_.nodes.push_back(std::move(n));
    const std::size_t index = scene_.nodes.size() - 1;
    if (parent) scene_.nodes[*parent].children.push_back(index);
    return index;
  }

  /// Gives `frame` its node below `parent` for the matrix `m` (after the parent's own bake):
  /// a TRS node, two for an affine matrix that is not one, the identity and a bake for a
  /// projective one.
  void place(Frame& frame, std::size_t parent, const Matrix4& m, const std::optional<Matrix4>& parentBake,
             const std::string& name) {
    if (parentBake || !isAffine(m)) {
      frame.node = addNode(parent, name + " (projective: baked)", Matrix4(1.0), frame.structure);
      frame.bake = parentBake ? *parentBake * m : m;
      return;
    }
    const auto [outer, inner] = splitAffine(m);
    frame.node = addNode(parent, name, outer, frame.structure);
    if (!isIdentity(inner))
      frame.node = addNode(frame.node, name + " (shear: rotation of the split)", inner, frame.structure);
  }

  Group& group(Frame& f, const TraversalState& s) {
    const auto it = f.groups.find(f.lastTransformation);
    if (it != f.groups.end()) return it->second;
    Group g;
    g.after = f.lastTransformation;
    if (f.lastTransformation == 0) {  // L = I: the execution's own node
      g.node = f.node;
      g.bake = f.bake;
    } else {
      std::string name = nameOf(f.structure) + " after element " + std::to_string(f.lastTransformation);
      if (!f.transformationName.empty()) name += " · " + f.transformationName;
      Frame holder{f.structure, 0};
      if (f.globalReplaced)
        place(holder, root_, s.composite(), std::nullopt, name);
      else
        place(holder, f.node, s.local(), f.bake, name);
      g.node = holder.node;
      g.bake = holder.bake;
    }
    return f.groups.emplace(f.lastTransformation, std::move(g)).first->second;
  }

  /// The structure execution on top of the stack has ended: its groups get their meshes.
  void finish() {
    Frame& f = frames_.back();
    for (auto& [after, g] : f.groups) attachMesh(f.structure, g);
    frames_.pop_back();
  }

  void attachMesh(StructureId structure, const Group& g) {
    if (g.pieces.empty()) return;
    // The geometry: the same structure, group, pieces and bake draw the same parts.
    std::string key;
    const auto append = [&key](const void* data, std::size_t n) { key.append(static_cast<const char*>(data), n); };
    const std::int32_t id = toInt(structure);
    append(&id, sizeof id);
    append(&g.after, sizeof g.after);
    const bool baked = g.bake.has_value();
    append(&baked, sizeof baked);
    if (baked) append(&(*g.bake)[0][0], sizeof(Matrix4));
    for (const Piece& p : g.pieces) {
      append(&p.elementNumber, sizeof p.elementNumber);
      append(&p.kind, sizeof p.kind);
      append(&p.cellColour, sizeof p.cellColour);
    }
    auto found = geometries_.find(key);
    if (found == geometries_.end()) {
      Built built;
      Geometry geometry;
      geometry.name = nameOf(structure) + (g.after ? " after element " + std::to_string(g.after) : std::string());
      if (baked) geometry.name += " (baked)";
      for (const Piece& p : g.pieces) {
        bool unplaceable = false;
        std::optional<Part> part = buildPart(p, structure, g.bake, unplaceable);
        if (unplaceable) ++scene_.skippedPrimitives;
        if (!part) {
          built.partOfPiece.push_back(std::nullopt);
          continue;
        }
        scene_.parts.push_back(std::move(*part));
        geometry.parts.push_back(scene_.parts.size() - 1);
        built.partOfPiece.push_back(geometry.parts.size() - 1);
      }
      scene_.geometries.push_back(std::move(geometry));
      built.geometry = scene_.geometries.size() - 1;
      found = geometries_.emplace(std::move(key), std::move(built)).first;
    }
    const Built& built = found->second;
    if (scene_.geometries[built.geometry].parts.empty()) return;
    std::vector<std::size_t> materials;
    for (std::size_t i = 0; i < g.pieces.size(); ++i)
      if (built.partOfPiece[i]) materials.push_back(materialIndex(g.pieces[i].material));
    const auto meshKey = std::make_pair(built.geometry, materials);
    auto mesh = meshes_.find(meshKey);
    if (mesh == meshes_.end()) {
      Mesh m;
      m.name = scene_.geometries[built.geometry].name;
      const std::size_t variants = ++variantsOf_[built.geometry];
      if (variants > 1) m.name += " (colours " + std::to_string(variants) + ")";
      m.geometry = built.geometry;
      m.materials = materials;
      scene_.meshes.push_back(std::move(m));
      mesh = meshes_.emplace(meshKey, scene_.meshes.size() - 1).first;
    }
    scene_.nodes[g.node].mesh = mesh->second;
  }

  std::size_t materialIndex(const Material& m) {
    const auto it = std::find(scene_.materials.begin(), scene_.materials.end(), m);
    if (it != scene_.materials.end()) return static_cast<std::size_t>(it - scene_.materials.begin());
    scene_.materials.push_back(m);
    return scene_.materials.size() - 1;
  }

  struct Built {
    std::size_t geometry = 0;
    std::vector<std::optional<std::size_t>> partOfPiece;  ///< index into the geometry's parts
  };

  const Phigs& phigs_;
  const Workstation* ws_;
  Scene& scene_;
  Texts texts_;
  std::size_t root_ = 0;
  std::vector<Frame> frames_;
  std::map<std::string, Built> geometries_;
  std::map<std::pair<std::size_t, std::vector<std::size_t>>, std::size_t> meshes_;
  std::map<std::size_t, std::size_t> variantsOf_;
  std::map<StructureId, std::string> names_;
};

/// Removes nodes that hold nothing (no mesh, no kept text, no children left: an execution that
/// draws only counted text, or only after SET GLOBAL TRANSFORMATION), except the posted roots;
/// renumbers the rest.
void pruneEmptyNodes(Scene& scene) {
  std::vector<bool> keep(scene.nodes.size(), true);
  std::vector<std::size_t> kept(scene.nodes.size(), 0);  // kept children per node
  for (std::size_t n = scene.nodes.size(); n-- > 0;) {   // children come after their parents
    const Node& node = scene.nodes[n];
    keep[n] = node.mesh || !node.texts.empty() || kept[n] > 0 || !node.parent;
    if (keep[n] && node.parent) ++kept[*node.parent];
  }
  std::vector<std::size_t> index(scene.nodes.size(), 0);
  std::vector<Node> nodes;
  for (std::size_t n = 0; n < scene.nodes.size(); ++n)
    if (keep[n]) {
      index[n] = nodes.size();
      nodes.push_back(std::move(scene.nodes[n]));
    }
  for (Node& node : nodes) {
    if (node.parent) node.parent = index[*node.parent];
    std::vector<std::size_t> children;
    for (const std::size_t c : node.children)
      if (keep[c]) children.push_back(index[c]);
    node.children = std::move(children);
  }
  for (std::size_t& r : scene.roots) r = index[r];
  for (DrawnPrimitive& p : scene.primitives)
    if (p.node) p.node = keep[*p.node] ? std::optional(index[*p.node]) : std::nullopt;
  scene.nodes = std::move(nodes);
}

void finishScene(Scene& scene) {
  pruneEmptyNodes(scene);
  if (scene.skippedTexts)
    scene.warnings.push_back(
        std::to_string(scene.skippedTexts) +
        " text primitive(s) (TEXT, ANNOTATION TEXT) not exported: glTF, OBJ and the web page have no "
        "text (.x3d keeps it)");
  if (scene.skippedPrimitives)
    scene.warnings.push_back(std::to_string(scene.skippedPrimitives) +
                             " primitive(s) not exported: a vertex at infinity or behind a projective transformation");
  if (scene.unclippedPrimitives)
    scene.warnings.push_back(std::to_string(scene.unclippedPrimitives) +
                             " primitive(s) exported whole: modelling clipping is not applied by the exporter (phigs "
                             "render draws it)");
}

/// A 3×3 rotation (orthonormal, det +1) as a unit quaternion x, y, z, w.
std::array<double, 4> quaternionOf(const glm::dmat3& r) {
  const glm::dquat q = glm::normalize(glm::quat_cast(r));
  return {q.x, q.y, q.z, q.w};
}

/// A unit vector orthogonal to the unit vectors in `basis` (0, 1 or 2 of them).
Vector3 completeBasis(const std::vector<Vector3>& basis) {
  if (basis.size() == 2) return glm::normalize(glm::cross(basis[0], basis[1]));
  const Vector3 axes[3] = {Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)};
  Vector3 best(0.0);
  for (const Vector3& a : axes) {
    Vector3 c = a;
    for (const Vector3& b : basis) c -= glm::dot(c, b) * b;
    if (glm::length(c) > glm::length(best)) best = c;
  }
  return glm::normalize(best);
}

}  // namespace

bool isAffine(const Matrix4& m) noexcept {
  return entry(m, 3, 0) == 0.0 && entry(m, 3, 1) == 0.0 && entry(m, 3, 2) == 0.0 && entry(m, 3, 3) == 1.0;
}

std::pair<Matrix4, Matrix4> splitAffine(const Matrix4& m) {
  // One-sided Jacobi: A·V = B with orthogonal columns (V stays I when A's are already), then
  // B = U·Σ with Σ the column lengths, so A = U·Σ·Vᵀ.
  glm::dmat3 b(m);  // the linear part (columns)
  glm::dmat3 v(1.0);
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (int i = 0; i < 2; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double alpha = glm::dot(b[i], b[i]), beta = glm::dot(b[j], b[j]), gamma = glm::dot(b[i], b[j]);
        if (!(std::abs(gamma) > 1e-15 * std::sqrt(alpha * beta))) continue;
        rotated = true;
        const double zeta = (beta - alpha) / (2 * gamma);
        const double t = (zeta >= 0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
        const double c = 1 / std::sqrt(1 + t * t), s = c * t;
        const Vector3 bi = b[i], vi = v[i];
        b[i] = c * bi - s * b[j];
        b[j] = s * bi + c * b[j];
        v[i] = c * vi - s * v[j];
        v[j] = s * vi + c * v[j];
      }
    if (!rotated) break;
  }
  Vector3 sigma;
  glm::dmat3 u(1.0);
  std::vector<Vector3> found;
  std::vector<int> missing;
  const double largest = std::max({glm::length(b[0]), glm::length(b[1]), glm::length(b[2])});
  for (int i = 0; i < 3; ++i) {
    sigma[i] = glm::length(b[i]);
    if (sigma[i] > 1e-300 && sigma[i] > 1e-15 * largest) {
      u[i] = b[i] / sigma[i];
      found.push_back(u[i]);
    } else {
      missing.push_back(i);
    }
  }
  for (const int i : missing) {  // a singular matrix: a zero scale along any direction
    sigma[i] = 0;
    u[i] = completeBasis(found);
    found.push_back(u[i]);
  }
  // U and V rotations: a mirror is a negative scale (σ_k u_k v_kᵀ keeps its sign).
  if (glm::determinant(v) < 0) {
    v[0] = -v[0];
    sigma[0] = -sigma[0];
  }
  if (glm::determinant(u) < 0) {
    u[1] = -u[1];
    sigma[1] = -sigma[1];
  }
  Matrix4 outer(u * glm::dmat3(glm::scale(Matrix4(1.0), sigma)));
  outer[3] = m[3];
  const Matrix4 inner(glm::transpose(v));
  return {outer, inner};
}

TrsFields trsFields(const Matrix4& m) {
  TrsFields f;
  f.translation = Vector3(m[3]);
  glm::dmat3 r(m);
  for (int i = 0; i < 3; ++i) {
    f.scale[i] = glm::length(r[i]);
    if (f.scale[i] > 0) r[i] /= f.scale[i];
  }
  for (int i = 0; i < 3; ++i)
    if (f.scale[i] == 0) {  // a zero scale: any rotation of that axis will do
      std::vector<Vector3> basis;
      for (int j = 0; j < 3; ++j)
        if (f.scale[j] != 0 && j != i) basis.push_back(r[j]);
      r[i] = completeBasis(basis);
    }
  if (glm::determinant(r) < 0) {
    r[0] = -r[0];
    f.scale[0] = -f.scale[0];
  }
  f.rotation = quaternionOf(r);
  return f;
}

std::string transformationMatrixName(const Element& e) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, SetLocalTransformation3> || std::is_same_v<T, SetLocalTransformation> ||
                      std::is_same_v<T, SetGlobalTransformation3> || std::is_same_v<T, SetGlobalTransformation>)
          return x.name;
        else
          return {};
      },
      e);
}

Matrix4 worldMatrix(const Scene& scene, std::size_t node) {
  Matrix4 m = scene.nodes.at(node).matrix;
  for (std::optional<std::size_t> p = scene.nodes[node].parent; p; p = scene.nodes[*p].parent)
    m = scene.nodes[*p].matrix * m;
  return m;
}

std::array<double, 3> linearColour(const Colour& c) noexcept {
  return {linearFromSrgb(c.red), linearFromSrgb(c.green), linearFromSrgb(c.blue)};
}

Scene unfoldPostedNetworks(const Phigs& phigs, const Workstation& ws, Texts texts) {
  Scene scene;
  Unfolder unfolder(phigs, &ws, scene, texts);
  Traverser(phigs.store()).traversePosted(ws, unfolder);
  finishScene(scene);
  return scene;
}

Scene unfoldNetwork(const Phigs& phigs, StructureId root, const Workstation* ws, Texts texts) {
  if (!phigs.store().exists(root)) throw ExportError("structure " + std::to_string(toInt(root)) + " does not exist");
  Scene scene;
  Unfolder unfolder(phigs, ws, scene, texts);
  Traverser(phigs.store()).traverse(root, unfolder);
  finishScene(scene);
  return scene;
}

}  // namespace phigs::exporting
