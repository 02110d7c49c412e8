// X3D: the written XML read back (a small reader for the exporter's own output) — Transforms
// whose products are the traversal's composite, DEF/USE for what is drawn more than once,
// interpolators whose keys are the scene's channels, ROUTEs into DEF'd nodes.
#include "export_test_support.hpp"

#include <phigs/export/export_error.hpp>
#include <phigs/export/scene_animation.hpp>
#include <phigs/export/x3d.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <optional>
#include <regex>

using namespace phigs;
using namespace phigs::exporting;
using namespace phigs::exporting::test;

namespace {

/// An XML document as the exporter writes it: elements with attributes, comments; no text
/// content, no CDATA. Malformed input fails the test.
struct Xml {
  struct Element {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::vector<std::size_t> children;
    std::string attribute(const std::string& key) const {
      const auto it = attributes.find(key);
      return it == attributes.end() ? std::string() : it->second;
    }
  };
  std::vector<Element> elements;  ///< [0]: the document, its one child the root element
  std::vector<std::string> comments;
  std::map<std::string, std::size_t> defs;  ///< DEF name -> element
  std::map<std::string, std::size_t> uses;  ///< DEF name -> how many USEs
  std::vector<std::string> problems;        ///< duplicate DEFs, USEs before their DEF, bad nesting

  static std::string decode(std::string v) {
    for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
             {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}})
      for (std::size_t at = v.find(entity); at != std::string::npos; at = v.find(entity, at + 1))
        v.replace(at, entity.size(), c);
    return v;
  }

  explicit Xml(const std::string& text) {
    elements.push_back({"#document", {}, {}});
    std::vector<std::size_t> open{0};
    std::size_t at = 0;
    const auto fail = [&](const std::string& what) { problems.push_back(what + " at offset " + std::to_string(at)); };
    while ((at = text.find('<', at)) != std::string::npos) {
      if (text.compare(at, 2, "<?") == 0) {
        at = text.find("?>", at) + 2;
      } else if (text.compare(at, 4, "<!--") == 0) {
        const std::size_t end = text.find("-->", at);
        comments.push_back(text.substr(at + 4, end - at - 4));
        at = end + 3;
      } else if (text.compare(at, 2, "</") == 0) {
        const std::size_t end = text.find('>', at);
        if (open.size() < 2 || elements[open.back()].name != text.substr(at + 2, end - at - 2))
          fail("unmatched end tag");
        if (open.size() > 1) open.pop_back();
        at = end + 1;
      } else {
        std::size_t i = at + 1;
        Element e;
        while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '>' &&
               text[i] != '/')
          e.name += text[i++];
        bool empty = false;
        for (;;) {
          while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
          if (i >= text.size()) {
            fail("unterminated tag");
            return;
          }
          if (text[i] == '>') {
            ++i;
            break;
          }
          if (text.compare(i, 2, "/>") == 0) {
            i += 2;
            empty = true;
            break;
          }
          const std::size_t eq = text.find('=', i);
          const std::string key = text.substr(i, eq - i);
          const char quote = text[eq + 1];
          const std::size_t close = text.find(quote, eq + 2);
          if (e.attributes.contains(key)) fail("attribute " + key + " twice");
          e.attributes[key] = decode(text.substr(eq + 2, close - eq - 2));
          i = close + 1;
        }
        const std::size_t index = elements.size();
        if (const std::string def = e.attribute("DEF"); !def.empty()) {
          if (defs.contains(def)) fail("DEF " + def + " twice");
          defs[def] = index;
        }
        if (const std::string use = e.attribute("USE"); !use.empty()) {
          if (!defs.contains(use)) fail("USE " + use + " before its DEF");
          ++uses[use];
        }
        elements.push_back(std::move(e));
        elements[open.back()].children.push_back(index);
        if (!empty) open.push_back(index);
        at = i;
      }
    }
    if (open.size() != 1) fail("unclosed elements");
  }

  /// The element itself, or the DEF'd one a USE names.
  const Element& resolved(std::size_t e) const {
    const std::string use = elements[e].attribute("USE");
    return use.empty() ? elements[e] : elements[defs.at(use)];
  }
  std::vector<std::size_t> childrenNamed(const Element& e, const std::string& name) const {
    std::vector<std::size_t> out;
    for (const std::size_t c : e.children)
      if (elements[c].name == name) out.push_back(c);
    return out;
  }
  const Element& scene() const {
    const Element& x3d = elements[elements[0].children.at(0)];
    return elements[childrenNamed(x3d, "Scene").at(0)];
  }
};

std::vector<double> numbers(std::string text) {
  for (char& c : text)
    if (c == ',') c = ' ';
  std::istringstream in(text);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

Matrix4 rotationMatrix(const std::vector<double>& r) {
  return glm::rotate(Matrix4(1.0), r.at(3), Vector3(r.at(0), r.at(1), r.at(2)));
}

/// T·R·S of a Transform's fields (center and scaleOrientation would fail the test).
Matrix4 transformMatrix(const Xml::Element& t) {
  EXPECT_EQ(t.attribute("center"), "");
  EXPECT_EQ(t.attribute("scaleOrientation"), "");
  EXPECT_NE(t.attribute("translation"), "0 0 0");  // a default field is left out
  EXPECT_NE(t.attribute("scale"), "1 1 1");
  EXPECT_FALSE(t.attribute("rotation").ends_with(" 0"));
  Matrix4 m(1.0);
  if (const std::string v = t.attribute("translation"); !v.empty()) {
    const auto x = numbers(v);
    m = translate3(Vector3(x.at(0), x.at(1), x.at(2)));
  }
  if (const std::string v = t.attribute("rotation"); !v.empty()) m = m * rotationMatrix(numbers(v));
  if (const std::string v = t.attribute("scale"); !v.empty()) {
    const auto x = numbers(v);
    m = m * scale3(Vector3(x.at(0), x.at(1), x.at(2)));
  }
  return m;
}

/// Structure and element from a geometry node's DEF name ("P7_S12_E5", "Sm4" for -4).
std::pair<int, int> structureAndElement(const std::string& def) {
  std::smatch m;
  EXPECT_TRUE(std::regex_match(def, m, std::regex("P[0-9]+_S(m?)([0-9]+)_E([0-9]+)"))) << def;
  if (m.empty()) return {0, 0};
  return {(m[1] == "m" ? -1 : 1) * std::stoi(m[2]), std::stoi(m[3])};
}

/// Every Shape drawn, in world coordinates (through the product of the Transforms above it).
void collect(const Xml& x, const Xml::Element& e, const Matrix4& above, std::vector<Drawn>& out) {
  for (const std::size_t c : e.children) {
    const Xml::Element& child = x.resolved(c);
    if (child.name == "Transform") {
      collect(x, child, above * transformMatrix(child), out);
    } else if (child.name == "Group") {
      collect(x, child, above, out);
    } else if (child.name == "Shape") {
      for (const std::size_t g : child.children) {
        const std::string name = x.elements[g].name;
        if (name == "Appearance") continue;
        const Xml::Element& geometry = x.resolved(g);
        const auto [structure, element] = structureAndElement(geometry.attribute("DEF"));
        Drawn d{structure,
                element,
                name == "PointSet"         ? 0
                : name == "IndexedLineSet" ? 1
                : name == "IndexedFaceSet" ? 4
                                           : -1,
                false,
                {}};
        EXPECT_NE(d.mode, -1) << name;
        const auto coordinates = x.childrenNamed(geometry, "Coordinate");
        EXPECT_EQ(coordinates.size(), 1u);
        const auto p = numbers(x.elements[coordinates.at(0)].attribute("point"));
        for (std::size_t i = 0; i + 2 < p.size(); i += 3)
          d.points.push_back(Point3(above * glm::dvec4(p[i], p[i + 1], p[i + 2], 1.0)));
        // Indices in range, one segment or triangle each.
        const auto index = numbers(geometry.attribute("coordIndex"));
        const std::size_t width = d.mode == 1 ? 3 : 4;
        if (d.mode != 0) {
          EXPECT_EQ(index.size() % width, 0u);
        }
        for (std::size_t i = 0; i < index.size(); ++i)
          EXPECT_TRUE((i + 1) % width == 0 ? index[i] == -1
                                           : index[i] >= 0 && index[i] < static_cast<double>(d.points.size()));
        out.push_back(std::move(d));
      }
    }
  }
}

std::vector<Drawn> drawnOf(const Xml& x) {
  std::vector<Drawn> out;
  collect(x, x.scene(), Matrix4(1.0), out);
  return out;
}

Xml readBack(const Scene& scene) {
  Xml x(x3dText(scene));
  EXPECT_TRUE(x.problems.empty()) << x.problems.front();
  return x;
}

const char* const twoColours =
    "OPEN STRUCTURE (2)\nPOLYLINE 3 ((0, 0, 0), (1, 0, 0), (1, 1, 0))\nCLOSE STRUCTURE\n"
    "OPEN STRUCTURE (1)\nSET POLYLINE COLOUR INDEX (2)\n"
    "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (1, 0, 0), REPLACE)\nEXECUTE STRUCTURE (2)\n"
    "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (2, 0, 0), REPLACE)\nEXECUTE STRUCTURE (2)\n"
    "SET POLYLINE COLOUR INDEX (3)\n"
    "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (3, 0, 0), REPLACE)\nEXECUTE STRUCTURE (2)\n"
    "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n";

/// The structures whose elements the traversal draws more than once (executed more than once).
std::set<int> drawnMoreThanOnce(const ReferenceObserver& ref) {
  std::map<std::pair<int, int>, int> count;
  for (const Drawn& d : ref.drawn) ++count[{d.structure, d.element}];
  std::set<int> out;
  for (const auto& [key, n] : count)
    if (n > 1) out.insert(key.first);
  return out;
}

/// The structures of the DEF'd nodes that are USE'd at least once.
std::set<int> structuresUsed(const Xml& x) {
  std::set<int> out;
  for (const auto& [name, n] : x.uses) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(name, m, std::regex("_S(m?)([0-9]+)"))) << name;
    if (!m.empty()) out.insert((m[1] == "m" ? -1 : 1) * std::stoi(m[2]));
  }
  return out;
}

}  // namespace

TEST(ExportX3d, TransformsGiveTheTraversalsCompositeForEveryPrimitive) {
  for (const char* program :
       {"structures/example_19_1_numeric.phs", "structures/robot_arm.phs", "structures/human_body.phs",
        "structures/car.phs", "structures/luxo.phs", "structures/tour.phs", "structures/kb_spline.phs",
        "structures/bouncing_ball.phs", "structures/euler_vs_slerp.phs", "structures/interiors.phs",
        "structures/cell_arrays.phs", "tests/export/unfolding_cases.phs"}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    const ReferenceObserver ref = reference(s->phigs, s->ws());
    const Xml x = readBack(unfoldPostedNetworks(s->phigs, s->ws()));
    EXPECT_TRUE(sameDrawing(ref.drawn, drawnOf(x), ref.edges));  // edges: a second Shape
  }
}

TEST(ExportX3d, WhatTheTraversalDrawsMoreThanOnceIsDefinedOnceAndUsed) {
  // The claim: the structures whose DEF'd nodes are USE'd are exactly the structures the
  // traversal draws more than once; every part's coordinates are written once.
  for (const char* program :
       {"structures/robot_arm.phs", "structures/human_body.phs", "structures/car.phs",
        "structures/example_19_1_numeric.phs", "structures/interiors.phs", "tests/export/unfolding_cases.phs"}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
    const Xml x = readBack(scene);
    const ReferenceObserver ref = reference(s->phigs, s->ws());
    EXPECT_EQ(structuresUsed(x), drawnMoreThanOnce(ref));
    std::size_t coordinates = 0;
    for (const Xml::Element& e : x.elements) coordinates += e.name == "Coordinate";
    EXPECT_EQ(coordinates, scene.parts.size());
  }
  {  // The exception: executions under different projective bakes have different coordinates.
    const Session s(
        "OPEN STRUCTURE (2)\nPOLYLINE 3 ((0, 0, 0), (1, 0, 1))\nCLOSE STRUCTURE\n"
        "OPEN STRUCTURE (1)\n"
        "SET LOCAL TRANSFORMATION 3 ([1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 -0.5 1], REPLACE)\n"
        "EXECUTE STRUCTURE (2)\n"
        "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (4, 0, 0), REPLACE)\n"
        "EXECUTE STRUCTURE (2)\n"
        "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
    const Xml x = readBack(unfoldPostedNetworks(s.phigs, s.ws()));
    EXPECT_EQ(drawnMoreThanOnce(reference(s.phigs, s.ws())), (std::set<int>{2}));
    EXPECT_TRUE(structuresUsed(x).empty());
  }
  {  // The human body: one finger structure drawn 10 times, one Group DEF'd and USE'd 9 times.
    const auto s = Session::ofFile("structures/human_body.phs");
    const Xml x = readBack(unfoldPostedNetworks(s->phigs, s->ws()));
    const ReferenceObserver ref = reference(s->phigs, s->ws());
    std::size_t fingers = 0;  // the traversal's instances of the finger's (structure 14) first primitive
    int first = 0;
    for (const Drawn& d : ref.drawn)
      if (d.structure == 14 && (first == 0 || d.element == first)) {
        first = d.element;
        ++fingers;
      }
    EXPECT_EQ(fingers, 10u);
    std::map<std::string, std::size_t> groupUses;  // of structure 14's Groups
    for (const auto& [name, n] : x.uses)
      if (name[0] == 'M' && name.ends_with("_S14")) groupUses[name] = n;
    ASSERT_EQ(groupUses.size(), 1u);
    EXPECT_EQ(groupUses.begin()->second, 9u);
  }
  // Another inherited colour: another Group with its own Appearance around the same geometry.
  const Session s(twoColours);
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  const Xml x = readBack(scene);
  std::size_t groupDefs = 0, groupUses = 0, lineSetUses = 0;
  for (const Xml::Element& e : x.elements) {
    groupDefs += e.name == "Group" && !e.attribute("DEF").empty();
    groupUses += e.name == "Group" && !e.attribute("USE").empty();
    lineSetUses += e.name == "IndexedLineSet" && !e.attribute("USE").empty();
  }
  EXPECT_EQ(groupDefs, 2u);    // colour 2 and colour 3
  EXPECT_EQ(groupUses, 1u);    // the second execution in colour 2
  EXPECT_EQ(lineSetUses, 1u);  // colour 3 draws the same IndexedLineSet
  EXPECT_EQ(x.uses.size(), 2u);
  EXPECT_EQ(x.uses.at(x3dMeshName(scene, 0)), 1u);
  EXPECT_EQ(x.uses.at(x3dPartName(scene, 0)), 1u);
  EXPECT_EQ(structuresUsed(x), (std::set<int>{2}));
  // The colours as the workstation shows them (sRGB, not glTF's linear light): red lines.
  EXPECT_NE(x3dText(scene).find("<Material emissiveColor=\"1 0 0\"/>"), std::string::npos);
}

TEST(ExportX3d, AreasAreDiffuseAndTwoSidedLinesAndPointsEmissive) {
  const Session s(
      "OPEN WORKSTATION (1)\nSET COLOUR REPRESENTATION (1, 2, (0.5, 1, 0))\n"
      "OPEN STRUCTURE (1)\nSET INTERIOR STYLE (SOLID)\nSET INTERIOR COLOUR INDEX (2)\n"
      "FILL AREA 3 ((0, 0, 0), (1, 0, 0), (1, 1, 0))\nSET POLYMARKER COLOUR INDEX (3)\n"
      "POLYMARKER 3 ((0, 0, 0), (1, 1, 1))\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Xml x = readBack(unfoldPostedNetworks(s.phigs, s.ws()));
  std::size_t faces = 0, points = 0;
  for (std::size_t i = 0; i < x.elements.size(); ++i) {
    const Xml::Element& shape = x.elements[i];
    if (shape.name != "Shape") continue;
    const Xml::Element& appearance = x.elements[x.childrenNamed(shape, "Appearance").at(0)];
    const Xml::Element& material = x.elements[x.childrenNamed(appearance, "Material").at(0)];
    if (!x.childrenNamed(shape, "IndexedFaceSet").empty()) {
      ++faces;
      EXPECT_EQ(material.attribute("diffuseColor"), "0.5 1 0");
      EXPECT_EQ(x.elements[x.childrenNamed(shape, "IndexedFaceSet")[0]].attribute("solid"), "false");
    } else {
      ++points;
      EXPECT_FALSE(x.childrenNamed(shape, "PointSet").empty());
      EXPECT_EQ(material.attribute("emissiveColor"), "0 1 0");
    }
  }
  EXPECT_EQ(faces, 1u);
  EXPECT_EQ(points, 1u);
}

TEST(ExportX3d, InterpolatorKeysAreTheScenesChannelsAndRoutesReachDefinedNodes) {
  for (const auto& [program, duration, loops] :
       std::vector<std::tuple<std::string, double, bool>>{{"structures/robot_arm.phs", 4.0, true},
                                                          {"structures/bouncing_ball.phs", 2.0, false},
                                                          {"structures/luxo.phs", 2.0, true}}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    const auto unfold = [](const Phigs& p) { return unfoldPostedNetworks(p, *p.workstation(WorkstationId{1})); };
    Scene scene = unfold(s->phigs);
    addAnimation(scene, s->phigs, s->interpreter->animation(), {0.0, duration, 10.0}, unfold);
    ASSERT_EQ(scene.animations.size(), 1u);
    const SceneAnimation& a = scene.animations[0];
    const Xml x = readBack(scene);
    const Xml::Element& root = x.scene();
    const auto sensors = x.childrenNamed(root, "TimeSensor");
    ASSERT_EQ(sensors.size(), 1u);
    const Xml::Element& sensor = x.elements[sensors[0]];
    EXPECT_EQ(numbers(sensor.attribute("cycleInterval")).at(0), a.times.back());
    EXPECT_EQ(sensor.attribute("loop"), loops ? "true" : "false");
    // Every ROUTE joins DEF'd nodes: the sensor to each interpolator, each interpolator to a Transform.
    std::map<std::string, std::pair<std::string, std::string>> into;  // interpolator -> (Transform, field)
    std::set<std::string> clocked;
    for (const std::size_t r : x.childrenNamed(root, "ROUTE")) {
      const Xml::Element& route = x.elements[r];
      ASSERT_TRUE(x.defs.contains(route.attribute("fromNode"))) << route.attribute("fromNode");
      ASSERT_TRUE(x.defs.contains(route.attribute("toNode"))) << route.attribute("toNode");
      const Xml::Element& to = x.elements[x.defs.at(route.attribute("toNode"))];
      if (route.attribute("fromField") == "fraction_changed") {
        EXPECT_EQ(route.attribute("fromNode"), sensor.attribute("DEF"));
        EXPECT_EQ(route.attribute("toField"), "set_fraction");
        clocked.insert(route.attribute("toNode"));
      } else {
        EXPECT_EQ(route.attribute("fromField"), "value_changed");
        EXPECT_EQ(to.name, "Transform");
        into[route.attribute("fromNode")] = {route.attribute("toNode"), route.attribute("toField")};
      }
    }
    std::size_t interpolators = 0;
    for (const NodeChannel& c : a.channels) {
      const std::string target = x3dNodeName(scene, c.node);
      ASSERT_TRUE(x.defs.contains(target));
      for (const auto& [field, count] : std::vector<std::pair<std::string, std::size_t>>{
               {"translation", c.translations.size()}, {"rotation", c.rotations.size()}, {"scale", c.scales.size()}}) {
        const auto found = std::find_if(into.begin(), into.end(), [&](const auto& i) {
          return i.second == std::make_pair(target, "set_" + field);
        });
        if (count == 0) {
          EXPECT_EQ(found, into.end()) << target << " " << field;
          continue;
        }
        ASSERT_NE(found, into.end()) << target << " " << field;
        ++interpolators;
        EXPECT_TRUE(clocked.contains(found->first));
        const Xml::Element& interpolator = x.elements[x.defs.at(found->first)];
        EXPECT_EQ(interpolator.name, field == "rotation" ? "OrientationInterpolator" : "PositionInterpolator");
        const auto key = numbers(interpolator.attribute("key"));
        const auto value = numbers(interpolator.attribute("keyValue"));
        ASSERT_EQ(key.size(), a.times.size());
        ASSERT_EQ(value.size(), a.times.size() * (field == "rotation" ? 4 : 3));
        for (std::size_t k = 0; k < key.size(); ++k) {
          EXPECT_NEAR(key[k] * a.times.back(), a.times[k], 1e-7);
          if (field == "rotation") {
            const auto& q = c.rotations[k];
            const Matrix4 expected(glm::mat3_cast(glm::dquat(q[3], q[0], q[1], q[2])));
            const Matrix4 written = rotationMatrix(
                {value.begin() + static_cast<long>(4 * k), value.begin() + static_cast<long>(4 * k + 4)});
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) EXPECT_NEAR(entry(written, i, j), entry(expected, i, j), 1e-6) << k;
          } else {
            const Vector3 expected = field == "translation" ? c.translations[k] : c.scales[k];
            for (int i = 0; i < 3; ++i)
              EXPECT_NEAR(value[3 * k + static_cast<std::size_t>(i)], expected[i],
                          1e-6 * std::max(1.0, std::abs(expected[i])));
          }
        }
      }
    }
    EXPECT_GT(interpolators, 0u);
    std::size_t namedTransforms = 0;  // only the moving ones
    for (const auto& [name, at] : x.defs) namedTransforms += x.elements[at].name == "Transform";
    EXPECT_EQ(namedTransforms, a.channels.size());
    EXPECT_EQ(interpolators, into.size());
    EXPECT_EQ(clocked.size(), into.size());
  }
}

TEST(ExportX3d, DefNamesAreUniqueX3dNamesAndCommentsNameTheNodes) {
  const auto s = Session::ofFile("structures/robot_arm.phs");
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  const Xml x = readBack(scene);  // a DEF twice would be a problem
  EXPECT_FALSE(x.defs.empty());
  for (const auto& [name, at] : x.defs)
    EXPECT_TRUE(std::regex_match(name, std::regex("[A-Za-z][A-Za-z0-9_]*"))) << name;
  const std::set<std::string> comments(x.comments.begin(), x.comments.end());
  EXPECT_TRUE(comments.contains(" structure 1 [label 10] (posted) "));
  EXPECT_TRUE(comments.contains(" structure 5 from 4/8 · FINGER_R "));
  EXPECT_TRUE(comments.contains(" structure 1 [label 10] after element 2 · BASE "));
  // The shoulder turns by 40 degrees about z: axis and angle in radians, 9 significant digits.
  EXPECT_NE(x3dText(scene).find("rotation=\"0 0 1 0.698131701\""), std::string::npos);
  // Without an animation no Transform needs a name.
  for (const auto& [name, at] : x.defs) EXPECT_NE(x.elements[at].name, "Transform") << name;
  // A baked projection says so where it is.
  const auto u = Session::ofFile("tests/export/unfolding_cases.phs");
  const Xml cases = readBack(unfoldPostedNetworks(u->phigs, u->ws()));
  std::size_t baked = 0, split = 0;
  for (const std::string& c : cases.comments) {
    baked += c.find("(projective: baked)") != std::string::npos;
    split += c.find("(shear: rotation of the split)") != std::string::npos;
  }
  EXPECT_EQ(baked, 2u);  // the EXECUTE under the projection and the one below it
  EXPECT_EQ(split, 1u);
  EXPECT_EQ(x3dNodeName(scene, 0), "N0_S1");
  Scene negative;
  negative.nodes.push_back(Node{});
  negative.nodes[0].structure = StructureId{-4};
  EXPECT_EQ(x3dNodeName(negative, 0), "N0_Sm4");
}

TEST(ExportX3d, WritesTheFileAtomicallyAndNothingWhenItCannot) {
  const auto dir = std::filesystem::temp_directory_path() / ("phigs_export_x3d_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto s = Session::ofFile("structures/robot_arm.phs");
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  const std::string good = (dir / "arm.x3d").string();
  EXPECT_EQ(writeX3d(scene, good), "");
  EXPECT_EQ(readText(good), x3dText(scene));
  const std::string missing = (dir / "no" / "arm.x3d").string();
  const std::string error = writeX3d(scene, missing);
  EXPECT_EQ(error.rfind("cannot write '" + missing + "': ", 0), 0u) << error;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  std::filesystem::create_directories(dir / "box.x3d");  // a directory in the way
  EXPECT_NE(writeX3d(scene, (dir / "box.x3d").string()), "");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 2);
  std::filesystem::remove_all(dir);
}

TEST(ExportX3d, ASceneNodeThatIsNotTrsIsSplitAndAProjectionRefused) {
  // The unfolding never makes one; a scene built by hand may.
  Scene scene;
  scene.nodes.push_back(Node{});
  scene.nodes[0].name = "sheared";
  scene.nodes[0].matrix = fromRowMajor({1, 0.5, 0, 0.2, 0, 1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  scene.nodes[0].mesh = 0;
  scene.nodes[0].structure = StructureId{1};
  scene.roots = {0};
  scene.parts.push_back(Part{PartMode::Lines, {Point3(0, 0, 0), Point3(1, 2, 3)}, {0, 1}, StructureId{1}, 1});
  scene.geometries.push_back(Geometry{"g", {0}});
  scene.materials.push_back(Material{Colour{1, 0, 0}, false});
  scene.meshes.push_back(Mesh{"m", 0, {0}});
  const Xml x = readBack(scene);
  const std::vector<Drawn> drawn = drawnOf(x);
  ASSERT_EQ(drawn.size(), 1u);
  const Point3 expected = Point3(scene.nodes[0].matrix * glm::dvec4(1, 2, 3, 1));
  EXPECT_LT(glm::length(drawn[0].points.at(1) - expected), 1e-7);
  std::size_t transforms = 0;
  for (const Xml::Element& e : x.elements) transforms += e.name == "Transform";
  EXPECT_EQ(transforms, 2u);
  EXPECT_NE(std::find(x.comments.begin(), x.comments.end(),
                      " not translation · rotation · scale: split in two, the rotation of the split "),
            x.comments.end());
  scene.nodes[0].matrix = fromRowMajor({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -0.5, 1});
  try {
    x3dText(scene);
    FAIL() << "no error";
  } catch (const ExportError& e) {
    EXPECT_STREQ(e.what(),
                 "node 0 (sheared) has a projective matrix: X3D Transforms cannot hold one (the unfolding bakes them)");
  }
}

TEST(ExportX3d, AChainOf100000ExecutionsIsWrittenWithoutRecursion) {
  Phigs phigs;  // structures 1 -> 2 -> ... -> 100000, the last one drawing
  constexpr int depth = 100'000;
  for (int id = 1; id < depth; ++id) {
    phigs.openStructure(StructureId{id});
    phigs.executeStructure(StructureId{id + 1});
    phigs.closeStructure();
  }
  phigs.openStructure(StructureId{depth});
  phigs.polyline3({Point3(0, 0, 0), Point3(1, 1, 1)});
  phigs.closeStructure();
  const std::string text = x3dText(unfoldNetwork(phigs, StructureId{1}));
  std::size_t opened = 0, closed = 0;
  for (std::size_t at = text.find("<Transform"); at != std::string::npos; at = text.find("<Transform", at + 1))
    ++opened;
  for (std::size_t at = text.find("</Transform>"); at != std::string::npos; at = text.find("</Transform>", at + 1))
    ++closed;
  EXPECT_EQ(opened, static_cast<std::size_t>(depth));
  EXPECT_EQ(closed, opened);
  EXPECT_LT(text.size(), 400u * depth);  // linear: the indentation stops growing
  EXPECT_NE(text.find("<Coordinate point=\"0 0 0, 1 1 1\"/>"), std::string::npos);
}

namespace {

/// A Text read back: its world matrix (the Transforms above it) and its fields.
struct ReadText {
  Matrix4 world{1.0};
  std::string string, size, justify, leftToRight, emissive;
};

void collectTexts(const Xml& x, const Xml::Element& e, const Matrix4& above, std::vector<ReadText>& out) {
  for (const std::size_t c : e.children) {
    const Xml::Element& child = x.resolved(c);
    if (child.name == "Transform") collectTexts(x, child, above * transformMatrix(child), out);
    if (child.name == "Group") collectTexts(x, child, above, out);
    if (child.name != "Shape") continue;
    for (const std::size_t t : x.childrenNamed(child, "Text")) {
      ReadText r;
      r.world = above;
      r.string = x.elements[t].attribute("string");
      const auto styles = x.childrenNamed(x.elements[t], "FontStyle");
      EXPECT_EQ(styles.size(), 1u);
      if (!styles.empty()) {
        r.size = x.elements[styles[0]].attribute("size");
        r.justify = x.elements[styles[0]].attribute("justify");
        r.leftToRight = x.elements[styles[0]].attribute("leftToRight");
      }
      const Xml::Element& appearance = x.elements[x.childrenNamed(child, "Appearance").at(0)];
      r.emissive = x.elements[x.childrenNamed(appearance, "Material").at(0)].attribute("emissiveColor");
      out.push_back(std::move(r));
    }
  }
}

std::vector<ReadText> textsOf(const Xml& x) {
  std::vector<ReadText> out;
  collectTexts(x, x.scene(), Matrix4(1.0), out);
  return out;
}

bool near(const Vector3& a, const Vector3& b) { return glm::length(a - b) < 1e-7; }  // 9 digits written

/// Whether the file's head declares the Text component.
bool declaresText(const Xml& x) {
  const Xml::Element& root = x.elements[x.elements[0].children.at(0)];
  const Xml::Element& head = x.elements[x.childrenNamed(root, "head").at(0)];
  for (const std::size_t c : x.childrenNamed(head, "component"))
    if (x.elements[c].attribute("name") == "Text" && x.elements[c].attribute("level") == "1") return true;
  return false;
}

}  // namespace

TEST(ExportX3d, TextIsATextInATransformThatPutsItOnItsPlaneWhereTheTraversalDrawsIt) {
  // A tilted text plane (first direction along y, second along z), the up vector turned 90° in
  // it, below a translated and rotated execution.
  const Session s(
      "OPEN STRUCTURE (2)\nSET TEXT COLOUR INDEX (3)\nSET CHARACTER HEIGHT (0.2)\n"
      "SET CHARACTER UP VECTOR ((-1, 0))\nSET CHARACTER EXPANSION FACTOR (2)\n"
      "TEXT 3 ((1, 2, 3), ((0, 2, 0), (0, 1, 1)), \"tilted\")\nCLOSE STRUCTURE\n"
      "OPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (7, 0, 0), REPLACE)\n"
      "SET LOCAL TRANSFORMATION 3 (ROTATE Z (30), PRECONCATENATE)\n"
      "EXECUTE STRUCTURE (2)\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Xml x = readBack(unfoldPostedNetworks(s.phigs, s.ws(), Texts::Kept));
  EXPECT_TRUE(declaresText(x));
  EXPECT_EQ(x.elements[x.elements[0].children.at(0)].attribute("profile"), "Interchange");
  const std::vector<ReadText> texts = textsOf(x);
  ASSERT_EQ(texts.size(), 1u);
  const ReadText& t = texts[0];
  EXPECT_EQ(t.string, "\"tilted\"");
  EXPECT_EQ(t.size, "0.2");
  EXPECT_EQ(t.justify, "\"BEGIN\" \"FIRST\"");  // NORMAL on a RIGHT path: LEFT, BASE
  EXPECT_EQ(t.leftToRight, "");
  const Colour c = s.ws().realizedColour(3);
  EXPECT_EQ(numbers(t.emissive), (std::vector<double>{c.red, c.green, c.blue}));
  // X3D's text origin is the text position under C = translate · rotate; its baseline (x) is the
  // base vector (up (-1, 0) in the plane: base (0, 1) = e2 = z) times the expansion factor, its
  // y the up vector (−e1 = −y), both turned by C's rotation.
  const Matrix4 composite = translate3({7, 0, 0}) * glm::rotate(Matrix4(1.0), glm::radians(30.0), Vector3(0, 0, 1));
  const auto point = [](const Matrix4& m, const Vector3& p) { return Vector3(m * glm::dvec4(p, 1.0)); };
  const auto direction = [](const Matrix4& m, const Vector3& d) { return Vector3(m * glm::dvec4(d, 0.0)); };
  EXPECT_TRUE(near(point(t.world, {0, 0, 0}), point(composite, {1, 2, 3})));
  EXPECT_TRUE(near(direction(t.world, {1, 0, 0}), direction(composite, {0, 0, 2})));
  EXPECT_TRUE(near(direction(t.world, {0, 1, 0}), direction(composite, {0, -1, 0})));
}

TEST(ExportX3d, TextStringsAreEscapedAndAlignmentBecomesJustify) {
  EXPECT_EQ(x3dStringValue("plain"), "\"plain\"");
  EXPECT_EQ(x3dStringValue("a\"b\\c"), "\"a\\&quot;b\\\\c\"");  // MFString escapes, then XML
  EXPECT_EQ(x3dStringValue("<&>'"), "\"&lt;&amp;&gt;&apos;\"");
  EXPECT_EQ(x3dStringValue("tab\there"), "\"tab here\"");  // XML 1.0 has no C0 controls in names or values we keep
  EXPECT_EQ(x3dStringValue("caf\xc3\xa9 \xe2\x82\xac"), "\"caf\xc3\xa9 \xe2\x82\xac\"");  // UTF-8 kept
  EXPECT_EQ(x3dStringValue("bad \xff \xc3 \xed\xa0\x80"),
            "\"bad \xef\xbf\xbd \xef\xbf\xbd \xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd\"");
  // Read back through XML: the attribute is the MFString.
  const Session s(
      "OPEN STRUCTURE (1)\nTEXT ((0, 0), \"say \\\"<hi>\\\" & 'bye'\")\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws(), Texts::Kept);
  ASSERT_EQ(scene.texts.size(), 1u);
  const std::vector<ReadText> texts = textsOf(readBack(scene));
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_EQ(texts[0].string, "\"" + std::regex_replace(scene.texts[0].text, std::regex("\""), "\\\"") + "\"");
  TextPrimitive t;
  const auto justify = [&t](TextPath path, HorizontalAlignment h, VerticalAlignment v) {
    t.path = path;
    t.alignment = {h, v};
    const auto [major, minor] = x3dJustify(t);
    return major + " " + minor;
  };
  using H = HorizontalAlignment;
  using V = VerticalAlignment;
  EXPECT_EQ(justify(TextPath::Right, H::Normal, V::Normal), "BEGIN FIRST");
  EXPECT_EQ(justify(TextPath::Right, H::Centre, V::Half), "MIDDLE MIDDLE");
  EXPECT_EQ(justify(TextPath::Right, H::Right, V::Top), "END BEGIN");
  EXPECT_EQ(justify(TextPath::Right, H::Left, V::Bottom), "BEGIN END");
  EXPECT_EQ(justify(TextPath::Left, H::Normal, V::Normal), "BEGIN FIRST");  // leftToRight false: BEGIN is the right
  EXPECT_EQ(justify(TextPath::Left, H::Left, V::Cap), "END BEGIN");
  EXPECT_EQ(justify(TextPath::Down, H::Normal, V::Normal), "BEGIN MIDDLE");
  EXPECT_EQ(justify(TextPath::Up, H::Normal, V::Normal), "BEGIN MIDDLE");
}

TEST(ExportX3d, WithoutTextTheHeadDeclaresNoComponentAndADegenerateTextPlaneIsNotDrawn) {
  const auto arm = Session::ofFile("structures/robot_arm.phs");
  const Xml counted = readBack(unfoldPostedNetworks(arm->phigs, arm->ws()));
  EXPECT_FALSE(declaresText(counted));
  EXPECT_TRUE(textsOf(counted).empty());
  const Xml kept = readBack(unfoldPostedNetworks(arm->phigs, arm->ws(), Texts::Kept));
  EXPECT_TRUE(declaresText(kept));
  ASSERT_EQ(textsOf(kept).size(), 1u);
  EXPECT_EQ(textsOf(kept)[0].string, "\"gripper\"");
  EXPECT_NE(std::find(kept.comments.begin(), kept.comments.end(), " text S4/12 "), kept.comments.end());
  const Session s(
      "OPEN STRUCTURE (1)\nTEXT 3 ((0, 0, 0), ((1, 0, 0), (2, 0, 0)), \"flat\")\nCLOSE STRUCTURE\n"
      "POST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws(), Texts::Kept);
  ASSERT_EQ(scene.texts.size(), 1u);
  EXPECT_FALSE(x3dTextFrame(scene.texts[0]));
  const Xml x = readBack(scene);
  EXPECT_TRUE(textsOf(x).empty());
  EXPECT_TRUE(std::any_of(x.comments.begin(), x.comments.end(), [](const std::string& c) {
    return c.find("not drawn: its text plane is degenerate") != std::string::npos;
  }));
}
