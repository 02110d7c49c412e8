// X3D 3.3, XML encoding, of an unfolded scene (x3d.hpp): Transforms, DEF/USE'd Groups and
// geometry nodes, interpolators and ROUTEs.
#include <phigs/export/export_error.hpp>
#include <phigs/export/x3d.hpp>
#include <phigs/files/markup_text.hpp>
#include <phigs/files/output_file.hpp>
#include <phigs/number_text.hpp>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace phigs::exporting {

namespace {

std::string number(double v) { return significantText(v, 9); }

std::string vector3(const Vector3& v) { return number(v.x) + ' ' + number(v.y) + ' ' + number(v.z); }

/// A colour as it is (sRGB: X3D's colours are not linear light) as an SFColor.
std::string colourText(const Colour& c) { return number(c.red) + ' ' + number(c.green) + ' ' + number(c.blue); }

std::string idText(StructureId id) {
  const std::int64_t v = toInt(id);
  return v < 0 ? "m" + std::to_string(-v) : std::to_string(v);
}

/// A unit quaternion x, y, z, w as X3D's SFRotation: axis x y z and angle in radians.
std::string axisAngle(const std::array<double, 4>& q) {
  const double s = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  if (!(s > 1e-300)) return "0 0 1 0";
  const double angle = 2 * std::atan2(s, q[3]);
  return number(q[0] / s) + ' ' + number(q[1] / s) + ' ' + number(q[2] / s) + ' ' + number(angle);
}

/// Text that may stand inside an XML comment (no "--", no "-" at the end).
std::string commentText(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) text.replace(at, 2, "- -");
  if (!text.empty() && text.back() == '-') text += ' ';
  return text;
}

class Writer {
 public:
  explicit Writer(const Scene& scene)
      : scene_(scene),
        meshWritten_(scene.meshes.size()),
        partWritten_(scene.parts.size()),
        moving_(scene.nodes.size()) {
    for (const SceneAnimation& a : scene.animations)
      for (const NodeChannel& c : a.channels) moving_.at(c.node) = true;
  }

  std::string text() {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<X3D profile=\"Interchange\" version=\"3.3\" "
            "xmlns:xsd=\"http://www.w3.org/2001/XMLSchema-instance\" "
            "xsd:noNamespaceSchemaLocation=\"http://www.web3d.org/specifications/x3d-3.3.xsd\">\n"
            "<head>\n";
    // The Interchange profile has no Text node: the component is declared (before the metas,
    // as the schema orders head) only when there is text, so other files stay as they were.
    if (!scene_.texts.empty()) out_ << "<component name=\"Text\" level=\"1\"/>\n";
    out_ << "<meta name=\"generator\" content=\"phigs export\"/>\n</head>\n<Scene>\n";
    for (const std::size_t r : scene_.roots) tree(r);
    for (std::size_t a = 0; a < scene_.animations.size(); ++a) animation(a);
    out_ << "</Scene>\n</X3D>\n";
    return out_.str();
  }

 private:
  /// Two spaces a level, at most 40 levels (deep chains would make the file quadratic).
  void indent(int depth) { out_ << std::string(static_cast<std::size_t>(std::min(depth, 40)) * 2, ' '); }

  /// The Transforms below a root, depth first without recursion (a chain of 100,000 executions
  /// is 100,000 nested Transforms).
  void tree(std::size_t root) {
    struct Step {
      std::size_t node;
      int depth;
      bool close, split;
    };
    std::vector<Step> steps{{root, 1, false, false}};
    while (!steps.empty()) {
      const Step step = steps.back();
      steps.pop_back();
      if (step.close) {
        for (int k = step.split ? 1 : 0; k >= 0; --k) {
          indent(step.depth + k);
          out_ << "</Transform>\n";
        }
        continue;
      }
      const std::size_t n = step.node;
      const int depth = step.depth;
      const Node& node = scene_.nodes[n];
      indent(depth);
      out_ << "<!-- " << commentText(node.name) << " -->\n";
      indent(depth);
      // The unfolding gives every node a T·R·S matrix; a scene made otherwise may hold a shear,
      // split here as the unfolding would (a projection cannot be on a Transform at all).
      if (!isAffine(node.matrix))
        throw ExportError("node " + std::to_string(n) + " (" + node.name +
                          ") has a projective matrix: X3D Transforms cannot hold one (the unfolding bakes them)");
      const auto [outer, inner] = splitAffine(node.matrix);
      const bool split = inner != Matrix4(1.0) && !isTrs(node.matrix);
      transform(split ? outer : node.matrix, moving_[n] ? x3dNodeName(scene_, n) : std::string());
      if (split) {
        out_ << ">\n";
        indent(depth + 1);
        out_ << "<!-- not translation · rotation · scale: split in two, the rotation of the split -->\n";
        indent(depth + 1);
        transform(inner, {});
      }
      const int inside = depth + 1 + (split ? 1 : 0);
      if (!node.mesh && node.texts.empty() && node.children.empty()) {
        out_ << "/>\n";
        if (split) {
          indent(depth);
          out_ << "</Transform>\n";
        }
        continue;
      }
      out_ << ">\n";
      if (node.mesh) mesh(*node.mesh, inside);
      for (const std::size_t t : node.texts) text(scene_.texts.at(t), inside);
      steps.push_back({n, depth, true, split});
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) steps.push_back({*c, inside, false, false});
    }
  }

  /// Whether `m` is translation · rotation · scale: its TRS fields give it back.
  static bool isTrs(const Matrix4& m) {
    const TrsFields f = trsFields(m);
    const Matrix4 trs =
        translate3(f.translation) *
        Matrix4(glm::mat3_cast(glm::dquat(f.rotation[3], f.rotation[0], f.rotation[1], f.rotation[2]))) *
        scale3(f.scale);
    double largest = 0, error = 0;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        largest = std::max(largest, std::abs(entry(m, r, c)));
        error = std::max(error, std::abs(entry(trs, r, c) - entry(m, r, c)));
      }
    return error <= 1e-9 * std::max(1.0, largest);
  }

  /// `<Transform` with the fields of the T·R·S matrix `m` (not closed); a field is left out
  /// when its text is the default (a rotation's scale is 1 ± 1e-16).
  void transform(const Matrix4& m, const std::string& def) {
    out_ << "<Transform";
    if (!def.empty()) out_ << " DEF=\"" << def << '"';
    if (m == Matrix4(1.0)) return;
    const TrsFields f = trsFields(m);
    if (const std::string t = vector3(f.translation); t != "0 0 0") out_ << " translation=\"" << t << '"';
    if (const std::string r = axisAngle(f.rotation); !r.ends_with(" 0")) out_ << " rotation=\"" << r << '"';
    if (const std::string s = vector3(f.scale); s != "1 1 1") out_ << " scale=\"" << s << '"';
  }

  void mesh(std::size_t m, int depth) {
    indent(depth);
    if (meshWritten_[m]) {
      out_ << "<Group USE=\"" << x3dMeshName(scene_, m) << "\"/>\n";
      return;
    }
    meshWritten_[m] = true;
    out_ << "<Group DEF=\"" << x3dMeshName(scene_, m) << "\">\n";
    const Mesh& mesh = scene_.meshes[m];
    const Geometry& geometry = scene_.geometries.at(mesh.geometry);
    for (std::size_t k = 0; k < geometry.parts.size(); ++k) {
      const Material& material = scene_.materials.at(mesh.materials.at(k));
      const std::string colour = colourText(material.colour);
      indent(depth + 1);
      out_ << "<Shape>\n";
      indent(depth + 2);
      out_ << "<Appearance><Material " << (material.area ? "diffuseColor" : "emissiveColor") << "=\"" << colour
           << "\"/></Appearance>\n";
      part(geometry.parts[k], depth + 2);
      indent(depth + 1);
      out_ << "</Shape>\n";
    }
    indent(depth);
    out_ << "</Group>\n";
  }

  void part(std::size_t p, int depth) {
    const Part& part = scene_.parts[p];
    const char* type = part.mode == PartMode::Points  ? "PointSet"
                       : part.mode == PartMode::Lines ? "IndexedLineSet"
                                                      : "IndexedFaceSet";
    indent(depth);
    if (partWritten_[p]) {
      out_ << '<' << type << " USE=\"" << x3dPartName(scene_, p) << "\"/>\n";
      return;
    }
    partWritten_[p] = true;
    out_ << '<' << type << " DEF=\"" << x3dPartName(scene_, p) << '"';
    const std::size_t group = part.mode == PartMode::Lines ? 2 : 3;
    if (part.mode != PartMode::Points) {
      out_ << " coordIndex=\"";
      for (std::size_t i = 0; i < part.indices.size(); ++i)
        out_ << (i ? " " : "") << part.indices[i] << ((i + 1) % group == 0 ? " -1" : "");
      out_ << '"';
    }
    if (part.mode == PartMode::Triangles) out_ << " solid=\"false\"";  // PHIGS fills both sides
    out_ << ">\n";
    indent(depth + 1);
    out_ << "<Coordinate point=\"";
    for (std::size_t i = 0; i < part.positions.size(); ++i) out_ << (i ? ", " : "") << vector3(part.positions[i]);
    out_ << "\"/>\n";
    indent(depth);
    out_ << "</" << type << ">\n";
  }

  /// A Transform that puts X3D's text frame (baseline along x, up along y, from the origin) on
  /// the text's: x the text's base vector in its plane (times the expansion factor), y its up
  /// vector, at the text position; the Text with its FontStyle inside.
  void text(const TextPrimitive& t, int depth) {
    indent(depth);
    out_ << "<!-- " << (t.annotation ? "annotation text" : "text") << " S" << idText(t.structure) << "/" << t.element
         << " -->\n";
    const std::optional<Matrix4> frame = x3dTextFrame(t);
    if (!frame) {
      indent(depth);
      out_ << "<!-- not drawn: its text plane is degenerate -->\n";
      return;
    }
    indent(depth);
    transform(*frame, {});
    out_ << ">\n";
    const std::string colour = colourText(t.colour);
    indent(depth + 1);
    out_ << "<Shape>\n";
    indent(depth + 2);
    out_ << "<Appearance><Material emissiveColor=\"" << colour << "\"/></Appearance>\n";
    indent(depth + 2);
    out_ << "<Text string='" << x3dStringValue(t.text) << "'>";
    const auto [major, minor] = x3dJustify(t);
    out_ << "<FontStyle size=\"" << number(std::abs(t.height)) << "\" justify='\"" << major << "\" \"" << minor
         << "\"'";
    if (t.path == TextPath::Left) out_ << " leftToRight=\"false\"";
    if (t.path == TextPath::Up || t.path == TextPath::Down) out_ << " horizontal=\"false\"";
    if (t.path == TextPath::Up) out_ << " topToBottom=\"false\"";
    out_ << "/></Text>\n";
    indent(depth + 1);
    out_ << "</Shape>\n";
    indent(depth);
    out_ << "</Transform>\n";
  }

  void animation(std::size_t a) {
    const SceneAnimation& animation = scene_.animations[a];
    if (animation.times.size() < 2 || !(animation.times.back() > animation.times.front())) {
      out_ << "<!-- " << commentText(animation.name) << ": one sample only, not written -->\n";
      return;
    }
    const double start = animation.times.front(), duration = animation.times.back() - start;
    const std::string clock = "A" + std::to_string(a) + "_clock";
    out_ << "<!-- " << commentText(animation.name) << ": " << animation.times.size() << " samples over "
         << number(duration) << " s, linear between them -->\n";
    out_ << "<TimeSensor DEF=\"" << clock << "\" cycleInterval=\"" << number(duration) << "\" loop=\""
         << (animation.loop ? "true" : "false") << "\"/>\n";
    std::string keys;
    for (std::size_t k = 0; k < animation.times.size(); ++k)
      keys += (k ? " " : "") + number((animation.times[k] - start) / duration);
    for (const NodeChannel& c : animation.channels) {
      const std::string target = x3dNodeName(scene_, c.node);
      const auto interpolator = [&](const char* type, const char* field, const std::vector<std::string>& values) {
        if (values.empty()) return;
        const std::string name = "A" + std::to_string(a) + "_" + target + "_" + field;
        out_ << '<' << type << " DEF=\"" << name << "\" key=\"" << keys << "\" keyValue=\"";
        for (std::size_t k = 0; k < values.size(); ++k) out_ << (k ? ", " : "") << values[k];
        out_ << "\"/>\n";
        out_ << "<ROUTE fromNode=\"" << clock << "\" fromField=\"fraction_changed\" toNode=\"" << name
             << "\" toField=\"set_fraction\"/>\n";
        out_ << "<ROUTE fromNode=\"" << name << "\" fromField=\"value_changed\" toNode=\"" << target
             << "\" toField=\"set_" << field << "\"/>\n";
      };
      std::vector<std::string> values;
      for (const Vector3& v : c.translations) values.push_back(vector3(v));
      interpolator("PositionInterpolator", "translation", values);
      values.clear();
      for (const auto& q : c.rotations) values.push_back(axisAngle(q));
      interpolator("OrientationInterpolator", "rotation", values);
      values.clear();
      for (const Vector3& v : c.scales) values.push_back(vector3(v));
      interpolator("PositionInterpolator", "scale", values);
    }
  }

  const Scene& scene_;
  std::ostringstream out_;
  std::vector<bool> meshWritten_, partWritten_, moving_;  ///< moving_: a channel moves the node
};

}  // namespace

std::optional<Matrix4> x3dTextFrame(const TextPrimitive& t) {
  // As the VTK workstation lays text out: e1 along the first direction vector, e2 the part of the
  // second orthogonal to it, the up vector within their plane and the base vector at its right.
  const double l1 = glm::length(t.directions[0]);
  if (!(l1 > 1e-300) || !std::isfinite(l1)) return std::nullopt;
  const Vector3 e1 = t.directions[0] / l1;
  const Vector3 e2raw = t.directions[1] - glm::dot(t.directions[1], e1) * e1;
  if (!(glm::length(e2raw) > 1e-300)) return std::nullopt;
  const Vector3 e2 = glm::normalize(e2raw);
  const Vector2 up = glm::length(t.up) > 1e-300 ? glm::normalize(t.up) : Vector2(0, 1);
  const Vector2 base(up.y, -up.x);
  const double expansion = std::abs(t.expansion) > 1e-300 ? std::abs(t.expansion) : 1.0;
  Matrix4 m(1.0);
  m[0] = glm::dvec4(expansion * (base.x * e1 + base.y * e2), 0.0);
  m[1] = glm::dvec4(up.x * e1 + up.y * e2, 0.0);
  m[2] = glm::dvec4(glm::cross(e1, e2), 0.0);
  m[3] = glm::dvec4(t.position, 1.0);
  return m;
}

std::pair<std::string, std::string> x3dJustify(const TextPrimitive& t) {
  HorizontalAlignment h = t.alignment.horizontal;
  VerticalAlignment v = t.alignment.vertical;
  if (h == HorizontalAlignment::Normal)  // ISO's NORMAL per path
    h = t.path == TextPath::Right  ? HorizontalAlignment::Left
        : t.path == TextPath::Left ? HorizontalAlignment::Right
                                   : HorizontalAlignment::Centre;
  if (v == VerticalAlignment::Normal) v = t.path == TextPath::Down ? VerticalAlignment::Top : VerticalAlignment::Base;
  const char* across = h == HorizontalAlignment::Left ? "BEGIN" : h == HorizontalAlignment::Centre ? "MIDDLE" : "END";
  if (t.path == TextPath::Right || t.path == TextPath::Left) {
    // Major along the line (leftToRight false for LEFT: BEGIN is then the right end), minor
    // across the lines: FIRST is the first line's baseline.
    const char* major = t.path == TextPath::Left ? (h == HorizontalAlignment::Right    ? "BEGIN"
                                                    : h == HorizontalAlignment::Centre ? "MIDDLE"
                                                                                       : "END")
                                                 : across;
    const char* minor = v == VerticalAlignment::Base     ? "FIRST"
                        : v == VerticalAlignment::Half   ? "MIDDLE"
                        : v == VerticalAlignment::Bottom ? "END"
                                                         : "BEGIN";  // TOP, CAP
    return {major, minor};
  }
  // UP and DOWN: vertical text, major along the column from its first character.
  const bool top = v == VerticalAlignment::Top || v == VerticalAlignment::Cap;
  const bool half = v == VerticalAlignment::Half;
  const char* major = half ? "MIDDLE" : (top == (t.path == TextPath::Down)) ? "BEGIN" : "END";
  return {major, across};
}

std::string x3dStringValue(const std::string& text) {
  // MFString: one string in double quotes, '"' and '\\' escaped with a backslash; its content
  // then as XML text (the attribute is in single quotes, the outer quotes stay readable).
  std::string value;
  for (const char c : text) {
    if (c == '"' || c == '\\') value += '\\';
    value += c;
  }
  return '"' + files::xmlText(value) + '"';
}

std::string x3dMeshName(const Scene& scene, std::size_t mesh) {
  const Geometry& geometry = scene.geometries.at(scene.meshes.at(mesh).geometry);
  const StructureId s = geometry.parts.empty() ? StructureId{} : scene.parts.at(geometry.parts[0]).structure;
  return "M" + std::to_string(mesh) + "_S" + idText(s);
}

std::string x3dPartName(const Scene& scene, std::size_t part) {
  const Part& p = scene.parts.at(part);
  return "P" + std::to_string(part) + "_S" + idText(p.structure) + "_E" + std::to_string(p.element);
}

std::string x3dNodeName(const Scene& scene, std::size_t node) {
  return "N" + std::to_string(node) + "_S" + idText(scene.nodes.at(node).structure);
}

std::string x3dText(const Scene& scene) { return Writer(scene).text(); }

std::string writeX3d(const Scene& scene, const std::string& path) { return files::writeFile(path, x3dText(scene)); }

}  // namespace phigs::exporting
