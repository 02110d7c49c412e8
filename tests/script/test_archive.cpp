// ARCHIVE STRUCTURES as a program: exact numbers, escapes, and the round trip of every
// shipped structure program (identical store, postings and traces).
#include "script_test_support.hpp"

#include <phigs/script/archive.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <numbers>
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
    for (std::size_t i = 0; i < ea.size(); ++i) EXPECT_TRUE(ea[i] == eb[i]) << "structure " << toInt(id) << " element " << i + 1;
  }
}

} // namespace

TEST(ExactNumber, IsTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(exactNumber(0.1), "0.1");
  EXPECT_EQ(exactNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(exactNumber(-0.0), "-0");
  EXPECT_EQ(exactNumber(1e-300), "1e-300");
  EXPECT_EQ(exactNumber(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  for (double v : {0.1 + 0.2, std::numbers::pi, -1e-17, 123456789.125}) EXPECT_EQ(std::strtod(exactNumber(v).c_str(), nullptr), v);
}

TEST(Quoted, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(quoted("a\"b\\c\nd\x01" "é"), "\"a\\\"b\\\\c\\nd\\x01é\"");
}

TEST(Archive, StringsAndApplicationDataRoundTripByteForByte) {
  ScriptRun first;
  first("OPEN STRUCTURE (1)\nAPPLICATION DATA (\"\\x00\\x7f\\\"\\\\ \\n\\t\")\nTEXT ((0, 0), \"Príklad 19.1\")\nCLOSE STRUCTURE\n");
  ScriptRun second;
  second(archiveOf(first.phigs));
  expectSameStore(first.phigs, second.phigs);
  EXPECT_EQ(std::get<ApplicationData>(second.phigs.store().find(StructureId{1})->elements()[0]).data,
            std::string("\0\x7f\"\\ \n\t", 7));
}

TEST(Archive, MatricesRoundTripBitExactlyWithTheirNames) {
  ScriptRun first;
  first("MATRIX R = ROTATE Z (33) * SCALE 3 (0.1, 1e-7, 3)\nOPEN STRUCTURE (1)\nSET LOCAL TRANSFORMATION 3 (R, POST)\n"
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
  first("OPEN STRUCTURE (1)\nLABEL (3)\nPOLYLINE ((0, 0), (1, 1))\nPOLYMARKER 3 ((1, 2, 3))\nPOLYMARKER ()\n"
        "FILL AREA ((0, 0), (1, 0), (1, 1))\nFILL AREA SET (((0, 0), (1, 0), (1, 1)))\nFILL AREA SET 3 ()\n"
        "TEXT 3 ((1, 2, 3), ((1, 0, 0), (0, 1, 0)), \"t\")\nSET POLYLINE COLOUR INDEX (2)\nSET LINETYPE (2)\n"
        "SET LINEWIDTH SCALE FACTOR (0.3)\nSET POLYMARKER COLOUR INDEX (3)\nSET MARKER TYPE (5)\n"
        "SET MARKER SIZE SCALE FACTOR (2)\nSET INTERIOR COLOUR INDEX (4)\nSET INTERIOR STYLE (HATCH)\n"
        "SET EDGE COLOUR INDEX (5)\nSET EDGE FLAG (ON)\nSET EDGETYPE (2)\nSET EDGEWIDTH SCALE FACTOR (1.5)\n"
        "SET TEXT COLOUR INDEX (6)\nSET CHARACTER HEIGHT (0.07)\nSET CHARACTER UP VECTOR ((-1, 0))\n"
        "SET TEXT PATH (LEFT)\nADD NAMES TO SET ((1, 2))\nADD NAMES TO SET (3)\nADD NAMES TO SET (())\n"
        "REMOVE NAMES FROM SET ((2))\nSET PICK IDENTIFIER (9)\nSET VIEW INDEX (1)\nEXECUTE STRUCTURE (2)\n"
        "SET LOCAL TRANSFORMATION ([1 2 3; 4 5 6; 0 0 1], REPLACE)\nCLOSE STRUCTURE\n");
  ScriptRun second;
  second(archiveOf(first.phigs));
  expectSameStore(first.phigs, second.phigs);
  EXPECT_EQ(second.err.str(), "");
}

TEST(Archive, WorkstationTablesAndPostingsRoundTrip) {
  ScriptRun first;
  first("OPEN WORKSTATION (2)\nSET COLOUR REPRESENTATION (2, 3, (0.25, 0.5, 1))\n"
        "SET WORKSTATION VIEWPORT 3 (2, (0, 0.5, 0, 0.5, 0, 1))\nSET HIGHLIGHTING FILTER (2, 4, (5, 6))\n"
        "SET VIEW REPRESENTATION 3 (2, 1, ROTATE X (5), SCALE 3 (1, 2, 1), (0, 1, 0, 1, 0, 1), CLIP, NOCLIP, CLIP)\n"
        "POST STRUCTURE (2, 7, 0.25)\nPOST STRUCTURE (2, 8, 0.25)\nPOST STRUCTURE (2, 6, 0.75)\n");
  ScriptRun second;
  second(archiveOf(first.phigs));
  const Workstation& a = *first.phigs.workstation(WorkstationId{2});
  const Workstation& b = *second.phigs.workstation(WorkstationId{2});
  EXPECT_EQ(a.colourTable(), b.colourTable());
  EXPECT_EQ(a.viewTable(), b.viewTable());
  EXPECT_EQ(a.viewport(), b.viewport());
  EXPECT_EQ(a.highlightingFilter(), b.highlightingFilter());
  ASSERT_EQ(a.postedStructures().size(), b.postedStructures().size());
  for (std::size_t i = 0; i < a.postedStructures().size(); ++i) {
    EXPECT_EQ(a.postedStructures()[i].structure, b.postedStructures()[i].structure);
    EXPECT_EQ(a.postedStructures()[i].priority, b.postedStructures()[i].priority);
  }
}

TEST(Archive, DescribeElementWritesTheMatrixInlineAndTheNameAsAComment) {
  SetLocalTransformation3 e{translate3({1, 2, 3}), ComposeType::Preconcatenate, "T"};
  EXPECT_EQ(describeElement(e), "SET LOCAL TRANSFORMATION 3 ([1 0 0 1; 0 1 0 2; 0 0 1 3; 0 0 0 1], PRECONCATENATE) // T");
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
  EXPECT_EQ(writeArchiveFile(missing, run.phigs).substr(0, 14), "cannot create ");
  EXPECT_FALSE(std::filesystem::exists(missing));
  std::filesystem::remove_all(dir);
}
