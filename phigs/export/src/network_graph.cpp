#include <phigs/export/network_graph.hpp>

#include <phigs/number_text.hpp>

#include <phigs/files/file_name.hpp>
#include <phigs/files/output_file.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#ifdef PHIGS_WITH_GRAPHVIZ
#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>
#endif

namespace phigs::exporting {

namespace {

#ifdef PHIGS_WITH_GRAPHVIZ
/// Graphviz's own messages, kept for our error text instead of going to standard error.
thread_local std::string graphvizMessage;
int keepGraphvizMessage(char* message) {
  graphvizMessage += message ? message : "";
  return 0;
}
#endif

std::string number(double v) { return significantText(v); }

}  // namespace

std::string networkDot(const Phigs& phigs) {
  const StructureStore& store = phigs.store();
  // Where each structure is posted: "ws 1 (0.5)".
  std::map<StructureId, std::vector<std::string>> postings;
  for (const WorkstationId ws : phigs.inquireOpenWorkstations())
    for (const PostedStructure& p : phigs.workstation(ws)->postedStructures())
      postings[p.structure].push_back("ws " + std::to_string(toInt(ws)) + " (" + number(p.priority) + ")");

  std::ostringstream dot;
  dot << "digraph network {\n"
         "  // phigs graph: structures, EXECUTE STRUCTURE references, postings\n"
         "  rankdir=TB;\n"
         "  node [shape=box, style=rounded, fontname=\"DejaVu Sans\", fontsize=11];\n"
         "  edge [fontname=\"DejaVu Sans\", fontsize=9];\n";
  for (const StructureId id : store.identifiers()) {
    const Structure& s = *store.find(id);
    std::vector<int> labels;
    for (const Element& e : s.elements())
      if (const auto* l = std::get_if<Label>(&e)) labels.push_back(l->label);
    dot << "  s" << toInt(id) << " [label=\"structure " << toInt(id) << "\\n"
        << s.size() << (s.size() == 1 ? " element" : " elements");
    if (!labels.empty()) {
      dot << "\\nlabel" << (labels.size() == 1 ? " " : "s ");
      for (std::size_t i = 0; i < labels.size(); ++i) dot << (i ? ", " : "") << labels[i];
    }
    if (const auto it = postings.find(id); it != postings.end()) {
      dot << "\\nposted:";
      for (const std::string& p : it->second) dot << ' ' << p;
      dot << "\", peripheries=2, penwidth=2";
    } else {
      dot << '"';
    }
    dot << "];\n";
  }
  for (const StructureId id : store.identifiers()) {
    // One edge per child, with the element positions of its EXECUTE elements.
    std::map<StructureId, std::vector<int>> executes;
    const auto& elements = store.find(id)->elements();
    for (std::size_t i = 0; i < elements.size(); ++i)
      if (const StructureId* child = executedStructure(elements[i]))
        executes[*child].push_back(static_cast<int>(i + 1));
    for (const auto& [child, positions] : executes) {
      dot << "  s" << toInt(id) << " -> s" << toInt(child) << " [label=\"";
      if (positions.size() > 1) dot << "\u00d7" << positions.size() << " ";
      dot << (positions.size() == 1 ? "element " : "elements ");
      for (std::size_t i = 0; i < positions.size(); ++i) dot << (i ? ", " : "") << positions[i];
      dot << '"' << (positions.size() > 1 ? ", penwidth=2" : "") << "];\n";
    }
  }
  dot << "}\n";
  return dot.str();
}

std::string graphFormatOf(const std::string& path) {
  const std::string ext = files::extensionOf(path);
  if (ext == ".dot" || ext == ".gv") return "dot";
  if (ext == ".svg") return "svg";
  if (ext == ".png") return "png";
  return {};
}

bool canDrawGraphs() noexcept {
#ifdef PHIGS_WITH_GRAPHVIZ
  return true;
#else
  return false;
#endif
}

std::string writeGraph(const std::string& dot, const std::string& format, const std::string& path) {
  if (format == "dot") return files::writeFile(path, dot);
#ifdef PHIGS_WITH_GRAPHVIZ
  graphvizMessage.clear();
  const agusererrf previous = agseterrf(keepGraphvizMessage);
  GVC_t* gvc = gvContext();
  Agraph_t* graph = agmemread(dot.c_str());
  if (!graph) {
    gvFreeContext(gvc);
    agseterrf(previous);
    std::string why = graphvizMessage;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    return "Graphviz could not read the DOT text" + (why.empty() ? std::string() : ": " + why);
  }
  std::string error;
  char* data = nullptr;
  unsigned int length = 0;
  if (gvLayout(gvc, graph, "dot") != 0) {
    error = "Graphviz could not lay out the network";
  } else {
    if (gvRenderData(gvc, graph, format.c_str(), &data, &length) != 0 || !data)
      error = "Graphviz could not draw the network as " + format;
    else
      error = files::writeFile(path, std::string_view(data, length));
    if (data) gvFreeRenderData(data);
    gvFreeLayout(gvc, graph);
  }
  agclose(graph);
  gvFreeContext(gvc);
  agseterrf(previous);
  return error;
#else
  return "this phigs was built without Graphviz (libgraphviz-dev): write the diagram as .dot and run `dot -T" + format +
         "` on it";
#endif
}

}  // namespace phigs::exporting
