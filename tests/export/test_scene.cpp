// The network unfolded into a scene tree and written as glTF: trees, shared meshes and
// accessors, and node matrices whose products are the traversal's composite for every primitive.
#include "export_test_support.hpp"

#include <phigs/export/export_error.hpp>
#include <phigs/export/scene.hpp>

#include <glm/geometric.hpp>

using namespace phigs;
using namespace phigs::exporting;
using namespace phigs::exporting::test;

namespace {

/// Checks a written glTF against the traversal: a set of trees, every node reachable once from
/// the scene, and every drawn primitive instance where C puts it.
void expectSameAsTraversal(const Phigs& phigs, const Workstation& ws) {
  const Scene scene = unfoldPostedNetworks(phigs, ws);
  const ReferenceObserver ref = reference(phigs, ws);
  for (const bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "glb" : "gltf");
    const Gltf g = binary ? Gltf::fromGlb(glbBytes(scene)) : Gltf::fromText(gltfText(scene));
    const std::vector<long> parent = g.parents();
    for (const auto& r : g.json["scenes"][0]["nodes"]) EXPECT_EQ(parent[r.get<std::size_t>()], -1);
    std::size_t reachable = 0;
    std::vector<std::size_t> stack(g.json["scenes"][0]["nodes"].begin(), g.json["scenes"][0]["nodes"].end());
    while (!stack.empty()) {
      const std::size_t n = stack.back();
      stack.pop_back();
      ++reachable;
      for (const auto& c : g.json["nodes"][n].value("children", nlohmann::json::array())) stack.push_back(c);
    }
    EXPECT_EQ(reachable, g.json["nodes"].size());
    for (std::size_t n = 0; n < parent.size(); ++n)  // no empty nodes but posted roots
      EXPECT_TRUE(parent[n] == -1 || g.json["nodes"][n].contains("mesh") || g.json["nodes"][n].contains("children"))
          << n;
    EXPECT_TRUE(sameDrawing(ref.drawn, g.drawn(), ref.edges));  // edges: a second primitive
  }
}

/// Distinct POSITION accessors the meshes use, and how many primitives use them.
std::pair<std::set<std::size_t>, std::size_t> positionAccessors(const Gltf& g) {
  std::set<std::size_t> distinct;
  std::size_t uses = 0;
  for (const auto& m : g.json["meshes"])
    for (const auto& p : m["primitives"]) {
      distinct.insert(p["attributes"]["POSITION"].get<std::size_t>());
      ++uses;
    }
  return {distinct, uses};
}

const char* const twoColours =
    "OPEN STRUCTURE (2)\n"
    "POLYLINE 3 ((0, 0, 0), (1, 0, 0), (1, 1, 0))\n"
    "CLOSE STRUCTURE\n"
    "OPEN STRUCTURE (1)\n"
    "SET POLYLINE COLOUR INDEX (2)\n"
    "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (1, 0, 0), REPLACE)\n"
    "EXECUTE STRUCTURE (2)\n"
    "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (2, 0, 0), REPLACE)\n"
    "EXECUTE STRUCTURE (2)\n"
    "SET POLYLINE COLOUR INDEX (3)\n"
    "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (3, 0, 0), REPLACE)\n"
    "EXECUTE STRUCTURE (2)\n"
    "CLOSE STRUCTURE\n"
    "POST STRUCTURE (1)\n";

}  // namespace

TEST(ExportScene, ShippedNetworksUnfoldIntoTreesWhoseNodeMatricesGiveTheTraversalsComposite) {
  for (const char* program : {"structures/example_19_1_numeric.phs", "structures/robot_arm.phs",
                              "structures/human_body.phs", "structures/car.phs", "structures/luxo.phs",
                              "structures/tour.phs", "structures/kb_spline.phs", "structures/bouncing_ball.phs",
                              "structures/euler_vs_slerp.phs", "structures/cell_arrays.phs", "structures/gdp.phs"}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    expectSameAsTraversal(s->phigs, s->ws());
  }
}

TEST(ExportScene, FillAreaEdgesAreASecondPrimitiveOfTheSameElement) {
  const auto s = Session::ofFile("structures/interiors.phs");
  const ReferenceObserver ref = reference(s->phigs, s->ws());
  ASSERT_GT(ref.edges, 0u);  // the program draws fill areas with edges
  const Gltf g = Gltf::fromText(gltfText(unfoldPostedNetworks(s->phigs, s->ws())));
  EXPECT_TRUE(sameDrawing(ref.drawn, g.drawn(), ref.edges));
  EXPECT_FALSE(sameDrawing(ref.drawn, g.drawn(), 0));
}

TEST(ExportScene, OneGeometryPerStructureGroupSharedByEveryExecution) {
  for (const char* program :
       {"structures/robot_arm.phs", "structures/human_body.phs", "structures/example_19_1_numeric.phs"}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
    const ReferenceObserver ref = reference(s->phigs, s->ws());
    EXPECT_EQ(scene.geometries.size(), ref.groups.size());
    if (std::string(program) != "structures/example_19_1_numeric.phs") {
      EXPECT_EQ(scene.geometries.size(), ref.structures.size());
    } else {  // its structure 4 draws after SET GLOBAL (element 2) and after L42 (element 6)
      EXPECT_EQ(scene.geometries.size(), ref.structures.size() + 1);
    }
    // Each part is written once: the meshes use as many accessors as there are parts.
    const Gltf g = Gltf::fromText(gltfText(scene));
    EXPECT_EQ(positionAccessors(g).first.size(), scene.parts.size());
    EXPECT_LT(scene.parts.size(), ref.drawn.size() + 1);
  }
  // The human body draws one finger structure 10 times, one leg for both hips.
  const auto s = Session::ofFile("structures/human_body.phs");
  const ReferenceObserver ref = reference(s->phigs, s->ws());
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  EXPECT_GT(ref.drawn.size(), scene.parts.size() + 10);
}

TEST(ExportScene, AnInheritedColourIsAnotherMeshOnTheSameAccessors) {
  const Session s(twoColours);
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  ASSERT_EQ(scene.geometries.size(), 1u);
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[0].geometry, scene.meshes[1].geometry);
  EXPECT_NE(scene.meshes[0].materials, scene.meshes[1].materials);
  const Gltf g = Gltf::fromText(gltfText(scene));
  ASSERT_EQ(g.json["meshes"].size(), 2u);
  EXPECT_EQ(g.json["meshes"][0]["primitives"][0]["attributes"], g.json["meshes"][1]["primitives"][0]["attributes"]);
  EXPECT_EQ(g.json["meshes"][0]["primitives"][0]["indices"], g.json["meshes"][1]["primitives"][0]["indices"]);
  EXPECT_EQ(g.json["accessors"].size(), 2u);  // positions and indices, once
  // Colour 2 is red: sRGB 1, 0, 0 stays 1, 0, 0 in linear light; the three executions use the
  // two meshes 2 : 1.
  std::map<std::size_t, int> uses;
  for (const auto& n : g.json["nodes"])
    if (n.contains("mesh")) ++uses[n["mesh"].get<std::size_t>()];
  EXPECT_EQ(uses.size(), 2u);
  EXPECT_EQ(uses[0] + uses[1], 3);
  expectSameAsTraversal(s.phigs, s.ws());
}

TEST(ExportScene, NodeMatricesAreThePhigsLocalTransformationsAtTheExecute) {
  const Session s(twoColours);
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  ASSERT_EQ(scene.roots.size(), 1u);
  const Node& root = scene.nodes[scene.roots[0]];
  EXPECT_EQ(root.name, "structure 1 (posted)");
  ASSERT_EQ(root.children.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const Node& child = scene.nodes[root.children[i]];
    EXPECT_EQ(child.matrix, translate3(Vector3(static_cast<double>(i + 1), 0, 0)));
    EXPECT_EQ(child.name, "structure 2 from 1/" + std::to_string(3 + 2 * i + (i == 2)));
    EXPECT_TRUE(child.mesh.has_value());
  }
}

TEST(ExportScene, ColoursAreWrittenInLinearLight) {
  const auto c = linearColour(Colour{0.5, 1.0, 0.0});
  EXPECT_NEAR(c[0], 0.214041, 1e-6);  // sRGB's transfer function
  EXPECT_EQ(c[1], 1.0);
  EXPECT_EQ(c[2], 0.0);
  const Session s(
      "OPEN WORKSTATION (1)\nSET COLOUR REPRESENTATION (1, 2, (0.5, 1, 0))\n"
      "OPEN STRUCTURE (1)\nSET POLYLINE COLOUR INDEX (2)\nPOLYLINE 3 ((0, 0, 0), (1, 0, 0))\nCLOSE STRUCTURE\n"
      "POST STRUCTURE (1)\n");
  const Gltf g = Gltf::fromText(gltfText(unfoldPostedNetworks(s.phigs, s.ws())));
  ASSERT_EQ(g.json["materials"].size(), 1u);
  const auto& factor = g.json["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"];
  EXPECT_NEAR(factor[0].get<double>(), 0.214041, 1e-6);
  EXPECT_EQ(factor[1].get<double>(), 1.0);
  EXPECT_TRUE(g.json["materials"][0]["extensions"].contains("KHR_materials_unlit"));
}

TEST(ExportScene, AShearIsSplitIntoTwoTrsNodes) {
  const Matrix4 shear = fromRowMajor({1, 0.5, 0, 0.2, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  const auto [outer, inner] = splitAffine(shear);
  EXPECT_NE(inner, Matrix4(1.0));
  const Matrix4 product = outer * inner;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(entry(product, r, c), entry(shear, r, c), 1e-12);
  // outer is T·R·S and inner a rotation: their TRS fields give them back.
  for (const Matrix4& m : {outer, inner}) {
    const TrsFields f = trsFields(m);
    const Matrix4 trs =
        translate3(f.translation) *
        Matrix4(glm::mat3_cast(glm::dquat(f.rotation[3], f.rotation[0], f.rotation[1], f.rotation[2]))) *
        scale3(f.scale);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(entry(trs, r, c), entry(m, r, c), 1e-12);
  }
  // A rotation times a scale, a mirror included, needs no split.
  EXPECT_EQ(splitAffine(rotateZ(0.3) * scale3(Vector3(2, -1, 3))).second, Matrix4(1.0));
  const Session s(
      "OPEN STRUCTURE (2)\nFILL AREA 3 ((0, 0, 0), (1, 0, 0), (1, 1, 0))\nPOLYLINE 3 ((0, 0, 1), (1, 1, 1))\nCLOSE "
      "STRUCTURE\n"
      "OPEN STRUCTURE (1)\n"
      "SET INTERIOR STYLE (SOLID)\n"
      "SET LOCAL TRANSFORMATION 3 ([1 0.5 0 0.2; 0 1 0.3 0; 0 0 1 0; 0 0 0 1], REPLACE)\n"
      "EXECUTE STRUCTURE (2)\n"
      "SET LOCAL TRANSFORMATION 3 (SCALE 3 (1, -2, 1), POSTCONCATENATE)\n"
      "POLYLINE 3 ((0, 0, 0), (1, 1, 1))\n"
      "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  std::size_t splits = 0;
  for (const Node& n : scene.nodes) splits += n.name.find("(shear: rotation of the split)") != std::string::npos;
  EXPECT_EQ(splits, 2u);  // the EXECUTE's node and the group after element 4
  expectSameAsTraversal(s.phigs, s.ws());
}

TEST(ExportScene, AProjectiveMatrixIsBakedIntoTheCoordinatesBelowIt) {
  EXPECT_FALSE(isAffine(fromRowMajor({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -0.5, 1})));
  const Session s(
      "OPEN STRUCTURE (3)\nPOLYMARKER 3 ((0, 0, 0), (0.5, 0.5, 0.5))\nCLOSE STRUCTURE\n"
      "OPEN STRUCTURE (2)\nPOLYLINE 3 ((0, 0, 0), (1, 0, 1), (1, 1, 1))\n"
      "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (0, 1, 0), REPLACE)\nEXECUTE STRUCTURE (3)\nCLOSE STRUCTURE\n"
      "OPEN STRUCTURE (1)\n"
      "SET LOCAL TRANSFORMATION 3 ([1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 -0.5 1], REPLACE)\n"
      "EXECUTE STRUCTURE (2)\n"
      "SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (4, 0, 0), REPLACE)\n"
      "EXECUTE STRUCTURE (2)\n"
      "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  for (const Node& n : scene.nodes)
    if (n.name.find("(projective: baked)") != std::string::npos) {
      EXPECT_EQ(n.matrix, Matrix4(1.0));
    }
  // Structure 2 and 3 baked under the projection, and each once more under the translation.
  EXPECT_EQ(scene.geometries.size(), 4u);
  expectSameAsTraversal(s.phigs, s.ws());
}

TEST(ExportScene, AfterSetGlobalTransformationTheGroupHangsFromThePostedRoot) {
  const Session s(
      "OPEN STRUCTURE (2)\nPOLYLINE 3 ((0, 0, 0), (1, 0, 0))\n"
      "SET GLOBAL TRANSFORMATION 3 (TRANSLATE 3 (0, 5, 0))\nPOLYLINE 3 ((0, 0, 0), (0, 1, 0))\nCLOSE STRUCTURE\n"
      "OPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION 3 (SCALE 3 (2, 2, 2), REPLACE)\nEXECUTE STRUCTURE (2)\n"
      "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  const Node& root = scene.nodes[scene.roots[0]];
  ASSERT_EQ(root.children.size(), 2u);
  const Node& global = scene.nodes[root.children[1]];
  EXPECT_EQ(global.name, "structure 2 after element 2");
  EXPECT_EQ(global.matrix, translate3(Vector3(0, 5, 0)));
  expectSameAsTraversal(s.phigs, s.ws());
}

TEST(ExportScene, AnUnknownStructureIsAnExportError) {
  const Phigs phigs;
  try {
    unfoldNetwork(phigs, StructureId{7});
    FAIL() << "no error";
  } catch (const ExportError& e) {
    EXPECT_STREQ(e.what(), "structure 7 does not exist");
  }
}

TEST(ExportScene, TextIsCountedAndLeftOutUnlessKept) {
  const auto s = Session::ofFile("structures/robot_arm.phs");
  const Scene counted = unfoldPostedNetworks(s->phigs, s->ws());  // glTF, OBJ, the page
  EXPECT_EQ(counted.skippedTexts, 1u);
  EXPECT_TRUE(counted.texts.empty());
  ASSERT_EQ(counted.warnings.size(), 1u);
  EXPECT_EQ(counted.warnings[0],
            "1 text primitive(s) (TEXT, ANNOTATION TEXT) not exported: glTF, OBJ and the web "
            "page have no text (.x3d keeps it)");
  for (const Node& n : counted.nodes) EXPECT_TRUE(n.texts.empty());
  const Scene kept = unfoldPostedNetworks(s->phigs, s->ws(), Texts::Kept);  // X3D
  EXPECT_EQ(kept.skippedTexts, 0u);
  EXPECT_TRUE(kept.warnings.empty());
  ASSERT_EQ(kept.texts.size(), 1u);
  const TextPrimitive& t = kept.texts[0];
  EXPECT_EQ(t.text, "gripper");
  EXPECT_EQ(t.structure, StructureId{4});  // the gripper's own TEXT 3, in its coordinates
  EXPECT_EQ(t.position, Point3(0.06, 0, 0));
  EXPECT_EQ(t.directions[0], Vector3(1, 0, 0));
  EXPECT_EQ(t.height, 0.03);
  EXPECT_EQ(t.colour, s->ws().realizedColour(4));
  EXPECT_FALSE(t.annotation);
  // On the node of the execution that draws it, as the trace's primitive row says.
  std::size_t holders = 0;
  for (std::size_t n = 0; n < kept.nodes.size(); ++n)
    if (!kept.nodes[n].texts.empty()) {
      ++holders;
      EXPECT_EQ(kept.nodes[n].texts, std::vector<std::size_t>{0});
      EXPECT_EQ(kept.nodes[n].structure, StructureId{4});
      const auto drawn = std::find_if(kept.primitives.begin(), kept.primitives.end(), [&](const DrawnPrimitive& p) {
        return p.structure == t.structure && p.element == t.element;
      });
      ASSERT_NE(drawn, kept.primitives.end());
      EXPECT_EQ(drawn->node, n);
    }
  EXPECT_EQ(holders, 1u);
  // Everything else is as in the counted scene; the gripper's group after its transformation
  // element draws only the text, so it is one node more.
  EXPECT_EQ(kept.nodes.size(), counted.nodes.size() + 1);
  EXPECT_EQ(kept.parts, counted.parts);
}

TEST(ExportScene, KeptTextsCarryTheirAttributesAndANodeOfTheirOwnWhenNothingElseHasOne) {
  const Session s(
      "OPEN STRUCTURE (2)\nSET TEXT COLOUR INDEX (3)\nSET CHARACTER HEIGHT (0.2)\n"
      "SET CHARACTER UP VECTOR ((-1, 1))\nSET TEXT PATH (LEFT)\nSET TEXT ALIGNMENT (CENTRE, HALF)\n"
      "SET CHARACTER EXPANSION FACTOR (1.5)\nSET CHARACTER SPACING (0.25)\n"
      "TEXT 3 ((1, 2, 3), ((0, 1, 0), (0, 0, 1)), \"plane\")\n"
      "SET ANNOTATION TEXT CHARACTER HEIGHT (0.05)\nSET ANNOTATION TEXT PATH (DOWN)\n"
      "ANNOTATION TEXT RELATIVE 3 ((4, 5, 6), (0.1, 0, 0), \"note\")\nCLOSE STRUCTURE\n"
      "OPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (7, 0, 0), REPLACE)\n"
      "EXECUTE STRUCTURE (2)\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws(), Texts::Kept);
  ASSERT_EQ(scene.texts.size(), 2u);
  const TextPrimitive& t = scene.texts[0];
  EXPECT_EQ(t.text, "plane");
  EXPECT_EQ(t.position, Point3(1, 2, 3));
  EXPECT_EQ(t.directions[0], Vector3(0, 1, 0));
  EXPECT_EQ(t.directions[1], Vector3(0, 0, 1));
  EXPECT_EQ(t.height, 0.2);
  EXPECT_EQ(t.up, Vector2(-1, 1));
  EXPECT_EQ(t.path, TextPath::Left);
  EXPECT_EQ(t.alignment, (TextAlignment{HorizontalAlignment::Centre, VerticalAlignment::Half}));
  EXPECT_EQ(t.expansion, 1.5);
  EXPECT_EQ(t.spacing, 0.25);
  EXPECT_EQ(t.colour, s.ws().realizedColour(3));
  const TextPrimitive& a = scene.texts[1];  // the annotation attributes in place of the text ones
  EXPECT_TRUE(a.annotation);
  EXPECT_EQ(a.text, "note");
  EXPECT_EQ(a.position, Point3(4, 5, 6));
  EXPECT_EQ(a.height, 0.05);
  EXPECT_EQ(a.path, TextPath::Down);
  EXPECT_EQ(a.directions[0], Vector3(1, 0, 0));
  // Structure 2 draws only text: its execution's node is kept for them, with the parent's L.
  std::size_t holder = scene.nodes.size();
  for (std::size_t n = 0; n < scene.nodes.size(); ++n)
    if (!scene.nodes[n].texts.empty()) holder = n;
  ASSERT_LT(holder, scene.nodes.size());
  EXPECT_EQ(scene.nodes[holder].texts, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(worldMatrix(scene, holder), translate3({7, 0, 0}));
  EXPECT_TRUE(unfoldPostedNetworks(s.phigs, s.ws()).nodes.size() < scene.nodes.size());  // counted: pruned
}

TEST(ExportScene, Base64IsRfc4648) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(ExportScene, HatchIsFilledInItsColourPatternInItsAverageAndInvisiblePrimitivesAreLeftOut) {
  const Session s(
      "OPEN WORKSTATION (1)\n"
      "SET PATTERN REPRESENTATION (1, 2, 2, 1, (2, 4))\n"
      "SET INVISIBILITY FILTER (1, (7), ())\n"
      "OPEN STRUCTURE (1)\n"
      "SET INTERIOR STYLE (HATCH)\nSET INTERIOR COLOUR INDEX (3)\n"
      "FILL AREA 3 ((0, 0, 0), (1, 0, 0), (1, 1, 0))\n"
      "SET INTERIOR STYLE (PATTERN)\nSET INTERIOR STYLE INDEX (2)\n"
      "FILL AREA 3 ((0, 0, 1), (1, 0, 1), (1, 1, 1))\n"
      "ADD NAMES TO SET (7)\n"
      "POLYLINE 3 ((0, 0, 0), (5, 5, 5))\n"
      "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  ASSERT_EQ(scene.parts.size(), 2u);  // the polyline's name 7 is invisible
  for (const Part& p : scene.parts) EXPECT_EQ(p.mode, PartMode::Triangles);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const auto& materials = scene.meshes[0].materials;
  ASSERT_EQ(materials.size(), 2u);
  EXPECT_EQ(scene.materials[materials[0]].colour, predefinedColour(3));    // green
  EXPECT_EQ(scene.materials[materials[1]].colour, (Colour{0.5, 0, 0.5}));  // red and blue
  EXPECT_TRUE(scene.materials[materials[0]].area);
}

TEST(ExportScene, NodesAreNamedAfterStructuresLabelsAndMatrices) {
  const auto s = Session::ofFile("structures/robot_arm.phs");
  const Gltf g = Gltf::fromText(gltfText(unfoldPostedNetworks(s->phigs, s->ws())));
  std::set<std::string> names;
  for (const auto& n : g.json["nodes"]) names.insert(n["name"].get<std::string>());
  EXPECT_TRUE(names.contains("structure 1 [label 10] (posted)"));
  EXPECT_TRUE(names.contains("structure 5 from 4/8 · FINGER_R"));
  EXPECT_TRUE(names.contains("structure 1 [label 10] after element 2 · BASE"));
  for (const auto& m : g.json["meshes"])
    for (const auto& p : m["primitives"]) {
      EXPECT_TRUE(p["extras"].contains("structure"));
      EXPECT_TRUE(p["extras"].contains("element"));
    }
}

TEST(ExportScene, ABakedVertexBehindWZeroLeavesItsPrimitiveOutAndOneStructureUsesThePredefinedColours) {
  const Session s(
      "OPEN STRUCTURE (2)\nPOLYLINE 3 ((0, 0, 0), (0, 0, 4))\nPOLYLINE 3 ((0, 0, 0), (1, 0, 0))\nCLOSE STRUCTURE\n"
      "OPEN STRUCTURE (1)\n"
      "SET LOCAL TRANSFORMATION 3 ([1 0 0 0; 0 1 0 0; 0 0 1 0; 0 0 -0.5 1], REPLACE)\n"
      "EXECUTE STRUCTURE (2)\n"
      "CLOSE STRUCTURE\n");
  const Scene scene = unfoldNetwork(s.phigs, StructureId{1});  // no workstation: the predefined table
  EXPECT_EQ(scene.skippedPrimitives, 1u);                      // w = 1 - 0.5 · 4 < 0 at (0, 0, 4)
  ASSERT_EQ(scene.parts.size(), 1u);
  EXPECT_EQ(scene.parts[0].element, 2);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0],
            "1 primitive(s) not exported: a vertex at infinity or behind a projective transformation");
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].colour, predefinedColour(1));
}

TEST(ExportScene, ACellArrayIsOneTrianglePartPerColourIndexWithTheCellsExactCorners) {
  const Session s(
      "OPEN WORKSTATION (1)\nSET COLOUR REPRESENTATION (1, 2, (1, 0, 0))\n"
      "OPEN STRUCTURE (1)\n"
      "CELL ARRAY ((0, 0), (2, 1), 2, 2, (2, 3, 3, 2))\n"
      "CELL ARRAY 3 ((0, 0, 1), (1, 0, 1), (0, 0, 2), 1, 1, (5))\n"
      "CELL ARRAY ((0, 0), (1, 1), 0, 0, ())\n"
      "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  ASSERT_EQ(scene.parts.size(), 3u);  // colours 2 and 3 of the first, 5 of the second; the empty one draws nothing
  for (const Part& p : scene.parts) EXPECT_EQ(p.mode, PartMode::Triangles);
  // Colour 2: cell (0, 0) and cell (1, 1), four corners and two triangles each.
  EXPECT_EQ(scene.parts[0].positions,
            (std::vector<Point3>{
                {0, 0, 0}, {1, 0, 0}, {1, 0.5, 0}, {0, 0.5, 0}, {1, 0.5, 0}, {2, 0.5, 0}, {2, 1, 0}, {1, 1, 0}}));
  EXPECT_EQ(scene.parts[0].indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7}));
  EXPECT_EQ(scene.parts[1].positions.size(), 8u);
  EXPECT_EQ(scene.parts[2].positions, (std::vector<Point3>{{0, 0, 1}, {1, 0, 1}, {1, 0, 2}, {0, 0, 2}}));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const auto& materials = scene.meshes[0].materials;
  ASSERT_EQ(materials.size(), 3u);
  EXPECT_EQ(scene.materials[materials[0]].colour, (Colour{1, 0, 0}));  // the workstation's colour 2
  EXPECT_EQ(scene.materials[materials[1]].colour, predefinedColour(3));
  EXPECT_EQ(scene.materials[materials[2]].colour, predefinedColour(5));
  for (const std::size_t m : materials) EXPECT_TRUE(scene.materials[m].area);
  EXPECT_EQ(scene.primitives.size(), 3u);
}

TEST(ExportScene, AGdpIsExportedAsItsOutline) {
  const Session s(
      "OPEN WORKSTATION (1)\nOPEN STRUCTURE (1)\nSET INTERIOR STYLE (SOLID)\n"
      "GENERALIZED DRAWING PRIMITIVE (-2, (2), (1, 1))\n"
      "GENERALIZED DRAWING PRIMITIVE 3 (-3, (1, 0, PI), (0, 0, 3))\n"
      "GENERALIZED DRAWING PRIMITIVE (77, (1), (0, 0))\n"
      "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  ASSERT_EQ(scene.parts.size(), 2u);  // the unregistered GDP draws nothing
  // The circle: a filled area on its outline, every vertex on the circle (the tessellation adds none).
  EXPECT_EQ(scene.parts[0].mode, PartMode::Triangles);
  ASSERT_GT(scene.parts[0].positions.size(), 60u);
  for (const Point3& p : scene.parts[0].positions) EXPECT_NEAR(glm::length(p - Point3(1, 1, 0)), 2, 1e-12);
  // The arc: a polyline from (1, 0, 3) to (-1, 0, 3) over the upper half.
  const Part& arc = scene.parts[1];
  EXPECT_EQ(arc.mode, PartMode::Lines);
  EXPECT_NEAR(glm::length(arc.positions.front() - Point3(1, 0, 3)), 0, 1e-12);
  EXPECT_NEAR(glm::length(arc.positions.back() - Point3(-1, 0, 3)), 0, 1e-12);
  for (const Point3& p : arc.positions) EXPECT_GE(p.y, -1e-12);
  EXPECT_EQ(arc.indices.size(), 2 * (arc.positions.size() - 1));
}

TEST(ExportScene, PrimitivesUnderModellingClippingAreExportedWholeAndCounted) {
  const auto s = Session::ofFile("structures/clipped_house.phs");
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  // The right house: 7 faces of its own and 6 of its box, traversed with CLIP and a volume.
  EXPECT_EQ(scene.unclippedPrimitives, 13u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0],
            "13 primitive(s) exported whole: modelling clipping is not applied by the exporter (phigs "
            "render draws it)");
  const auto t = Session::ofFile("structures/robot_arm.phs");  // no clipping: nothing counted
  EXPECT_EQ(unfoldPostedNetworks(t->phigs, t->ws()).unclippedPrimitives, 0u);
}

TEST(ExportScene, BundledColoursComeFromTheWorkstationOrWithoutOneFromThePredefinedBundles) {
  const Session s(
      "OPEN WORKSTATION (1)\nSET POLYLINE REPRESENTATION (1, 2, 1, 1, 4)\n"
      "OPEN STRUCTURE (1)\nSET POLYLINE INDEX (2)\nSET INDIVIDUAL ASF (POLYLINE_COLOUR, BUNDLED)\n"
      "POLYLINE 3 ((0, 0, 0), (1, 0, 0))\nCLOSE STRUCTURE\nPOST STRUCTURE (1, 1, 0.5)\n");
  ASSERT_EQ(s.err.str(), "");
  const Scene onWorkstation = unfoldPostedNetworks(s.phigs, s.ws());
  ASSERT_EQ(onWorkstation.materials.size(), 1u);
  EXPECT_EQ(onWorkstation.materials[0].colour, s.ws().realizedColour(4));  // its redefined bundle 2
  const Scene alone = unfoldNetwork(s.phigs, StructureId{1});
  ASSERT_EQ(alone.materials.size(), 1u);
  EXPECT_EQ(alone.materials[0].colour, predefinedColour(predefinedBundles().polyline.at(2).colourIndex));
}
