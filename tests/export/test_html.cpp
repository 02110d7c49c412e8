// The web page: one file with the glTF, the trace and the viewer inline; every primitive row of
// the trace names the glTF node that draws it in that execution; the errors write nothing. (The
// page in a browser: tests/export/node/test_html.mjs.)
#include "export_test_support.hpp"

#include <phigs/export/export_error.hpp>
#include <phigs/export/html.hpp>

using namespace phigs;
using namespace phigs::exporting;
using namespace phigs::exporting::test;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// The JSON of the <script type="application/json" id="ID"> element of a page.
nlohmann::json block(const std::string& page, const std::string& id) {
  const std::string open = "<script type=\"application/json\" id=\"" + id + "\">";
  const std::size_t begin = page.find(open);
  EXPECT_NE(begin, std::string::npos) << id;
  const std::size_t from = begin + open.size();
  return nlohmann::json::parse(page.substr(from, page.find("</script>", from) - from));
}

HtmlPage pageOf(const Session& s, const std::string& title = "test") {
  HtmlPage page;
  page.title = title;
  page.trace = traceWorkstation(s.phigs.store(), s.ws());
  return page;
}

const HtmlViewer testViewer{"window.__test = 1;", "licence text\n"};

/// Every primitive row of `program`'s page names a node whose mesh has a primitive of its
/// structure and element; the other rows and the texts name none.
void checkPrimitiveRows(const char* program) {
  const auto s = Session::ofFile(program);
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  const HtmlPage page = pageOf(*s);
  const nlohmann::json rows = block(htmlText(scene, page, testViewer), "phigs-trace")["rows"];
  const nlohmann::json gltf = nlohmann::json::parse(gltfText(scene));
  std::size_t primitives = 0, drawn = 0, texts = 0;
  std::set<std::pair<std::size_t, int>> instances;  // (node, element)
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& r = rows[i];
    if (!page.trace[i].primitive) {
      EXPECT_TRUE(r["node"].is_null()) << r["label"];
      continue;
    }
    ++primitives;
    if (r["op"].get<std::string>().find("text") != std::string::npos) {  // not exported
      ++texts;
      EXPECT_TRUE(r["node"].is_null());
      continue;
    }
    ASSERT_TRUE(r["node"].is_number()) << r["label"];
    const auto& node = gltf["nodes"][r["node"].get<std::size_t>()];
    ASSERT_TRUE(node.contains("mesh")) << node["name"];
    bool found = false;
    for (const auto& p : gltf["meshes"][node["mesh"].get<std::size_t>()]["primitives"])
      found = found || (p["extras"]["structure"] == r["structure"] && p["extras"]["element"] == r["element"]);
    EXPECT_TRUE(found) << r["label"] << " in structure " << r["structure"] << " element " << r["element"];
    instances.emplace(r["node"].get<std::size_t>(), r["element"].get<int>());
    ++drawn;
  }
  EXPECT_EQ(primitives, scene.primitives.size());
  EXPECT_EQ(texts, scene.skippedTexts);
  EXPECT_GE(drawn, 3u);
  EXPECT_EQ(instances.size(), drawn);  // every drawn instance has a place of its own
}

}  // namespace

TEST(ExportHtml, ThisBuildCarriesTheViewerWithThreeJsLicence) {
  // CI builds after `npm ci` in phigs/export/web (.ci/setup) and says so (.ci/test):
  // PHIGS_REQUIRE_BROWSER=1 makes a build without the viewer a failure.
  const char* required = std::getenv("PHIGS_REQUIRE_BROWSER");
  if (!htmlViewerBuiltIn() && !(required && std::string(required) == "1"))
    GTEST_SKIP() << "built without the web page viewer (npm ci in phigs/export/web, then cmake again)";
  ASSERT_TRUE(htmlViewerBuiltIn());
  const HtmlViewer v = builtInViewer();
  EXPECT_NE(v.licence.find("three.js 0.187.0"), std::string_view::npos);
  EXPECT_NE(v.licence.find("Permission is hereby granted, free of charge"), std::string_view::npos);
  EXPECT_GT(v.script.size(), 100'000u);  // three.js itself, minified
  EXPECT_EQ(v.script.find("</script"), std::string_view::npos);
}

TEST(ExportHtml, PageHoldsTheGltfTheTraceAndTheViewerInline) {
  const auto s = Session::ofFile("structures/example_19_1_numeric.phs");
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  HtmlPage page = pageOf(*s, "example_19_1_numeric.phs");
  const std::string html = htmlText(scene, page, testViewer);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(html.find("<title>example_19_1_numeric.phs</title>"), std::string::npos);
  EXPECT_NE(html.find("<script>\n/*\nlicence text\n*/\nwindow.__test = 1;\n</script>"), std::string::npos);
  // Nothing is fetched: no src= or href= but the empty icon.
  EXPECT_EQ(count(html, "src="), 0u);
  EXPECT_EQ(count(html, "href="), 1u);
  EXPECT_NE(html.find("<link rel=\"icon\" href=\"data:,\">"), std::string::npos);
  EXPECT_EQ(block(html, "phigs-scene"), nlohmann::json::parse(gltfText(scene)));
  const nlohmann::json trace = block(html, "phigs-trace");
  ASSERT_EQ(trace["rows"].size(), page.trace.size());
  EXPECT_EQ(trace["mode"], "symbolic");
  EXPECT_EQ(trace["truncated"], false);
  const nlohmann::json& row1 = trace["rows"][1];  // local(L41,REPLACE) in structure 4
  EXPECT_EQ(row1["label"], "local(L41,REPLACE)");
  EXPECT_EQ(row1["symbolic"], nlohmann::json::array({"L41", "I", "L41"}));
  EXPECT_EQ(row1["numeric"][0], "0.35    0    0 0.5\n   0 0.35    0 0.5\n   0    0 0.35 0.5\n   0    0    0   1");
  page.mode = MatrixMode::Numeric;
  EXPECT_EQ(block(htmlText(scene, page, testViewer), "phigs-trace")["mode"], "numeric");
}

TEST(ExportHtml, EveryPrimitiveRowNamesTheNodeWhoseMeshDrawsItsElement) {
  // Example 19.1: structure 6's execution node is left out (its group hangs from the root after
  // SET GLOBAL TRANSFORMATION), so the nodes after it are renumbered.
  for (const char* program : {"structures/robot_arm.phs", "structures/example_19_1_numeric.phs"}) {
    SCOPED_TRACE(program);
    checkPrimitiveRows(program);
  }
}

TEST(ExportHtml, ATraceOfAnotherTraversalIsAnErrorAndWritesNothing) {
  const auto s = Session::ofFile("structures/robot_arm.phs");
  const auto other = Session::ofFile("structures/example_19_1_numeric.phs");
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  const std::string path =
      (std::filesystem::temp_directory_path() / ("phigs_html_" + std::to_string(::getpid()) + ".html")).string();
  std::filesystem::remove(path);
  try {
    writeHtml(scene, pageOf(*other), path);
    FAIL() << "no ExportError";
  } catch (const ExportError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("the trace is not of this scene: its primitive row 1 (structure 4, element", 0), 0u)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ExportHtml, AViewerWithoutScriptIsAnErrorThatSaysHowToGetOne) {
  const auto s = Session::ofFile("structures/example_19_1_numeric.phs");
  const Scene scene = unfoldPostedNetworks(s->phigs, s->ws());
  try {
    htmlText(scene, pageOf(*s), HtmlViewer{});
    FAIL() << "no ExportError";
  } catch (const ExportError& e) {
    EXPECT_NE(std::string(e.what()).find("built without the web page viewer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("npm ci' in phigs/export/web"), std::string::npos) << e.what();
  }
}

TEST(ExportHtml, TextsAndTitlesCannotEndTheScriptElements) {
  Session s(R"(OPEN STRUCTURE (1)
TEXT 3 ((0, 0, 0), ((1, 0, 0), (0, 1, 0)), "</script><!--")
POLYLINE 3 ((0, 0, 0), (1, 1, 0))
CLOSE STRUCTURE
POST STRUCTURE (1)
)");
  const Scene scene = unfoldPostedNetworks(s.phigs, s.ws());
  HtmlPage page = pageOf(s, "<b>&\"");
  const std::string html = htmlText(scene, page, testViewer);
  EXPECT_EQ(count(html, "</script>"), 3u);  // the two JSON blocks and the viewer
  EXPECT_EQ(count(html, "<!--"), 0u);
  EXPECT_NE(html.find("<title>&lt;b&gt;&amp;&quot;</title>"), std::string::npos);
  EXPECT_EQ(block(html, "phigs-trace")["rows"][1]["label"], "text3(\"</script><!--\")");
}

TEST(ExportHtml, NamedMatricesMakeThePageSymbolic) {
  const auto named = Session::ofFile("structures/example_19_1_numeric.phs");
  EXPECT_TRUE(namesMatrices(named->phigs.store(), traceWorkstation(named->phigs.store(), named->ws())));
  Session anonymous(R"(OPEN STRUCTURE (1)
SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (1, 0, 0), REPLACE)
POLYLINE 3 ((0, 0, 0), (1, 1, 0))
CLOSE STRUCTURE
POST STRUCTURE (1)
)");
  EXPECT_FALSE(namesMatrices(anonymous.phigs.store(), traceWorkstation(anonymous.phigs.store(), anonymous.ws())));
}
