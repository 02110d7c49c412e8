#pragma once
// Shared by the export tests: running structure programs, what the traversal draws (the
// reference), and reading a written glTF back (nodes' world matrices, decoded accessors).
#include <phigs/export/gltf.hpp>
#include <phigs/gdp.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/trace.hpp>
#include <phigs/traverser.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/gtc/quaternion.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace phigs::exporting::test {

/// A path below the source tree (PHIGS_SOURCE_DIR is set by CTest).
inline std::string source(const std::string& relative) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  return std::string(root ? root : ".") + "/" + relative;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A PHIGS session that ran a structure program (its trace workstations hold the postings).
struct Session {
  Phigs phigs;
  std::ostringstream out, err;
  script::SourceFile file;
  std::unique_ptr<script::Interpreter> interpreter;
  explicit Session(const std::string& text, const std::string& name = "test.phs") {
    registerTraceWorkstation(phigs);
    interpreter =
        std::make_unique<script::Interpreter>(phigs, script::ScriptOptions{}, script::ScriptHooks{}, out, err);
    file = script::SourceFile{name, text};
    interpreter->run(script::parse(file));
  }
  static std::unique_ptr<Session> ofFile(const std::string& relative) {
    return std::make_unique<Session>(readText(source(relative)), relative);
  }
  const Workstation& ws(int id = 1) const { return *phigs.workstation(WorkstationId{id}); }
};

/// One drawn piece in world coordinates: which element, drawn how, its vertices.
struct Drawn {
  int structure = 0, element = 0, mode = 0;
  bool fillArea = false;
  std::vector<Point3> points;  ///< the element's own points (contours one after the other), in world coordinates
};

/// What the traversal draws: every polyline, polymarker and fill area instance, its points
/// through the composite C (divided by w). Fill areas count as the mode of their interior; a
/// cell array is one triangle piece per colour index.
class ReferenceObserver : public TraversalObserver {
 public:
  TraversalEvents wantedEvents() const override { return TraversalEvents::Primitives; }
  void primitive(const TraversalContext& at, const Element& e, const TraversalState& s) override {
    Drawn d{toInt(at.structure), at.element, -1, false, {}};
    const auto add = [&](const Point3& p) {
      const glm::dvec4 r = s.composite() * glm::dvec4(p, 1.0);
      d.points.emplace_back(r.x / r.w, r.y / r.w, r.z / r.w);
    };
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polymarker3> ||
                        std::is_same_v<T, FillArea3>) {
            for (const Point3& p : x.points) add(p);
          } else if constexpr (std::is_same_v<T, Polyline> || std::is_same_v<T, Polymarker> ||
                               std::is_same_v<T, FillArea>) {
            for (const Point2& p : x.points) add(Point3(p, 0.0));
          } else if constexpr (std::is_same_v<T, FillAreaSet3>) {
            for (const auto& set : x.sets)
              for (const Point3& p : set) add(p);
          } else if constexpr (std::is_same_v<T, FillAreaSet>) {
            for (const auto& set : x.sets)
              for (const Point2& p : set) add(Point3(p, 0.0));
          } else if constexpr (std::is_same_v<T, GeneralizedDrawingPrimitive3> ||
                               std::is_same_v<T, GeneralizedDrawingPrimitive>) {
            // A registered GDP is its outline: an arc a polyline, the others fill areas.
            if (const auto c = gdpConic(x)) {
              for (const Point3& p : gdpOutline(*c)) add(p);
              d.fillArea = c->area;
              d.mode = !c->area                                   ? 1
                       : s.interiorStyle == InteriorStyle::Hollow ? 1
                       : s.interiorStyle == InteriorStyle::Empty  ? -1
                                                                  : 4;
            }
          }
          if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polyline>) d.mode = 1;
          if constexpr (std::is_same_v<T, Polymarker3> || std::is_same_v<T, Polymarker>) d.mode = 0;
          if constexpr (std::is_same_v<T, FillArea3> || std::is_same_v<T, FillArea> ||
                        std::is_same_v<T, FillAreaSet3> || std::is_same_v<T, FillAreaSet>)
            d.fillArea = true;
          if constexpr (std::is_same_v<T, FillArea3> || std::is_same_v<T, FillArea> ||
                        std::is_same_v<T, FillAreaSet3> || std::is_same_v<T, FillAreaSet>)
            d.mode = s.interiorStyle == InteriorStyle::Hollow ? 1 : s.interiorStyle == InteriorStyle::Empty ? -1 : 4;
        },
        e);
    if (d.fillArea && s.edgeFlag == EdgeFlag::On) ++edges;
    std::vector<Drawn> cells = cellPieces(at, e, s.composite());
    if (d.mode < 0 && cells.empty()) return;  // text, an EMPTY interior, an empty cell array
    if (d.mode >= 0) drawn.push_back(std::move(d));
    for (Drawn& c : cells) drawn.push_back(std::move(c));
    structures.insert(toInt(at.structure));
    // The group: the last transformation element before the primitive in its structure.
    const Structure& st = *store->find(at.structure);
    int after = 0;
    for (int k = 1; k < at.element; ++k) {
      const ElementType t = typeOf(st.elements()[static_cast<std::size_t>(k - 1)]);
      if (t == elementType<SetLocalTransformation3> || t == elementType<SetLocalTransformation> ||
          t == elementType<SetGlobalTransformation3> || t == elementType<SetGlobalTransformation>)
        after = k;
    }
    groups.insert({toInt(at.structure), after});
  }
  /// A cell array: one triangle piece per colour index, in the order the cells first use it,
  /// each cell's corners P + c (Q − P) / dx + r (R − P) / dy (the 2D rectangle: Q = (qx, py),
  /// R = (px, qy)).
  static std::vector<Drawn> cellPieces(const TraversalContext& at, const Element& e, const Matrix4& composite) {
    std::vector<Drawn> out;
    Point3 p, q, r;
    const ColourIndexArray* a = nullptr;
    if (const auto* c3 = std::get_if<CellArray3>(&e)) {
      p = c3->p, q = c3->q, r = c3->r, a = &c3->colours;
    } else if (const auto* c2 = std::get_if<CellArray>(&e)) {
      p = Point3(c2->p, 0), q = Point3(c2->q.x, c2->p.y, 0), r = Point3(c2->p.x, c2->q.y, 0), a = &c2->colours;
    } else {
      return out;
    }
    std::vector<int> order;
    for (const int i : a->colours)
      if (std::find(order.begin(), order.end(), i) == order.end()) order.push_back(i);
    const auto corner = [&](int column, int row) {
      return p + (q - p) * (double(column) / a->dx) + (r - p) * (double(row) / a->dy);
    };
    for (const int index : order) {
      Drawn d{toInt(at.structure), at.element, 4, false, {}};
      for (int row = 0; row < a->dy; ++row)
        for (int column = 0; column < a->dx; ++column)
          if (a->colours[static_cast<std::size_t>(row * a->dx + column)] == index)
            for (const Point3& k :
                 {corner(column, row), corner(column + 1, row), corner(column + 1, row + 1), corner(column, row + 1)}) {
              const glm::dvec4 w = composite * glm::dvec4(k, 1.0);
              d.points.emplace_back(w.x / w.w, w.y / w.w, w.z / w.w);
            }
      out.push_back(std::move(d));
    }
    return out;
  }
  const StructureStore* store = nullptr;
  std::vector<Drawn> drawn;
  std::size_t edges = 0;                 ///< fill area instances drawn with edges
  std::set<int> structures;              ///< structures with output primitives drawn
  std::set<std::pair<int, int>> groups;  ///< (structure, last transformation element)
};

inline ReferenceObserver reference(const Phigs& phigs, const Workstation& ws) {
  ReferenceObserver r;
  r.store = &phigs.store();
  Traverser(phigs.store()).traversePosted(ws, r);
  return r;
}

/// A glTF file read back.
struct Gltf {
  nlohmann::json json;
  std::string buffer;

  static Gltf fromText(const std::string& text) {
    Gltf g;
    g.json = nlohmann::json::parse(text);
    if (g.json.contains("buffers")) {
      const std::string uri = g.json["buffers"][0]["uri"];
      g.buffer = decodeBase64(uri.substr(uri.find(',') + 1));
    }
    return g;
  }
  static Gltf fromGlb(const std::string& bytes) {
    Gltf g;
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    g.json = nlohmann::json::parse(bytes.substr(20, jsonLength));
    if (bytes.size() > 20 + jsonLength) {
      std::uint32_t binLength = 0;
      std::memcpy(&binLength, bytes.data() + 20 + jsonLength, 4);
      g.buffer = bytes.substr(28 + jsonLength, binLength);
    }
    return g;
  }
  static std::string decodeBase64(const std::string& text) {
    std::string out;
    std::uint32_t value = 0;
    int bits = 0;
    for (const char c : text) {
      const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      const char* at = std::strchr(digits, c);
      if (c == '=' || !at) break;
      value = value << 6 | static_cast<std::uint32_t>(at - digits);
      bits += 6;
      if (bits >= 8) {
        bits -= 8;
        out.push_back(static_cast<char>((value >> bits) & 0xff));
      }
    }
    return out;
  }

  /// The node's own matrix: T·R·S from its fields (a node matrix would fail the test).
  Matrix4 nodeMatrix(std::size_t n) const {
    const auto& node = json["nodes"][n];
    EXPECT_FALSE(node.contains("matrix")) << "node " << n;
    Matrix4 t(1.0), r(1.0), s(1.0);
    if (node.contains("translation"))
      t[3] = glm::dvec4(node["translation"][0], node["translation"][1], node["translation"][2], 1.0);
    if (node.contains("rotation")) {
      const auto& q = node["rotation"];
      r = Matrix4(
          glm::mat3_cast(glm::dquat(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>())));
    }
    if (node.contains("scale")) {
      s[0][0] = node["scale"][0];
      s[1][1] = node["scale"][1];
      s[2][2] = node["scale"][2];
    }
    return t * r * s;
  }
  /// Each node's parent (-1 for none); fails the test if a node has two.
  std::vector<long> parents() const {
    std::vector<long> parent(json["nodes"].size(), -1);
    for (std::size_t n = 0; n < json["nodes"].size(); ++n)
      for (const auto& c : json["nodes"][n].value("children", nlohmann::json::array())) {
        EXPECT_EQ(parent[c.get<std::size_t>()], -1) << "node " << c << " has two parents";
        parent[c.get<std::size_t>()] = static_cast<long>(n);
      }
    return parent;
  }
  Matrix4 world(std::size_t n) const {
    const std::vector<long> parent = parents();
    Matrix4 m = nodeMatrix(n);
    for (long p = parent[n]; p >= 0; p = parent[static_cast<std::size_t>(p)])
      m = nodeMatrix(static_cast<std::size_t>(p)) * m;
    return m;
  }
  template <class T>
  std::vector<T> read(std::size_t accessor) const {
    const auto& a = json["accessors"][accessor];
    const auto& view = json["bufferViews"][a["bufferView"].get<std::size_t>()];
    const std::size_t components = a["type"] == "VEC4" ? 4 : a["type"] == "VEC3" ? 3 : 1;
    std::vector<T> out(a["count"].get<std::size_t>() * components);
    std::memcpy(out.data(),
                buffer.data() + view.value("byteOffset", std::size_t{0}) + a.value("byteOffset", std::size_t{0}),
                out.size() * sizeof(T));
    return out;
  }
  std::vector<Point3> positions(std::size_t accessor) const {
    const std::vector<float> f = read<float>(accessor);
    std::vector<Point3> out;
    for (std::size_t i = 0; i + 2 < f.size(); i += 3) out.emplace_back(f[i], f[i + 1], f[i + 2]);
    return out;
  }
  std::vector<std::uint32_t> indices(std::size_t accessor) const {
    const auto& a = json["accessors"][accessor];
    std::vector<std::uint32_t> out;
    if (a["componentType"] == 5123)
      for (const std::uint16_t i : read<std::uint16_t>(accessor)) out.push_back(i);
    else
      out = read<std::uint32_t>(accessor);
    return out;
  }

  /// Every mesh primitive instance in world coordinates (its first vertices are the element's points).
  std::vector<Drawn> drawn() const {
    std::vector<Drawn> out;
    for (std::size_t n = 0; n < json["nodes"].size(); ++n) {
      const auto& node = json["nodes"][n];
      if (!node.contains("mesh")) continue;
      const Matrix4 w = world(n);
      for (const auto& p : json["meshes"][node["mesh"].get<std::size_t>()]["primitives"]) {
        Drawn d{p["extras"]["structure"], p["extras"]["element"], p["mode"], false, {}};
        for (const Point3& v : positions(p["attributes"]["POSITION"]))
          d.points.push_back(Point3(w * glm::dvec4(v, 1.0)));
        out.push_back(std::move(d));
      }
    }
    return out;
  }
};

/// Whether every drawn instance of the reference has one of `exported` with the same element and
/// mode whose first vertices are its points (within `tolerance`), one to one; the message says what is missing.
inline ::testing::AssertionResult sameDrawing(std::vector<Drawn> reference, std::vector<Drawn> exported,
                                              std::size_t extraEdges = 0, double tolerance = 1e-5) {
  // The exporter's edges of a fill area are a second primitive of the same element: compare
  // each reference instance with one exported primitive of its mode.
  std::vector<bool> used(exported.size(), false);
  std::size_t matched = 0;
  for (const Drawn& r : reference) {
    bool found = false;
    for (std::size_t i = 0; i < exported.size() && !found; ++i) {
      const Drawn& e = exported[i];
      if (used[i] || e.structure != r.structure || e.element != r.element || e.mode != r.mode ||
          e.points.size() < r.points.size())
        continue;
      bool same = true;
      for (std::size_t k = 0; k < r.points.size() && same; ++k)
        same = glm::length(e.points[k] - r.points[k]) <= tolerance * std::max(1.0, glm::length(r.points[k]));
      if (same) used[i] = found = true;
    }
    if (!found)
      return ::testing::AssertionFailure()
             << "structure " << r.structure << " element " << r.element << " mode " << r.mode << " (first point "
             << r.points[0].x << " " << r.points[0].y << " " << r.points[0].z << ") is not in the export";
    ++matched;
  }
  if (exported.size() != matched + extraEdges)
    return ::testing::AssertionFailure() << exported.size() << " primitives exported, " << matched
                                         << " drawn by the traversal, " << extraEdges << " edge primitives expected";
  return ::testing::AssertionSuccess() << matched << " instances";
}

}  // namespace phigs::exporting::test
