// ARCHIVE STRUCTURES as a program: exact numbers, escapes, and the round trip of every
// shipped structure program (identical store, postings and traces).
#include "script_test_support.hpp"

#include <phigs/script/archive.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <unistd.h>

using namespace phigs;
using namespace phigs::script;
using phigs::script::test::ScriptRun;

namespace {

std::string archiveOf(const Phigs& ph) {
  std::ostringstream out;
  writeArchive(out, ph);
  return out.str();
}

std::string traceText(const Phigs& ph, MatrixMode mode) {
  if (!ph.workstation(WorkstationId{1})) return "workstation 1 is not open";
  std::ostringstream out;
  writeTable(out, traceWorkstation(ph.store(), *ph.workstation(WorkstationId{1})), mode);
  return out.str();
}

void expectSameStore(const Phigs& a, const Phigs& b) {
  ASSERT_EQ(a.inquireStructureIdentifiers(), b.inquireStructureIdentifiers());
  for (StructureId id : a.inquireStructureIdentifiers()) {
    const auto& ea = a.store().find(id)->elements();
    const auto& eb = b.store().find(id)->elements();
    ASSERT_EQ(ea.size(), eb.size()) << "structure " << toInt(id);
    for (std::size_t i = 0; i < ea.size(); ++i)
      EXPECT_TRUE(ea[i] == eb[i]) << "structure " << toInt(id) << " element " << i + 1;
  }
}

}  // namespace

TEST(ExactNumber, IsTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(exactNumber(0.1), "0.1");
  EXPECT_EQ(exactNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(exactNumber(-0.0), "-0");
  EXPECT_EQ(exactNumber(1e-300), "1e-300");
  EXPECT_EQ(exactNumber(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  for (double v : {0.1 + 0.2, std::numbers::pi, -1e-17, 123456789.125})
    EXPECT_EQ(std::strtod(exactNumber(v).c_str(), nullptr), v);
}

TEST(Quoted, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(quoted("a\"b\\c\nd\x01"
                   "é"),
            "\"a\\\"b\\\\c\\nd\\x01é\"");
}

TEST(Archive, StringsAndApplicationDataRoundTripByteForByte) {
  ScriptRun first;
  first(
      "OPEN STRUCTURE (1)\nAPPLICATION DATA (\"\\x00\\x7f\\\"\\\\ \\n\\t\")\nTEXT ((0, 0), \"Príklad 19.1\")\nCLOSE "
      "STRUCTURE\n");
  ScriptRun second;
  second(archiveOf(first.phigs));
  expectSameStore(first.phigs, second.phigs);
  EXPECT_EQ(std::get<ApplicationData>(second.phigs.store().find(StructureId{1})->elements()[0]).data,
            std::string("\0\x7f\"\\ \n\t", 7));
}

TEST(Archive, MatricesRoundTripBitExactlyWithTheirNames) {
  ScriptRun first;
  first(
      "MATRIX R = ROTATE Z (33) * SCALE 3 (0.1, 1e-7, 3)\nOPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION 3 (R, POST)\n"
      "SET LOCAL TRANSFORMATION 3 (ROTATE Y (1), PRE)\nSET GLOBAL TRANSFORMATION (ROTATE (7))\nCLOSE STRUCTURE\n");
  const std::string text = archiveOf(first.phigs);
  EXPECT_NE(text.find("MATRIX R = ["), std::string::npos) << text;
  EXPECT_NE(text.find("SET LOCAL TRANSFORMATION 3 (R, POSTCONCATENATE)"), std::string::npos) << text;
  ScriptRun second;
  second(text);
  expectSameStore(first.phigs, second.phigs);
}

TEST(Archive, EveryElementTypeRoundTrips) {
  ScriptRun first;
  first(
      "OPEN STRUCTURE (1)\nLABEL (3)\nPOLYLINE ((0, 0), (1, 1))\nPOLYMARKER 3 ((1, 2, 3))\nPOLYMARKER ()\n"
      "FILL AREA ((0, 0), (1, 0), (1, 1))\nFILL AREA SET (((0, 0), (1, 0), (1, 1)))\nFILL AREA SET 3 ()\n"
      "TEXT 3 ((1, 2, 3), ((1, 0, 0), (0, 1, 0)), \"t\")\nSET POLYLINE COLOUR INDEX (2)\nSET LINETYPE (2)\n"
      "SET LINEWIDTH SCALE FACTOR (0.3)\nSET POLYMARKER COLOUR INDEX (3)\nSET MARKER TYPE (5)\n"
      "SET MARKER SIZE SCALE FACTOR (2)\nSET INTERIOR COLOUR INDEX (4)\nSET INTERIOR STYLE (HATCH)\n"
      "SET EDGE COLOUR INDEX (5)\nSET EDGE FLAG (ON)\nSET EDGETYPE (2)\nSET EDGEWIDTH SCALE FACTOR (1.5)\n"
      "SET TEXT COLOUR INDEX (6)\nSET CHARACTER HEIGHT (0.07)\nSET CHARACTER UP VECTOR ((-1, 0))\n"
      "SET TEXT PATH (LEFT)\nSET TEXT FONT (3)\nSET TEXT PRECISION (CHAR)\nSET CHARACTER EXPANSION FACTOR (0.1)\n"
      "SET CHARACTER SPACING (-0.25)\nSET TEXT ALIGNMENT (RIGHT, BOTTOM)\n"
      "ANNOTATION TEXT RELATIVE 3 ((1, 2, 3), (0.25, 0, -0.5), \"a\")\nANNOTATION TEXT RELATIVE ((1, 2), (0, 0.1), "
      "\"b\")\n"
      "SET ANNOTATION TEXT CHARACTER HEIGHT (0.03)\nSET ANNOTATION TEXT CHARACTER UP VECTOR ((1, 1))\n"
      "SET ANNOTATION TEXT PATH (UP)\nSET ANNOTATION TEXT ALIGNMENT (CENTRE, HALF)\nSET ANNOTATION STYLE (2)\n"
      "SET INTERIOR STYLE INDEX (5)\nSET PATTERN SIZE ((0.125, 3))\nSET PATTERN REFERENCE POINT ((-1, 2.5))\n"
      "SET PATTERN REFERENCE POINT AND VECTORS ((1, 2, 3), ((0, 1, 0), (0.5, 0, 1)))\n"
      "SET MODELLING CLIPPING VOLUME 3 (INTERSECT, ((0.1, 0, 0), (-1, 0.5, 0)), ((0, 0, 2), (0, 0, 1)))\n"
      "SET MODELLING CLIPPING VOLUME (REPLACE, ((0.25, 1), (0, -1)))\nSET MODELLING CLIPPING VOLUME 3 (REPLACE)\n"
      "SET MODELLING CLIPPING INDICATOR (CLIP)\nRESTORE MODELLING CLIPPING VOLUME\n"
      "ADD NAMES TO SET ((1, 2))\nADD NAMES TO SET (3)\nADD NAMES TO SET (())\n"
      "REMOVE NAMES FROM SET ((2))\nSET PICK IDENTIFIER (9)\nSET VIEW INDEX (1)\nEXECUTE STRUCTURE (2)\n"
      "SET POLYLINE INDEX (2)\nSET POLYMARKER INDEX (3)\nSET TEXT INDEX (4)\nSET INTERIOR INDEX (5)\nSET EDGE INDEX "
      "(6)\n"
      "SET INDIVIDUAL ASF (INTERIOR_STYLE_INDEX, BUNDLED)\n"
      "SET HLHSR IDENTIFIER (1)\n"
      "SET LOCAL TRANSFORMATION ([1 2 3; 4 5 6; 0 0 1], REPLACE)\n"
      "SET LOCAL TRANSFORMATION 3 ([1 0 0 2; 0 1 0 0; 0 0 1 0; 0 0 0 1], PRECONCATENATE)\n"
      "SET GLOBAL TRANSFORMATION 3 ([1 0 0 0; 0 2 0 0; 0 0 1 0; 0 0 0 1])\n"
      "SET GLOBAL TRANSFORMATION ([1 0 3; 0 1 0; 0 0 1])\nAPPLICATION DATA (\"x\")\nPOLYLINE 3 ((0, 0, 0), (1, 1, 1))\n"
      "POLYMARKER ((1, 2))\nFILL AREA 3 ((0, 0, 0), (1, 0, 0), (1, 1, 0))\nTEXT ((0, 0), \"u\")\n"
      "CELL ARRAY 3 ((0, 0, 0), (1, 0, 0.5), (0, 1, 0), 2, 2, (1, 2, 3, 4))\nCELL ARRAY ((0, 0), (1, 1), 1, 1, (7))\n"
      "CELL ARRAY ((0, 0), (1, 1), 0, 3, ())\n"
      "GENERALIZED DRAWING PRIMITIVE 3 (-2, (0.1), (0.5, 0.25, 1))\nGENERALIZED DRAWING PRIMITIVE (-8, (), (0, 0), "
      "(1, 0), (0, 0.5))\nGENERALIZED DRAWING PRIMITIVE (77, (1, 0.3, -2))\n"
      "GENERALIZED STRUCTURE ELEMENT (-7, \"gse\")\nCLOSE STRUCTURE\n");
  // The program uses every element type: a new type without a writer case fails here.
  std::set<ElementType> used;
  for (const Element& e : first.phigs.store().find(StructureId{1})->elements()) used.insert(typeOf(e));
  for (int t = static_cast<int>(ElementType::Nil) + 1; t < elementTypeCount; ++t)
    EXPECT_TRUE(used.contains(static_cast<ElementType>(t))) << functionName(static_cast<ElementType>(t));
  ScriptRun second;
  second(archiveOf(first.phigs));
  expectSameStore(first.phigs, second.phigs);
  EXPECT_EQ(second.err.str(), "");
}

TEST(Archive, TextAttributesRoundTripThroughTheArchiveReader) {
  // readArchive accepts only the statements the writer writes: the new elements must be among them.
  ScriptRun first;
  first(
      "OPEN STRUCTURE (4)\nSET TEXT FONT (2)\nSET TEXT PRECISION (STROKE)\nSET CHARACTER EXPANSION FACTOR (1.25)\n"
      "SET CHARACTER SPACING (0.1)\nSET TEXT ALIGNMENT (CENTRE, CAP)\nTEXT ((0, 0), \"P\xc3\xadklad\")\n"
      "ANNOTATION TEXT RELATIVE 3 ((1, 2, 3), (0.25, 0, 0), \"a\")\nSET ANNOTATION TEXT CHARACTER HEIGHT (0.03)\n"
      "SET ANNOTATION TEXT CHARACTER UP VECTOR ((1, 1))\nSET ANNOTATION TEXT PATH (UP)\n"
      "SET ANNOTATION TEXT ALIGNMENT (CENTRE, HALF)\nSET ANNOTATION STYLE (2)\n"
      "ANNOTATION TEXT RELATIVE ((1, 2), (0, 0.1), \"b\")\nCLOSE STRUCTURE\n");
  const ArchivedStructures read = readArchive(SourceFile{"a.phar", archiveOf(first.phigs)});
  ASSERT_EQ(read.size(), 1u);
  const auto& elements = read.begin()->second;
  ASSERT_EQ(elements.size(), 13u);
  EXPECT_EQ(elements, first.phigs.store().find(StructureId{4})->elements());
  EXPECT_EQ(std::get<SetTextAlignment>(elements[4]).alignment,
            (TextAlignment{HorizontalAlignment::Centre, VerticalAlignment::Cap}));
  EXPECT_EQ(std::get<Text>(elements[5]).text, "P\xc3\xadklad");
}

TEST(Archive, WorkstationTablesAndPostingsRoundTrip) {
  ScriptRun first;
  first(
      "OPEN WORKSTATION (2)\nSET COLOUR REPRESENTATION (2, 3, (0.25, 0.5, 1))\n"
      "SET PATTERN REPRESENTATION (2, 4, 3, 2, (1, 2, 3, 4, 5, 6))\nSET PATTERN REPRESENTATION (2, 1, 1, 1, (7))\n"
      "SET WORKSTATION VIEWPORT 3 (2, (0, 0.5, 0, 0.5, 0, 1))\nSET HIGHLIGHTING FILTER (2, 4, (5, 6))\n"
      "SET POLYLINE REPRESENTATION (2, 7, 3, 0.5, 9)\nSET POLYMARKER REPRESENTATION (2, 1, 5, 2, 3)\n"
      "SET TEXT REPRESENTATION (2, 2, 3, STROKE, 1.25, 0.5, 4)\nSET INTERIOR REPRESENTATION (2, 3, PATTERN, 2, 0)\n"
      "SET EDGE REPRESENTATION (2, 4, ON, 3, 2.5, 6)\n"
      "SET VIEW REPRESENTATION 3 (2, 1, ROTATE X (5), SCALE 3 (1, 2, 1), (0, 1, 0, 1, 0, 1), CLIP, NOCLIP, CLIP)\n"
      "SET HLHSR MODE (2, 1)\nSET COLOUR MODEL (2, HLS)\nSET COLOUR REPRESENTATION (2, 9, (0.5, 0.25, 1))\n"
      "POST STRUCTURE (2, 7, 0.25)\nPOST STRUCTURE (2, 8, 0.25)\nPOST STRUCTURE (2, 6, 0.75)\n");
  ScriptRun second;
  second(archiveOf(first.phigs));
  const Workstation& a = *first.phigs.workstation(WorkstationId{2});
  const Workstation& b = *second.phigs.workstation(WorkstationId{2});
  EXPECT_EQ(a.colourTable(), b.colourTable());
  // The table holds RGB, written before the model: HLS (0.5, 0.25, 1) comes back as (0, 0.5, 0.5).
  EXPECT_EQ(b.colourModel(), ColourModel::Hls);
  EXPECT_EQ(b.realizedColour(9), (Colour{0, 0.5, 0.5}));
  EXPECT_EQ(b.realizedColour(3), (Colour{0.25, 0.5, 1}));
  EXPECT_EQ(a.viewTable(), b.viewTable());
  EXPECT_EQ(a.patternTable(), b.patternTable());
  EXPECT_EQ(a.bundleTables(), b.bundleTables());
  EXPECT_NE(b.bundleTables(), predefinedBundles());
  EXPECT_EQ(b.bundleTables().text.at(2), (TextBundle{3, TextPrecision::Stroke, 1.25, 0.5, 4}));
  EXPECT_EQ(b.realizedPattern(4), (PatternRepresentation{3, 2, {1, 2, 3, 4, 5, 6}}));
  EXPECT_EQ(b.realizedPattern(1), (PatternRepresentation{1, 1, {7}}));
  EXPECT_EQ(a.viewport(), b.viewport());
  EXPECT_EQ(a.highlightingFilter(), b.highlightingFilter());
  EXPECT_EQ(b.hlhsrModeState().requested, 1);  // requested by SET HLHSR MODE, current at the next update
  EXPECT_EQ(a.hlhsrModeState().requested, b.hlhsrModeState().requested);
  const std::vector<PostedStructure> postedA = a.postedStructures().toVector();
  const std::vector<PostedStructure> postedB = b.postedStructures().toVector();
  ASSERT_EQ(postedA.size(), postedB.size());
  for (std::size_t i = 0; i < postedA.size(); ++i) {
    EXPECT_EQ(postedA[i].structure, postedB[i].structure);
    EXPECT_EQ(postedA[i].priority, postedB[i].priority);
  }
}

TEST(Archive, DescribeElementWritesTheMatrixInlineAndTheNameAsAComment) {
  SetLocalTransformation3 e{translate3({1, 2, 3}), ComposeType::Preconcatenate, "T"};
  EXPECT_EQ(describeElement(e),
            "SET LOCAL TRANSFORMATION 3 ([1 0 0 1; 0 1 0 2; 0 0 1 3; 0 0 0 1], PRECONCATENATE) // T");
}

TEST(Archive, NamesThatAreNotIdentifiersAreWrittenInline) {
  Phigs ph;
  ph.openStructure(StructureId{1});
  ph.setGlobalTransformation3(scale3({2, 2, 2}), "not a name");
  ph.closeStructure();
  const std::string text = archiveOf(ph);
  EXPECT_NE(text.find("// the matrix name \"not a name\" is not an identifier and is not archived\n"
                      "SET GLOBAL TRANSFORMATION 3 ([2 0 0 0; 0 2 0 0; 0 0 2 0; 0 0 0 1])"),
            std::string::npos)
      << text;
}

class ShippedProgram : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedProgram, ArchiveThenRetrieveGivesAnIdenticalStoreAndIdenticalTraces) {
  ScriptOptions options;
  options.symbolic = true;
  ScriptRun original(options);
  original(test::sourceFile(std::string("structures/") + GetParam() + ".phs"));
  ASSERT_EQ(original.err.str(), "");
  const std::string archive = archiveOf(original.phigs);
  ScriptRun retrieved;  // numeric: an archive defines every matrix it uses
  retrieved(archive);
  EXPECT_EQ(retrieved.err.str(), "");
  expectSameStore(original.phigs, retrieved.phigs);
  EXPECT_EQ(traceText(original.phigs, MatrixMode::Symbolic), traceText(retrieved.phigs, MatrixMode::Symbolic));
  EXPECT_EQ(traceText(original.phigs, MatrixMode::Numeric), traceText(retrieved.phigs, MatrixMode::Numeric));
  EXPECT_EQ(archiveOf(retrieved.phigs), archive);  // archiving is a fixed point
}

INSTANTIATE_TEST_SUITE_P(Structures, ShippedProgram, ::testing::ValuesIn(test::shippedPrograms));

TEST(ArchiveFile, WritesAtomicallyAndReportsFailures) {
  const auto dir = std::filesystem::temp_directory_path() / ("phigs_archive_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nLABEL (1)\nCLOSE STRUCTURE\n");
  const std::string path = (dir / "out.phs").string();
  {
    std::ofstream old(path);
    old << "old content";
  }
  EXPECT_EQ(writeArchiveFile(path, run.phigs), "");
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, archiveOf(run.phigs));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  const std::string missing = (dir / "no such dir" / "out.phs").string();
  EXPECT_EQ(writeArchiveFile(missing, run.phigs), "cannot write '" + missing +
                                                      "': cannot create a temporary file in '" +
                                                      (dir / "no such dir").string() + "': No such file or directory");
  EXPECT_FALSE(std::filesystem::exists(missing));
  std::filesystem::remove_all(dir);
}

// ---- Archive files opened by a program: OPEN ARCHIVE FILE, ARCHIVE, RETRIEVE, conflicts

namespace {

using phigs::script::test::ArchiveDir;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void writeFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// The label values of a structure's LABEL elements, or {-1} if it does not exist.
std::vector<int> labels(const Phigs& ph, int id) {
  const Structure* s = ph.store().find(StructureId{id});
  if (!s) return {-1};
  std::vector<int> out;
  for (const Element& e : s->elements())
    if (const auto* l = std::get_if<Label>(&e)) out.push_back(l->label);
  return out;
}

/// Writes an archive holding structure 1 (LABEL 1, EXECUTE 2) and 2 (LABEL 2) to `path`.
void writeTwoStructureArchive(const std::string& path) {
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nLABEL (1)\nEXECUTE STRUCTURE (2)\nCLOSE STRUCTURE\nOPEN STRUCTURE (2)\nLABEL (2)\nCLOSE "
      "STRUCTURE\n"
      "OPEN ARCHIVE FILE (1, \"" +
      path + "\")\nARCHIVE ALL STRUCTURES (1)\nCLOSE ARCHIVE FILE (1)\n");
  ASSERT_EQ(run.err.str(), "");
}

std::string open(const std::string& path) { return "OPEN ARCHIVE FILE (1, \"" + path + "\")\n"; }

/// `body` sealed by hand as the writer seals it: a count of `structures` and the FNV-1a of `body`.
std::string sealed(const std::string& body, int structures) {
  std::uint64_t hash = 14695981039346656037ull;
  for (char c : body) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char seal[80];
  std::snprintf(seal, sizeof seal, "// END OF ARCHIVE: %d structures, fnv1a64 %016llx\n", structures,
                static_cast<unsigned long long>(hash));
  return body + seal;
}

}  // namespace

TEST(ArchiveStatements, RetrievalConflictsFollowAbandonMaintainAndUpdate) {
  ArchiveDir d;
  writeTwoStructureArchive(d.path());
  const std::string session = "OPEN STRUCTURE (1)\nLABEL (9)\nCLOSE STRUCTURE\n" + open(d.path());
  {
    ScriptRun run;  // the ISO default retrieval flag is ABANDON: nothing is retrieved
    run(session + "RETRIEVE ALL STRUCTURES (1)\n");
    EXPECT_EQ(run.err.str(),
              "test.phs:5:1: error 405 in RETRIEVE ALL STRUCTURES: Ignoring function, name conflict "
              "occurred while conflict resolution flag has value ABANDON\n");
    EXPECT_EQ(labels(run.phigs, 1), std::vector<int>{9});
    EXPECT_EQ(labels(run.phigs, 2), std::vector<int>{-1});
  }
  {
    ScriptRun run;  // MAINTAIN: the store's 1 stays, 2 arrives
    run(session + "SET CONFLICT RESOLUTION (UPDATE, MAINTAIN)\nRETRIEVE ALL STRUCTURES (1)\n");
    EXPECT_EQ(run.err.str(), "");
    EXPECT_EQ(labels(run.phigs, 1), std::vector<int>{9});
    EXPECT_EQ(labels(run.phigs, 2), std::vector<int>{2});
  }
  {
    ScriptRun run;  // UPDATE: the store's 1 is emptied and refilled; its posting stays
    run(session + "POST STRUCTURE (1)\nSET CONFLICT RESOLUTION (UPDATE, UPDATE)\nRETRIEVE STRUCTURES (1, (1))\n");
    EXPECT_EQ(run.err.str(), "");
    EXPECT_EQ(labels(run.phigs, 1), std::vector<int>{1});
    EXPECT_EQ(labels(run.phigs, 2), std::vector<int>{});  // created empty by the EXECUTE
    EXPECT_EQ(run.phigs.workstation(WorkstationId{1})->postedStructures().size(), 1u);
  }
  {
    ScriptRun run;  // networks: 1 brings 2; a missing identifier is warning 408 and an empty structure
    run(open(d.path()) + "RETRIEVE STRUCTURE NETWORKS (1, (1))\nRETRIEVE STRUCTURES (1, (7))\n");
    EXPECT_EQ(labels(run.phigs, 2), std::vector<int>{2});
    EXPECT_EQ(labels(run.phigs, 7), std::vector<int>{});
    EXPECT_NE(run.err.str().find("test.phs:3:1: warning 408 in RETRIEVE STRUCTURES"), std::string::npos)
        << run.err.str();
  }
}

TEST(ArchiveStatements, ArchivalConflictsFollowAbandonMaintainAndUpdate) {
  ArchiveDir d;
  writeTwoStructureArchive(d.path());
  const std::string before = readFile(d.path());
  const std::string session =
      "OPEN STRUCTURE (1)\nLABEL (5)\nCLOSE STRUCTURE\nOPEN STRUCTURE (3)\nLABEL (3)\nCLOSE STRUCTURE\n" +
      open(d.path());
  auto archived = [&](int id) {
    ScriptRun reader;
    reader(open(d.path()) + "SET CONFLICT RESOLUTION (UPDATE, UPDATE)\nRETRIEVE ALL STRUCTURES (1)\n");
    return labels(reader.phigs, id);
  };
  {
    ScriptRun run;
    run(session + "SET CONFLICT RESOLUTION (ABANDON, ABANDON)\nARCHIVE ALL STRUCTURES (1)\n");
    EXPECT_NE(run.err.str().find("error 405 in ARCHIVE ALL STRUCTURES"), std::string::npos);
    EXPECT_EQ(readFile(d.path()), before);  // nothing written
  }
  {
    ScriptRun run;
    // Closed before the reader opens it: an open archive is locked against other sessions.
    run(session + "SET CONFLICT RESOLUTION (MAINTAIN, ABANDON)\nARCHIVE ALL STRUCTURES (1)\nCLOSE ARCHIVE FILE (1)\n");
    EXPECT_EQ(run.err.str(), "");
    EXPECT_EQ(archived(1), std::vector<int>{1});  // the archive's copy stays
    EXPECT_EQ(archived(3), std::vector<int>{3});  // the new one is added
  }
  {
    ScriptRun run;  // the ISO default archival flag is UPDATE
    run(session + "ARCHIVE STRUCTURES (1, (1, 42))\nRETRIEVE STRUCTURE IDENTIFIERS (1)\nCLOSE ARCHIVE FILE (1)\n");
    EXPECT_EQ(run.err.str(),
              "test.phs:8:1: warning 200 in ARCHIVE STRUCTURES: Warning, ignoring structures that do not exist\n");
    EXPECT_EQ(archived(1), std::vector<int>{5});
    EXPECT_EQ(run.out.str(), "ARCHIVE 1 STRUCTURE IDENTIFIERS: 1 2 3\n");  // 42 is not in the store: skipped
  }
  {
    ScriptRun run;
    run(open(d.path()) +
        "DELETE STRUCTURES FROM ARCHIVE (1, (3, 99))\nINQUIRE ALL CONFLICTING STRUCTURES (1)\n"
        "DELETE ALL STRUCTURES FROM ARCHIVE (1)\nRETRIEVE STRUCTURE IDENTIFIERS (1)\n");
    EXPECT_EQ(run.err.str(),
              "test.phs:2:1: warning 407 in DELETE STRUCTURES FROM ARCHIVE: Warning, some of the "
              "specified structures do not exist on the archive file\n");
    EXPECT_EQ(run.out.str(), "CONFLICTING STRUCTURES 1:\nARCHIVE 1 STRUCTURE IDENTIFIERS:\n");
  }
}

TEST(ArchiveStatements, ADamagedArchiveIsRefusedWithALocatedNoteAndChangesNothing) {
  ArchiveDir d;
  ScriptRun writer;
  writer(
      "FOR i = 1 TO 3\nOPEN STRUCTURE (i)\nLABEL (i)\nPOLYLINE 3 ((0, 0, 0), (1, 1, i))\nCLOSE STRUCTURE\nEND FOR\n" +
      open(d.path("good.phs")) + "ARCHIVE ALL STRUCTURES (1)\n");
  const std::string good = readFile(d.path("good.phs"));
  ASSERT_GT(good.size(), 200u);
  const std::size_t half = good.size() / 2;
  const std::size_t lineCut = good.rfind('\n', good.size() - 2) + 1;  // just before the seal line
  std::string digit = good;
  digit[digit.find("LABEL (2)") + 7] = '7';  // still a valid program: only the checksum knows
  const struct {
    const char* name;
    std::string text;
    std::string note;
  } cases[] = {
      {"half.phs", good.substr(0, half), "truncated archive"},
      {"lines.phs", good.substr(0, lineCut), "truncated archive"},
      {"digit.phs", digit, "damaged archive: the contents do not match the checksum"},
      {"program.phs", "OPEN STRUCTURE (1)\nCLOSE STRUCTURE\n", "not a phigs archive"},
      {"empty.phs", "", "not a phigs archive"},
  };
  for (const auto& c : cases) {
    writeFile(d.path(c.name), c.text);
    ScriptRun run;
    run("OPEN STRUCTURE (50)\nLABEL (5)\nCLOSE STRUCTURE\n" + open(d.path(c.name)) + "RETRIEVE ALL STRUCTURES (1)\n");
    const std::string err = run.err.str();
    EXPECT_EQ(err.rfind("test.phs:4:1: error 403 in OPEN ARCHIVE FILE: Ignoring function, the archive file is not a "
                        "PHIGS archive file\n" +
                            d.path(c.name) + ":",
                        0),
              0u)
        << c.name << "\n"
        << err;
    EXPECT_NE(err.find(c.note), std::string::npos) << c.name << "\n" << err;
    EXPECT_NE(err.find("test.phs:5:1: error 7 in RETRIEVE ALL STRUCTURES"), std::string::npos) << c.name;
    EXPECT_EQ(run.phigs.inquireStructureIdentifiers(), std::vector<StructureId>{StructureId{50}}) << c.name;
    EXPECT_EQ(readFile(d.path(c.name)), c.text) << c.name;  // the damaged file is left as it was
  }
  // The truncation is located at the line where the seal should be.
  writeFile(d.path("lines.phs"), good.substr(0, lineCut));
  ScriptRun run;
  run(open(d.path("lines.phs")));
  const int lastLine = static_cast<int>(
      std::count(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(lineCut), '\n'));  // its last line
  EXPECT_NE(run.err.str().find(d.path("lines.phs") + ":" + std::to_string(lastLine) + ":1: error: truncated archive"),
            std::string::npos)
      << run.err.str();
}

TEST(ArchiveStatements, AnErrorInsideASealedArchiveIsLocatedInTheArchive) {
  // A file that is sealed correctly but whose statements fail (hand-made): the archive's own
  // diagnostic, with line, column and caret, is the note.
  ArchiveDir d;
  writeFile(d.path(), sealed("// ARCHIVE STRUCTURES: the structure store as a structure program.\nOPEN STRUCTURE (1)\n"
                             "LABEL (x)\n",
                             1));
  ScriptRun run;
  run(open(d.path()));
  EXPECT_NE(run.err.str().find(d.path() + ":3:8: error: "), std::string::npos) << run.err.str();
  EXPECT_TRUE(run.interpreter.archives().empty());
}

TEST(ArchiveStatements, ASealWhoseCountDiffersFromTheStructuresTheFileOpensIsRefused) {
  // Sealed correctly (hand-made), but the seal counts 2 structures and the file opens 1: the
  // second one was cut out together with its EXECUTE, and the checksum was redone.
  ArchiveDir d;
  writeFile(d.path(), sealed("// ARCHIVE STRUCTURES: the structure store as a structure program.\nOPEN STRUCTURE (1)\n"
                             "EXECUTE STRUCTURE (2)\nCLOSE STRUCTURE\n",
                             2));
  ScriptRun run;
  run(open(d.path()));
  EXPECT_NE(
      run.err.str().find(d.path() + ":5:1: error: damaged archive: the seal counts 2 structures, the file opens 1"),
      std::string::npos)
      << run.err.str();
  EXPECT_TRUE(run.interpreter.archives().empty());
}

TEST(ArchiveStatements, ReadingAForgedArchiveOnlyBuildsStructures) {
  // A re-sealed archive whose body opens, writes or deletes other files, loops or sleeps: it
  // is refused (403, located at the statement) before anything runs, and no file changes.
  ArchiveDir d;
  const std::string header = "// ARCHIVE STRUCTURES: the structure store as a structure program.\n";
  const std::string victim = d.path("victim.phs");
  writeTwoStructureArchive(victim);
  const std::string victimBefore = readFile(victim);
  const std::string created = d.path("created.phs");
  struct Case {
    std::string body;
    std::string statement;
  };
  const std::vector<Case> cases = {
      {"OPEN ARCHIVE FILE (2, \"" + victim + "\")\nDELETE ALL STRUCTURES FROM ARCHIVE (2)\n", "OPEN ARCHIVE FILE"},
      {"OPEN ARCHIVE FILE (2, \"" + created + "\")\n", "OPEN ARCHIVE FILE"},
      {"ARCHIVE ALL STRUCTURES (1)\n", "ARCHIVE ALL STRUCTURES"},
      {"DELETE STRUCTURES FROM ARCHIVE (1, 1)\n", "DELETE STRUCTURES FROM ARCHIVE"},
      {"CLOSE ARCHIVE FILE (1)\n", "CLOSE ARCHIVE FILE"},
      {"SLEEP (100000)\n", "SLEEP"},
      {"INQUIRE STRUCTURE IDENTIFIERS\n", "INQUIRE STRUCTURE IDENTIFIERS"},
      {"FOR i = 1 TO 3\n  LABEL (i)\nEND FOR\n", "a FOR loop"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.body);
    const std::string forged = d.path("forged.phs");
    writeFile(forged, sealed(header + "OPEN STRUCTURE (1)\nLABEL (1)\n" + c.body + "CLOSE STRUCTURE\n", 1));
    ScriptRun run;
    run(open(forged));
    EXPECT_NE(run.err.str().find("error 403 in OPEN ARCHIVE FILE"), std::string::npos) << run.err.str();
    const std::string where = forged + ":4:1: error: not allowed in an archive: ";
    EXPECT_NE(run.err.str().find(where), std::string::npos) << run.err.str();
    EXPECT_NE(run.err.str().find(c.statement), std::string::npos) << run.err.str();
    EXPECT_TRUE(run.interpreter.archives().empty());
    EXPECT_TRUE(run.phigs.inquireStructureIdentifiers().empty());
    EXPECT_EQ(readFile(victim), victimBefore);
    EXPECT_FALSE(std::filesystem::exists(created));
  }
}

TEST(ArchiveStatements, ArchivesThatOpenThemselvesOrEachOtherAreRefusedWithoutRecursion) {
  ArchiveDir d;
  const std::string header = "// ARCHIVE STRUCTURES: the structure store as a structure program.\n";
  const std::string a = d.path("a.phs"), b = d.path("b.phs");
  writeFile(a, sealed(header + "OPEN ARCHIVE FILE (1, \"" + a + "\")\nOPEN ARCHIVE FILE (2, \"" + b + "\")\n", 0));
  writeFile(b, sealed(header + "OPEN ARCHIVE FILE (1, \"" + a + "\")\n", 0));
  const std::string aBefore = readFile(a), bBefore = readFile(b);
  for (const std::string& path : {a, b}) {
    ScriptRun run;
    run(open(path));
    EXPECT_NE(run.err.str().find(path + ":2:1: error: not allowed in an archive: the statement OPEN ARCHIVE FILE"),
              std::string::npos)
        << run.err.str();
    EXPECT_TRUE(run.interpreter.archives().empty());
  }
  EXPECT_EQ(readFile(a), aBefore);
  EXPECT_EQ(readFile(b), bBefore);
}

TEST(ArchiveStatements, AStructureThatIsOnlyExecutedIsNotArchivedAndItsStoreCopyIsKept) {
  ArchiveDir d;
  {
    ScriptRun run;  // 1 executes 2; only 1 is archived
    run("OPEN STRUCTURE (1)\nLABEL (1)\nEXECUTE STRUCTURE (2)\nCLOSE STRUCTURE\nOPEN STRUCTURE (2)\nLABEL (2)\n"
        "CLOSE STRUCTURE\n" +
        open(d.path()) + "ARCHIVE STRUCTURES (1, (1))\nRETRIEVE STRUCTURE IDENTIFIERS (1)\n");
    EXPECT_EQ(run.err.str(), "");
    EXPECT_EQ(run.out.str(), "ARCHIVE 1 STRUCTURE IDENTIFIERS: 1\n");
  }
  EXPECT_EQ(readFile(d.path()).find("OPEN STRUCTURE (2)"), std::string::npos);
  {
    ScriptRun run;  // the store's own 2 is no conflict and keeps its content, even under UPDATE
    run("OPEN STRUCTURE (2)\nLABEL (99)\nCLOSE STRUCTURE\nSET CONFLICT RESOLUTION (UPDATE, UPDATE)\n" + open(d.path()) +
        "INQUIRE ALL CONFLICTING STRUCTURES (1)\nRETRIEVE ALL STRUCTURES (1)\n");
    EXPECT_EQ(run.err.str(), "");
    EXPECT_EQ(run.out.str(), "CONFLICTING STRUCTURES 1:\n");
    EXPECT_EQ(labels(run.phigs, 1), std::vector<int>{1});
    EXPECT_EQ(labels(run.phigs, 2), std::vector<int>{99});
  }
  {
    ScriptRun run;  // into an empty store the EXECUTE creates 2 empty, with no warning 408
    run(open(d.path()) + "RETRIEVE STRUCTURE NETWORKS (1, (1))\n");
    EXPECT_EQ(run.err.str(), "");
    EXPECT_EQ(labels(run.phigs, 1), std::vector<int>{1});
    EXPECT_EQ(labels(run.phigs, 2), std::vector<int>{});
  }
  {
    ScriptRun run;  // an empty structure that is archived is the archive's; deleted, it stays deleted
    run("OPEN STRUCTURE (1)\nEXECUTE STRUCTURE (2)\nCLOSE STRUCTURE\n" + open(d.path("b.phs")) +
        "ARCHIVE STRUCTURES (1, (1, 2))\nRETRIEVE STRUCTURE IDENTIFIERS (1)\nDELETE STRUCTURES FROM ARCHIVE (1, (2))\n"
        "RETRIEVE STRUCTURE IDENTIFIERS (1)\nCLOSE ARCHIVE FILE (1)\n" +
        open(d.path("b.phs")) + "RETRIEVE STRUCTURE IDENTIFIERS (1)\n");
    EXPECT_EQ(run.err.str(), "");
    EXPECT_EQ(run.out.str(),
              "ARCHIVE 1 STRUCTURE IDENTIFIERS: 1 2\nARCHIVE 1 STRUCTURE IDENTIFIERS: 1\n"
              "ARCHIVE 1 STRUCTURE IDENTIFIERS: 1\n");
  }
}

TEST(ArchiveStatements, PathsAreRetrievedFromTheArchiveNotFromTheStore) {
  // The archive holds 101 → 102, 103 → 104 (a diamond); the store then holds something else.
  ArchiveDir d;
  ScriptRun run;
  run("OPEN STRUCTURE (101)\nEXECUTE STRUCTURE (102)\nEXECUTE STRUCTURE (103)\nCLOSE STRUCTURE\n"
      "OPEN STRUCTURE (102)\nEXECUTE STRUCTURE (104)\nCLOSE STRUCTURE\nOPEN STRUCTURE (103)\nLABEL (3)\n"
      "EXECUTE STRUCTURE (104)\nCLOSE STRUCTURE\n" +
      open(d.path()) +
      "ARCHIVE STRUCTURES (1, (101, 102, 103))\nDELETE ALL STRUCTURES\nOPEN STRUCTURE (7)\nEXECUTE STRUCTURE (104)\n"
      "CLOSE STRUCTURE\n"
      "RETRIEVE PATHS TO ANCESTORS (1, 104, TOP_FIRST, 0)\nRETRIEVE PATHS TO ANCESTORS (1, 104, BOTTOM_FIRST, 2)\n"
      "RETRIEVE PATHS TO ANCESTORS (1, 101, TOP_FIRST, 0)\nRETRIEVE PATHS TO DESCENDANTS (1, 101, TOP_FIRST, 2)\n"
      "RETRIEVE PATHS TO DESCENDANTS (1, 104, TOP_FIRST, 0)\nRETRIEVE PATHS TO ANCESTORS (1, 7, TOP_FIRST, 0)\n");
  EXPECT_EQ(run.err.str(), "");
  EXPECT_EQ(run.out.str(),
            "ARCHIVE 1 PATHS TO ANCESTORS 104: 2 paths\n"
            "  (101, 1) (102, 1) (104, 0)\n"
            "  (101, 2) (103, 2) (104, 0)\n"
            "ARCHIVE 1 PATHS TO ANCESTORS 104: 2 paths\n"
            "  (102, 1) (104, 0)\n"
            "  (103, 2) (104, 0)\n"
            "ARCHIVE 1 PATHS TO ANCESTORS 101: 1 path\n"
            "  (101, 0)\n"
            "ARCHIVE 1 PATHS TO DESCENDANTS 101: 2 paths\n"
            "  (101, 1) (102, 1)\n"
            "  (101, 2) (103, 2)\n"
            "ARCHIVE 1 PATHS TO DESCENDANTS 104: 1 path\n"
            "  (104, 0)\n"
            "ARCHIVE 1 PATHS TO ANCESTORS 7: 0 paths\n");   // 7 is the store's, not the archive's
  EXPECT_EQ(labels(run.phigs, 103), std::vector<int>{-1});  // nothing was retrieved
}

TEST(ArchiveStatements, RetrievePathsReportsItsErrorsAndPrintsNothing) {
  ArchiveDir d;
  ScriptRun run;
  run("RETRIEVE PATHS TO ANCESTORS (1, 1, TOP_FIRST, 0)\n" + open(d.path()) +
      "RETRIEVE PATHS TO DESCENDANTS (2, 1, TOP_FIRST, 0)\nRETRIEVE PATHS TO ANCESTORS (1, 1, TOP_FIRST, -1)\n");
  EXPECT_EQ(run.err.str(),
            "test.phs:1:1: error 7 in RETRIEVE PATHS TO ANCESTORS: Ignoring function, function requires state "
            "(PHOP, *, *, AROP)\n"
            "test.phs:3:1: error 404 in RETRIEVE PATHS TO DESCENDANTS: Ignoring function, the specified archive file "
            "is not open\n"
            "test.phs:4:1: error 207 in RETRIEVE PATHS TO ANCESTORS: Ignoring function, the specified path depth is "
            "less than zero\n");
  EXPECT_EQ(run.out.str(), "");
}

TEST(ArchiveStatements, ErrorsOfTheArchiveFunctions) {
  ArchiveDir d;
  ScriptRun run;
  run("RETRIEVE ALL STRUCTURES (1)\n" + open(d.path()) + open(d.path("b.phs")) + "CLOSE ARCHIVE FILE (2)\n" +
      "OPEN ARCHIVE FILE (3, \"" + d.path("no such dir/x.phs") + "\")\n");
  const std::string err = run.err.str();
  EXPECT_NE(err.find("test.phs:1:1: error 7 in RETRIEVE ALL STRUCTURES"), std::string::npos) << err;
  EXPECT_NE(err.find("test.phs:3:1: error 402 in OPEN ARCHIVE FILE"), std::string::npos) << err;
  EXPECT_NE(err.find("test.phs:4:1: error 404 in CLOSE ARCHIVE FILE"), std::string::npos) << err;
  EXPECT_NE(err.find("test.phs:5:1: error 400 in OPEN ARCHIVE FILE"), std::string::npos) << err;
  EXPECT_NE(err.find("cannot create a temporary file in"), std::string::npos) << err;
  EXPECT_TRUE(std::filesystem::exists(d.path()));  // a missing archive file is created, empty
  std::string many;
  for (int i = 10; i < 18; ++i)
    many += "OPEN ARCHIVE FILE (" + std::to_string(i) + ", \"" + d.path(std::to_string(i)) + "\")\n";
  ScriptRun full;
  full(many + "OPEN ARCHIVE FILE (99, \"" + d.path("99") + "\")\nINQUIRE ARCHIVE FILES\n");
  EXPECT_EQ(full.err.str(),
            "test.phs:9:1: error 401 in OPEN ARCHIVE FILE: Ignoring function, opening this archive "
            "file would exceed the maximum number of simultaneously open archive files\n");
  EXPECT_EQ(full.interpreter.archives().size(), 8u);
}

TEST(ArchiveStatements, AHostCanTurnArchiveFilesOff) {
  ArchiveDir d;
  ScriptOptions options;
  options.allowArchiveFiles = false;
  ScriptRun run(options);
  run(open(d.path()));
  EXPECT_EQ(run.err.str(),
            "test.phs:1:1: error 400 in OPEN ARCHIVE FILE: Ignoring function, the archive file cannot be "
            "opened\n  archive files are turned off (--no-files)\n");
  EXPECT_FALSE(std::filesystem::exists(d.path()));
}

TEST(ArchiveStatements, ArchivingAStructureThatDoesNotExistWarns200AndArchivesTheRest) {
  ArchiveDir d;
  ScriptRun run;
  run("OPEN STRUCTURE (1)\nLABEL (1)\nCLOSE STRUCTURE\n" + open(d.path()) +
      "ARCHIVE STRUCTURES (1, (1, 9))\nARCHIVE STRUCTURE NETWORKS (1, 8)\nRETRIEVE STRUCTURE IDENTIFIERS (1)\n");
  EXPECT_EQ(
      run.err.str(),
      "test.phs:5:1: warning 200 in ARCHIVE STRUCTURES: Warning, ignoring structures that do not exist\n"
      "test.phs:6:1: warning 200 in ARCHIVE STRUCTURE NETWORKS: Warning, ignoring structures that do not exist\n");
  EXPECT_EQ(run.out.str(), "ARCHIVE 1 STRUCTURE IDENTIFIERS: 1\n");
  EXPECT_EQ(run.interpreter.phigsErrorCount(), 0);
}

TEST(ArchiveStatements, RetrieveStructureNetworksReportsItsOwnName) {
  ArchiveDir d;
  writeTwoStructureArchive(d.path());
  ScriptRun run;
  run("OPEN STRUCTURE (2)\nCLOSE STRUCTURE\n" + open(d.path()) +
      "SET CONFLICT RESOLUTION (UPDATE, ABANDON)\nRETRIEVE STRUCTURE NETWORKS (1, 1)\n");
  EXPECT_NE(run.err.str().find("test.phs:5:1: error 405 in RETRIEVE STRUCTURE NETWORKS"), std::string::npos)
      << run.err.str();
  EXPECT_FALSE(run.phigs.store().exists(StructureId{1}));
}

TEST(ArchiveStatements, ASealWithANegativeCountIsMalformedAndCrlfLineEndsAreNamed) {
  ArchiveDir d;
  const std::string body =
      "// ARCHIVE STRUCTURES: the structure store as a structure program.\nOPEN STRUCTURE (1)\nCLOSE STRUCTURE\n";
  std::string forged = sealed(body, 1);
  const std::size_t count = forged.find("1 structures");
  forged.replace(count, 1, "-3");
  writeFile(d.path(), forged);
  ScriptRun run;
  run(open(d.path()));
  EXPECT_NE(run.err.str().find("damaged archive: the seal line is malformed"), std::string::npos) << run.err.str();
  EXPECT_EQ(run.err.str().find("18446744073709551613"), std::string::npos) << run.err.str();
  // The same archive converted to CRLF: refused, and the message says why it no longer matches.
  std::string crlf;
  for (char c : sealed(body, 1)) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  writeFile(d.path("crlf.phs"), crlf);
  ScriptRun again;
  again(open(d.path("crlf.phs")));
  EXPECT_NE(again.err.str().find("CRLF line ends"), std::string::npos) << again.err.str();
  EXPECT_TRUE(again.interpreter.archives().empty());
}
