#pragma once
/// \file A scene (scene.hpp) and the trace of the same traversal as one self-contained web page:
/// the glTF document (gltf.hpp, buffer as a data URI), the trace rows and a three.js viewer
/// (bundled by esbuild when phigs is built, phigs/export/web) all inline, so that the page opens
/// from file:// with no network. The page rotates and zooms the network and steps through the
/// trace, drawing the current row's primitive in the highlight colour.
#include <phigs/export/scene.hpp>
#include <phigs/trace.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace phigs::exporting {

/// What the page shows beside the scene.
struct HtmlPage {
  std::string title;                       ///< the page's title (e.g. the program's file name)
  std::vector<TraceRow> trace;             ///< the trace of the traversal the scene was unfolded from
  MatrixMode mode = MatrixMode::Symbolic;  ///< the matrices the table shows first (a button switches)
};

/// The script that shows the page (viewer.js with three.js, one classic script) and the licence
/// text of what it bundles.
struct HtmlViewer {
  std::string_view script;
  std::string_view licence;
};
/// The viewer this build carries, bundled when phigs was built (node and `npm ci` in
/// phigs/export/web); empty when it was built without.
HtmlViewer builtInViewer() noexcept;
/// Whether builtInViewer() has a script: without one no page can be written.
bool htmlViewerBuiltIn() noexcept;

/// The page. ExportError when `viewer` has no script, or when the trace's primitive rows are
/// not the scene's primitives (structure and element, in order: another traversal's trace).
std::string htmlText(const Scene& scene, const HtmlPage& page, const HtmlViewer& viewer = builtInViewer());

/// Writes the page to `path` (atomically). Returns "" or the reason it could not ("cannot write
/// 'PATH': REASON"); ExportError as htmlText.
std::string writeHtml(const Scene& scene, const HtmlPage& page, const std::string& path);

/// Whether a program names the matrices the trace applies (SET LOCAL / GLOBAL TRANSFORMATION
/// with a matrix name): the page then shows them symbolic first.
bool namesMatrices(const StructureStore& store, const std::vector<TraceRow>& trace);

}  // namespace phigs::exporting
