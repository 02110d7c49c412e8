// The network diagram: DOT text from the store (exact), and Graphviz's SVG and PNG of it.
#include <phigs/export/network_graph.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace phigs;
using namespace phigs::exporting;

namespace {

struct NullWorkstation : Workstation {
  using Workstation::Workstation;
};

/// 1 executes 2 twice (elements 2 and 4) and 3 once; 2 has labels 7 and 8; 1 is posted on
/// workstations 1 (0.5) and 2 (0.25), 3 on workstation 2 (1).
void network(Phigs& ph) {
  ph.registerWorkstationType(
      "null", [](WorkstationId id, const std::string&) { return std::make_unique<NullWorkstation>(id, "null"); });
  ph.openStructure(StructureId{2});
  ph.label(7);
  ph.polyline3({Point3(0, 0, 0), Point3(1, 0, 0)});
  ph.label(8);
  ph.closeStructure();
  ph.openStructure(StructureId{1});
  ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);
  ph.executeStructure(StructureId{2});
  ph.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);
  ph.executeStructure(StructureId{2});
  ph.executeStructure(StructureId{3});
  ph.closeStructure();
  ph.openWorkstation(WorkstationId{1}, "null");
  ph.openWorkstation(WorkstationId{2}, "null");
  ph.postStructure(WorkstationId{1}, StructureId{1}, 0.5);
  ph.postStructure(WorkstationId{2}, StructureId{1}, 0.25);
  ph.postStructure(WorkstationId{2}, StructureId{3}, 1);
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("phigs_graph_" + std::to_string(::getpid()) + "_" + name)).string();
}

}  // namespace

TEST(NetworkGraph, StructuresReferencesAndPostingsAreTheDiagramsNodesEdgesAndMarks) {
  Phigs ph;
  network(ph);
  EXPECT_EQ(networkDot(ph),
            "digraph network {\n"
            "  // phigs graph: structures, EXECUTE STRUCTURE references, postings\n"
            "  rankdir=TB;\n"
            "  node [shape=box, style=rounded, fontname=\"DejaVu Sans\", fontsize=11];\n"
            "  edge [fontname=\"DejaVu Sans\", fontsize=9];\n"
            "  s1 [label=\"structure 1\\n5 elements\\nposted: ws 1 (0.5) ws 2 (0.25)\", peripheries=2, penwidth=2];\n"
            "  s2 [label=\"structure 2\\n3 elements\\nlabels 7, 8\"];\n"
            "  s3 [label=\"structure 3\\n0 elements\\nposted: ws 2 (1)\", peripheries=2, penwidth=2];\n"
            "  s1 -> s2 [label=\"\u00d72 elements 2, 4\", penwidth=2];\n"
            "  s1 -> s3 [label=\"element 5\"];\n"
            "}\n");
  const Phigs empty;
  EXPECT_EQ(networkDot(empty),
            "digraph network {\n"
            "  // phigs graph: structures, EXECUTE STRUCTURE references, postings\n"
            "  rankdir=TB;\n"
            "  node [shape=box, style=rounded, fontname=\"DejaVu Sans\", fontsize=11];\n"
            "  edge [fontname=\"DejaVu Sans\", fontsize=9];\n"
            "}\n");
}

TEST(NetworkGraph, TheFormatIsTheExtensionInAnyCase) {
  EXPECT_EQ(graphFormatOf("a/net.dot"), "dot");
  EXPECT_EQ(graphFormatOf("net.GV"), "dot");
  EXPECT_EQ(graphFormatOf("net.Svg"), "svg");
  EXPECT_EQ(graphFormatOf("net.png"), "png");
  EXPECT_EQ(graphFormatOf("net.pdf"), "");
  EXPECT_EQ(graphFormatOf("net"), "");
}

TEST(NetworkGraph, GraphvizDrawsItAsSvgAndPng) {
  ASSERT_TRUE(canDrawGraphs());  // CI installs libgraphviz-dev
  Phigs ph;
  network(ph);
  const std::string dot = networkDot(ph);
  const std::string svg = scratch("net.svg"), png = scratch("net.png"), text = scratch("net.dot");
  ASSERT_EQ(writeGraph(dot, "dot", text), "");
  EXPECT_EQ(read(text), dot);
  ASSERT_EQ(writeGraph(dot, "svg", svg), "");
  const std::string s = read(svg);
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("structure 1"), std::string::npos);
  EXPECT_NE(s.find("labels 7, 8"), std::string::npos);
  EXPECT_NE(s.find("\u00d72 elements 2, 4"), std::string::npos);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
  ASSERT_EQ(writeGraph(dot, "png", png), "");
  EXPECT_EQ(read(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(writeGraph("digraph {", "svg", svg).rfind("Graphviz could not read the DOT text", 0), 0u);  // not a crash
  EXPECT_NE(writeGraph(dot, "svg", "/nonexistent/dir/net.svg").find("cannot write"), std::string::npos);
  for (const std::string& f : {svg, png, text}) std::filesystem::remove(f);
}
