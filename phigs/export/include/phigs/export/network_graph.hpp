#pragma once
/// \file The structure network as a diagram, like the textbook's figure 19.3: structures are
/// nodes (identifier, element count, labels), EXECUTE STRUCTURE references are edges (how many,
/// at which element positions), and posted structures are marked with their workstations and
/// priorities. Written as Graphviz DOT; drawn as SVG or PNG by Graphviz's own layout.
#include <phigs/phigs.hpp>

#include <string>

// (The namespace is "exporting": `export` is a C++ keyword.)
namespace phigs::exporting {

/// The DOT text of every structure in the store (ascending identifiers, so the text is the same
/// for the same network) and the postings of the open workstations.
std::string networkDot(const Phigs& phigs);

/// "dot", "svg" or "png" from a file name's extension (any case); empty for anything else.
std::string graphFormatOf(const std::string& path);

/// True when this build can lay out and draw (Graphviz's libgvc was found); else only DOT.
bool canDrawGraphs() noexcept;

/// Writes `dot` to `path` in `format` ("dot" as it is; "svg", "png" laid out by Graphviz's dot
/// algorithm), atomically; returns an error message, empty on success.
std::string writeGraph(const std::string& dot, const std::string& format, const std::string& path);

}  // namespace phigs::exporting
