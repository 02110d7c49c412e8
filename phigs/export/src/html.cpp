// The self-contained page (html.hpp): glTF, trace rows and the viewer inline in one file.
#include "viewer_bundle.hpp"

#include <phigs/export/export_error.hpp>
#include <phigs/export/gltf.hpp>
#include <phigs/export/html.hpp>
#include <phigs/files/markup_text.hpp>
#include <phigs/files/output_file.hpp>
#include <phigs/number_text.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>

namespace phigs::exporting {

namespace {

using json = nlohmann::json;

/// JSON inside a <script> element: '<' only occurs in strings there, where \u003c means the
/// same, so no "</script" or "<!--" can end the element early.
std::string scriptSafe(const std::string& jsonText) {
  std::string out;
  out.reserve(jsonText.size());
  for (const char c : jsonText) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

/// A matrix as four lines of right-aligned columns (6 significant digits, as the trace table).
std::string matrixText(const Matrix4& m) {
  std::array<std::array<std::string, 4>, 4> cells;
  std::array<std::size_t, 4> width{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      cells[r][c] = significantText(m[c][r] == 0 ? 0.0 : m[c][r], 6);  // glm is column-major; -0 as 0
      width[c] = std::max(width[c], cells[r][c].size());
    }
  std::string out;
  for (int r = 0; r < 4; ++r) {
    if (r) out += '\n';
    for (int c = 0; c < 4; ++c) {
      if (c) out += ' ';
      out.append(width[c] - cells[r][c].size(), ' ');
      out += cells[r][c];
    }
  }
  return out;
}

/// The trace rows, each primitive row with the node that draws it (checked against the scene).
json traceJson(const Scene& scene, const HtmlPage& page) {
  json rows = json::array();
  std::size_t primitive = 0;
  for (const TraceRow& row : page.trace) {
    json r = {
        {"op", row.op},
        {"label", row.label},
        {"structure", toInt(row.structure)},
        {"element", row.element},
        {"depth", row.depth},
        {"numeric", {matrixText(row.local), matrixText(row.global), matrixText(row.composite)}},
        {"symbolic", {row.symbolicLocal.toString(), row.symbolicGlobal.toString(), row.symbolicComposite.toString()}},
        {"node", nullptr}};
    if (row.primitive) {
      if (primitive >= scene.primitives.size() || scene.primitives[primitive].structure != row.structure ||
          scene.primitives[primitive].element != row.element)
        throw ExportError("the trace is not of this scene: its primitive row " + std::to_string(primitive + 1) +
                          " (structure " + std::to_string(toInt(row.structure)) + ", element " +
                          std::to_string(row.element) + ") is not the scene's");
      if (const auto& node = scene.primitives[primitive].node) r["node"] = *node;
      ++primitive;
    }
    rows.push_back(std::move(r));
  }
  return {{"mode", page.mode == MatrixMode::Symbolic ? "symbolic" : "numeric"},
          {"truncated", isTruncated(page.trace)},
          {"rows", std::move(rows)}};
}

constexpr const char* style = R"css(
html, body { margin: 0; height: 100%; font: 13px/1.35 system-ui, sans-serif; background: #fafafa; color: #222; }
body { display: flex; }
#view { flex: 1 1 50%; min-width: 200px; height: 100%; background: #1e1e1e; }
#view canvas { display: block; }
#panel { flex: 1 1 50%; display: flex; flex-direction: column; height: 100%; min-width: 0; }
#controls { padding: 6px 8px; border-bottom: 1px solid #ccc; }
#controls button { font: inherit; margin-right: 4px; }
#status { display: block; margin-top: 4px; color: #444; }
#rows { flex: 1; overflow: auto; }
#trace { border-collapse: collapse; width: 100%; }
#trace th { position: sticky; top: 0; background: #eee; text-align: left; padding: 2px 6px; }
#trace td { padding: 2px 5px; border-top: 1px solid #e4e4e4; vertical-align: top; cursor: pointer; }
#trace td.op { white-space: pre; font-family: monospace; }
#trace td.matrix { white-space: pre-wrap; overflow-wrap: break-word; font-family: monospace; font-size: 11px; }
body[data-mode=numeric] #trace td.matrix { white-space: pre; overflow-wrap: normal; }
#trace tr.drawn td.op { font-weight: bold; }
#trace tr.current td { background: #ffd6ff; }
)css";

}  // namespace

HtmlViewer builtInViewer() noexcept { return {detail::viewerScript(), detail::viewerLicence()}; }

bool htmlViewerBuiltIn() noexcept { return !builtInViewer().script.empty(); }

std::string htmlText(const Scene& scene, const HtmlPage& page, const HtmlViewer& viewer) {
  if (viewer.script.empty())
    throw ExportError(
        "this phigs was built without the web page viewer (three.js, bundled when phigs is built: "
        "run 'npm ci' in phigs/export/web, then build phigs again)");
  const std::string trace = scriptSafe(traceJson(scene, page).dump());
  const std::string title = files::xmlText(page.title.empty() ? std::string("phigs") : page.title);
  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"generator\" content=\"phigs export\">\n";
  out += "<title>" + title + "</title>\n";
  out += "<link rel=\"icon\" href=\"data:,\">\n";  // no request for favicon.ico
  out += "<style>" + std::string(style) + "</style>\n</head>\n<body>\n";
  out += "<div id=\"view\"></div>\n<div id=\"panel\">\n<div id=\"controls\">\n";
  out += "<strong>" + title + "</strong><br>\n";
  out += "<button id=\"prev\" title=\"previous row (p, k, up arrow)\">&#9664; previous</button>";
  out += "<button id=\"next\" title=\"next row (n, j, down arrow)\">next &#9654;</button>";
  out += "<button id=\"mode\" title=\"symbolic or numeric matrices (m)\">matrices</button>\n";
  out += "<span id=\"status\"></span>\n</div>\n<div id=\"rows\">\n<table id=\"trace\"><thead><tr>";
  out += "<th>#</th><th>operation</th><th title=\"structure/element\">at</th><th>L</th><th>G</th><th>C = G&#183;L</th>";
  out += "</tr></thead><tbody></tbody></table>\n</div>\n</div>\n";
  out += "<script type=\"application/json\" id=\"phigs-scene\">" + scriptSafe(gltfText(scene)) + "</script>\n";
  out += "<script type=\"application/json\" id=\"phigs-trace\">" + trace + "</script>\n";
  out += "<script>\n/*\n" + std::string(viewer.licence) + "*/\n";
  out += viewer.script;
  out += "\n</script>\n</body>\n</html>\n";
  return out;
}

std::string writeHtml(const Scene& scene, const HtmlPage& page, const std::string& path) {
  return files::writeFile(path, htmlText(scene, page));
}

bool namesMatrices(const StructureStore& store, const std::vector<TraceRow>& trace) {
  for (const TraceRow& row : trace) {
    if (row.op != "local" && row.op != "global") continue;
    const Structure* s = store.find(row.structure);
    if (!s || row.element < 1 || static_cast<std::size_t>(row.element) > s->elements().size()) continue;
    if (!transformationMatrixName(s->elements()[static_cast<std::size_t>(row.element) - 1]).empty()) return true;
  }
  return false;
}

}  // namespace phigs::exporting
