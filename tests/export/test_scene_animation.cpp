// The program's animation as glTF channels: at every sample time the keys are the network the
// animation makes at that time; what cannot be kept is said.
#include "export_test_support.hpp"

#include <phigs/export/export_error.hpp>
#include <phigs/export/scene_animation.hpp>

using namespace phigs;
using namespace phigs::exporting;
using namespace phigs::exporting::test;

namespace {

Scene unfoldWorkstation1(const Phigs& p) { return unfoldPostedNetworks(p, *p.workstation(WorkstationId{1})); }

/// The written animation's value of a node's field at sample k (the node's own field otherwise).
struct Keys {
  const Gltf& g;
  std::map<std::pair<std::size_t, std::string>, std::size_t> output;  // (node, path) -> accessor
  std::vector<float> times;
  explicit Keys(const Gltf& gltf) : g(gltf) {
    const auto& a = g.json["animations"][0];
    times = g.read<float>(a["samplers"][0]["input"].get<std::size_t>());
    for (const auto& c : a["channels"]) {
      const auto& sampler = a["samplers"][c["sampler"].get<std::size_t>()];
      EXPECT_EQ(sampler["interpolation"], "LINEAR");
      EXPECT_EQ(sampler["input"], a["samplers"][0]["input"]);
      output[{c["target"]["node"].get<std::size_t>(), c["target"]["path"].get<std::string>()}] = sampler["output"];
    }
  }
  Matrix4 matrixAt(std::size_t node, std::size_t k) const {
    nlohmann::json n = g.json["nodes"][node];
    for (const char* path : {"translation", "rotation", "scale"}) {
      const auto it = output.find({node, path});
      if (it == output.end()) continue;
      const std::vector<float> v = g.read<float>(it->second);
      const std::size_t width = std::string(path) == "rotation" ? 4 : 3;
      n[path] =
          std::vector<double>(v.begin() + static_cast<long>(k * width), v.begin() + static_cast<long>((k + 1) * width));
    }
    Gltf one;
    one.json["nodes"] = nlohmann::json::array({n});
    return one.nodeMatrix(0);
  }
};

}  // namespace

TEST(ExportAnimation, TheKeysAtEachSampleTimeAreTheNetworkTheAnimationMakesThen) {
  for (const auto& [program, duration] :
       std::vector<std::pair<std::string, double>>{{"structures/robot_arm.phs", 4.0},
                                                   {"structures/bouncing_ball.phs", 2.0},
                                                   {"structures/human_body.phs", 1.2},
                                                   {"structures/luxo.phs", 2.0}}) {
    SCOPED_TRACE(program);
    const auto s = Session::ofFile(program);
    Scene scene = unfoldWorkstation1(s->phigs);
    const Scene before = scene;
    addAnimation(scene, s->phigs, s->interpreter->animation(), {0.0, duration, 10.0}, unfoldWorkstation1);
    ASSERT_EQ(scene.animations.size(), 1u);
    EXPECT_EQ(scene.animations[0].times.size(), static_cast<std::size_t>(duration * 10 + 1.5));
    // Afterwards the network is as before any sensor started: here, as the program left it.
    const Scene after = unfoldWorkstation1(s->phigs);
    for (std::size_t n = 0; n < before.nodes.size(); ++n) EXPECT_EQ(after.nodes[n].matrix, before.nodes[n].matrix) << n;
    const Gltf g = Gltf::fromGlb(glbBytes(scene));
    const Keys keys(g);
    ASSERT_FALSE(keys.output.empty());
    for (const std::size_t k : {std::size_t{0}, std::size_t{3}, std::size_t{7}, keys.times.size() - 1}) {
      const double t = static_cast<double>(k) / 10.0;
      EXPECT_NEAR(keys.times[k], t, 1e-6);
      const auto at = Session::ofFile(program);
      at->interpreter->animation().apply(at->phigs, t);
      const Scene expected = unfoldWorkstation1(at->phigs);
      ASSERT_EQ(expected.nodes.size(), g.json["nodes"].size());
      for (std::size_t n = 0; n < expected.nodes.size(); ++n) {
        const Matrix4 m = keys.matrixAt(n, k);
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(entry(m, r, c), entry(expected.nodes[n].matrix, r, c), 1e-5) << "node " << n << " at " << t;
      }
    }
  }
}

TEST(ExportAnimation, ColourTargetsAndTreesThatChangeShapeAreSaidNotExported) {
  {
    const auto s = Session::ofFile("structures/bouncing_ball.phs");
    Scene scene = unfoldWorkstation1(s->phigs);
    addAnimation(scene, s->phigs, s->interpreter->animation(), {0.0, 2.0, 5.0}, unfoldWorkstation1);
    EXPECT_EQ(scene.animations.size(), 1u);
    EXPECT_NE(std::find(scene.warnings.begin(), scene.warnings.end(),
                        "colour animation is not exported (only transformations are)"),
              scene.warnings.end());
  }
  // A non-uniform scale applied after a rotation is a shear, two nodes; at t = 0 the scale is 1.
  Session s(
      "OPEN STRUCTURE (1)\n"
      "SET LOCAL TRANSFORMATION 3 (ROTATE Z (30), REPLACE)\n"
      "LABEL (1)\n"
      "SET LOCAL TRANSFORMATION 3 (IDENTITY 3 (), POSTCONCATENATE)\n"
      "POLYLINE 3 ((0, 0, 0), (1, 1, 0))\n"
      "CLOSE STRUCTURE\nPOST STRUCTURE (1)\n"
      "TIME SENSOR (clock, 1)\n"
      "SCALAR INTERPOLATOR (grow, (0, 1), (1, 2))\n"
      "TRANSFORMATION TARGET (stretch, 1, 1)\n"
      "ROUTE (clock, grow)\nROUTE (grow, stretch, SCALE_X)\n");
  Scene scene = unfoldWorkstation1(s.phigs);
  addAnimation(scene, s.phigs, s.interpreter->animation(), {0.0, 1.0, 4.0}, unfoldWorkstation1, 0.5);
  EXPECT_TRUE(scene.animations.empty());
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_EQ(scene.warnings[0].rfind("the animation is not exported: the scene's tree changes shape at time 0.25", 0),
            0u)
      << scene.warnings[0];
  // restoreTime: the network is left as the animation makes it at 0.5 (a split node).
  std::size_t splits = 0;
  for (const Node& n : unfoldWorkstation1(s.phigs).nodes) splits += n.name.find("(shear") != std::string::npos;
  EXPECT_EQ(splits, 1u);
  EXPECT_THROW(addAnimation(scene, s.phigs, s.interpreter->animation(), {0.0, 1e9, 30.0}, unfoldWorkstation1),
               ExportError);
}
