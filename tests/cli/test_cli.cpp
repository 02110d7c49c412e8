// The `phigs` command line, driven through runCli with string streams.
#include "cli_test_support.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include <phigs/error.hpp>
#include <phigs/script/source.hpp>

using namespace phigs::cli;
using namespace phigs::cli::test;
namespace fs = std::filesystem;

namespace {

const char* seedTable =
    "Operation                  | Local   | Global              | Composite\n"
    "---------------------------+---------+---------------------+--------------------\n"
    "post(4)                    | I       | I                   | I\n"
    "local(L41,REPLACE)         | L41     | I                   | L41\n"
    "global(G41)                | L41     | G41                 | G41*L41\n"
    "execute(6)                 | I       | G41*L41             | G41*L41\n"
    "local(L61,REPLACE)         | L61     | G41*L41             | G41*L41*L61\n"
    "global(G61)                | L61     | G61                 | G61*L61\n"
    "return(6->4)               | L41     | G41                 | G41*L41\n"
    "local(L42,POSTCONCATENATE) | L42*L41 | G41                 | G41*L42*L41\n"
    "execute(7)                 | I       | G41*L42*L41         | G41*L42*L41\n"
    "local(L71,REPLACE)         | L71     | G41*L42*L41         | G41*L42*L41*L71\n"
    "local(L72,PRECONCATENATE)  | L71*L72 | G41*L42*L41         | G41*L42*L41*L71*L72\n"
    "execute(10)                | I       | G41*L42*L41*L71*L72 | G41*L42*L41*L71*L72\n"
    "return(10->7)              | L71*L72 | G41*L42*L41         | G41*L42*L41*L71*L72\n"
    "return(7->4)               | L42*L41 | G41                 | G41*L42*L41\n";

}  // namespace

TEST(PhigsCommand, SymbolicTraceOfExample191PrintsTheSeedTableExactly) {
  const Result r = phigsCommand({"trace", source("structures/example_19_1.phs"), "--symbolic"});
  EXPECT_EQ(r.code, exitSuccess) << r.err;
  EXPECT_EQ(r.out, seedTable);
  EXPECT_EQ(r.err, "");
}

TEST(PhigsCommand, VersionAndHelp) {
  EXPECT_EQ(phigsCommand({"--version"}).out, "phigs " + version() + "\n");
  const Result help = phigsCommand({"--help"});
  EXPECT_EQ(help.code, exitSuccess);
  for (const char* command : {"run", "trace", "check", "archive"})
    EXPECT_NE(help.out.find(command), std::string::npos) << command;
  const Result traceHelp = phigsCommand({"trace", "--help"});
  EXPECT_EQ(traceHelp.code, exitSuccess);
  EXPECT_NE(traceHelp.out.find("--symbolic"), std::string::npos) << traceHelp.out;
}

TEST(PhigsCommand, BadCommandLinesExitWithTheUsageCode) {
  EXPECT_EQ(phigsCommand({}).code, exitUsage);
  const Result unknown = phigsCommand({"frobnicate", "x.phs"});
  EXPECT_EQ(unknown.code, exitUsage);
  EXPECT_EQ(unknown.err.rfind("phigs: error: unknown command 'frobnicate' (the commands are ", 0), 0u) << unknown.err;
  EXPECT_NE(unknown.err.find("trace"), std::string::npos) << unknown.err;
  EXPECT_EQ(phigsCommand({"trace"}).code, exitUsage);
  const Result badFormat = phigsCommand({"trace", "x.phs", "--format", "xml"});
  EXPECT_EQ(badFormat.code, exitUsage);
  EXPECT_NE(badFormat.err.find("xml"), std::string::npos) << badFormat.err;
}

TEST(PhigsCommand, TraceFormatsJsonAndCsv) {
  const Result json = phigsCommand({"trace", source("structures/example_19_1.phs"), "--symbolic", "--format", "json"});
  EXPECT_EQ(json.code, exitSuccess);
  EXPECT_EQ(json.out.substr(0, 12), "{\n  \"rows\": ");
  EXPECT_NE(json.out.find("\"label\": \"local(L41,REPLACE)\""), std::string::npos);
  const Result csv = phigsCommand({"trace", "-", "--format", "csv"},
                                  "OPEN STRUCTURE (1)\nLABEL (5)\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n");
  EXPECT_EQ(csv.out,
            "op,label,structure,element,depth,local,global,composite\n"
            "post,post(1),1,0,0,1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1,1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1,1 0 0 0 0 1 0 0 0 0 1 "
            "0 0 0 0 1\n"
            "label,label(5),1,1,0,1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1,1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1,1 0 0 0 0 1 0 0 0 0 "
            "1 0 0 0 0 1\n");
}

TEST(PhigsCommand, TraceOfAnotherWorkstation) {
  const std::string program = "OPEN WORKSTATION (2)\nPOST STRUCTURE (2, 9, 0.5)\n";
  EXPECT_EQ(phigsCommand({"trace", "-", "--workstation", "2", "--format", "csv", "--symbolic"}, program).out,
            "op,label,structure,element,depth,local,global,composite\npost,post(9),9,0,0,I,I,I\n");
  const Result closed = phigsCommand({"trace", "-"}, program);
  EXPECT_EQ(closed.code, exitScriptError);
  EXPECT_EQ(closed.err,
            "phigs: error: workstation 1 is not open after the program ran: nothing to trace (POST STRUCTURE (id) "
            "opens workstation 1)\n");
}

TEST(PhigsCommand, NumericTraceOfASymbolicProgramIsALocatedError) {
  const Result r = phigsCommand({"trace", source("structures/example_19_1.phs")});
  EXPECT_EQ(r.code, exitScriptError);
  EXPECT_NE(r.err.find("example_19_1.phs:8:29: error: matrix 'L41' is not defined"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(PhigsCommand, RunReadsStandardInputAndPrintsInquiries) {
  const Result r = phigsCommand({"run", "-"}, "OPEN STRUCTURE (1)\nLABEL (1)\nINQUIRE ELEMENT POINTER\n");
  EXPECT_EQ(r.code, exitSuccess);
  EXPECT_EQ(r.out, "ELEMENT POINTER: 1\n");
}

TEST(PhigsCommand, RunExecutesSeveralFilesInOneSession) {
  Scratch scratch;
  const std::string a = scratch.write("a.phs", "MATRIX M = SCALE 3 (2, 2, 2)\n");
  const std::string b = scratch.write("b.phs", "PRINT MATRIX (M)\n");
  EXPECT_EQ(phigsCommand({"run", a, b}).out, "MATRIX M: [2 0 0 0; 0 2 0 0; 0 0 2 0; 0 0 0 1]\n");
}

TEST(PhigsCommand, SyntaxErrorPrintsLocationLineAndCaretAndExits3) {
  const Result r = phigsCommand({"run", "-"}, "OPEN STRUCTURE (1)\nLABEL (1 2)\n");
  EXPECT_EQ(r.code, exitScriptError);
  EXPECT_EQ(
      r.err,
      "<stdin>:2:10: error: expected ',' or ')' in the argument list, found number '2'\nLABEL (1 2)\n         ^\n");
}

TEST(PhigsCommand, PhigsErrorsContinueUnlessStrict) {
  const std::string program = "OPEN STRUCTURE (1)\nSET ELEMENT POINTER AT LABEL (3)\nINQUIRE ELEMENT POINTER\n";
  const std::string message = "<stdin>:2:1: error 205 in SET ELEMENT POINTER AT LABEL: " +
                              std::string(phigs::errorText(phigs::ErrorCode::LabelNotFound)) + "\n";
  const Result lenient = phigsCommand({"run", "-"}, program);
  EXPECT_EQ(lenient.code, exitSuccess);
  EXPECT_EQ(lenient.err, message);
  EXPECT_EQ(lenient.out, "ELEMENT POINTER: 0\n");
  const Result strict = phigsCommand({"run", "--strict", "-"}, program);
  EXPECT_EQ(strict.code, exitPhigsError);
  EXPECT_EQ(strict.err, message);  // once: the fatal diagnostic
  EXPECT_EQ(strict.out, "");
  // ERROR HANDLING MODE OFF silences errors, but --strict still stops at the first one.
  const Result off = phigsCommand({"run", "--strict", "-"}, "SET ERROR HANDLING MODE (OFF)\n" + program);
  EXPECT_EQ(off.code, exitPhigsError);
  EXPECT_EQ(off.err, "<stdin>:3:1: error 205 in SET ELEMENT POINTER AT LABEL: " +
                         std::string(phigs::errorText(phigs::ErrorCode::LabelNotFound)) + "\n");
  EXPECT_EQ(off.out, "");
  const Result offInquiry =
      phigsCommand({"run", "--strict", "-"},
                   "SET ERROR HANDLING MODE (OFF)\nINQUIRE ELEMENT CONTENT (9, 1)\nINQUIRE ELEMENT POINTER\n");
  EXPECT_EQ(offInquiry.code, exitPhigsError);
  EXPECT_NE(offInquiry.err.find("<stdin>:2:1: error 201 in INQUIRE ELEMENT CONTENT"), std::string::npos)
      << offInquiry.err;
  const Result offLenient = phigsCommand({"run", "-"}, "SET ERROR HANDLING MODE (OFF)\n" + program);
  EXPECT_EQ(offLenient.code, exitSuccess);
  EXPECT_EQ(offLenient.err, "");
}

TEST(PhigsCommand, UnreadableFileExits5) {
  const Result r = phigsCommand({"run", "/nonexistent/program.phs"});
  EXPECT_EQ(r.code, exitIoError);
  EXPECT_EQ(r.err, "phigs: error: cannot read '/nonexistent/program.phs': No such file or directory\n");
}

TEST(PhigsCommand, AHundredMegabyteFileIsRefusedWithoutReadingIt) {
  Scratch scratch;
  const std::string path = scratch.write("big.phs", "");
  fs::resize_file(path, 100u * 1024 * 1024);  // sparse: costs no disk and no time
  const Result r = phigsCommand({"run", path});
  EXPECT_EQ(r.code, exitScriptError);
  EXPECT_EQ(r.err, path + ":1:1: error: program is larger than the limit of 64 MiB\n");
}

TEST(PhigsCommand, OversizedStandardInputIsRefused) {
  const Result r = phigsCommand({"run", "-"}, std::string(phigs::script::maxSourceBytes + 10, '\n'));
  EXPECT_EQ(r.code, exitScriptError);
  EXPECT_EQ(r.err, "<stdin>:1:1: error: program is larger than the limit of 64 MiB\n");
}

TEST(PhigsCommand, CheckPassesOnAMatchingGoldenAndPrintsADiffOtherwise) {
  Scratch scratch;
  const std::string golden = scratch.write("19_1.trace", seedTable);
  const Result pass =
      phigsCommand({"check", source("structures/example_19_1.phs"), "--symbolic", "--expect-trace", golden});
  EXPECT_EQ(pass.code, exitSuccess) << pass.out << pass.err;
  std::string wrong = seedTable;
  wrong.replace(wrong.find("G61*L61"), 7, "L61*G61");
  scratch.write("19_1.trace", wrong);
  const Result fail =
      phigsCommand({"check", source("structures/example_19_1.phs"), "--symbolic", "--expect-trace", golden});
  EXPECT_EQ(fail.code, exitCheckMismatch);
  EXPECT_NE(fail.out.find("(- expected, + actual):\n@@ line 6 @@\n"), std::string::npos) << fail.out;
  EXPECT_NE(fail.out.find("\n-global(G61)                | L61     | G61                 | L61*G61\n"
                          "+global(G61)                | L61     | G61                 | G61*L61\n"),
            std::string::npos)
      << fail.out;
}

TEST(PhigsCommand, CheckUpdateRegeneratesTheGolden) {
  Scratch scratch;
  const std::string golden = scratch.write("19_1.json", "stale");
  const Result r = phigsCommand(
      {"check", source("structures/example_19_1.phs"), "--symbolic", "--expect-trace", golden, "--update"});
  EXPECT_EQ(r.code, exitSuccess);
  const std::string text = Scratch::read(golden);
  EXPECT_EQ(text.substr(0, 12), "{\n  \"rows\": ");  // format from the golden's extension
  EXPECT_EQ(phigsCommand({"check", source("structures/example_19_1.phs"), "--symbolic", "--expect-trace", golden}).code,
            exitSuccess);
}

TEST(PhigsCommand, CheckWithAMissingGoldenExits5) {
  const Result r = phigsCommand(
      {"check", source("structures/example_19_1.phs"), "--symbolic", "--expect-trace", "/nonexistent/x.trace"});
  EXPECT_EQ(r.code, exitIoError);
  EXPECT_EQ(r.err, "phigs: error: cannot read '/nonexistent/x.trace': No such file or directory\n");
}

TEST(PhigsCommand, ArchiveThenRunReproducesTheTrace) {
  Scratch scratch;
  const std::string archive = (scratch.dir / "human.phs").string();
  const Result a = phigsCommand({"archive", source("structures/human_body.phs"), "-o", archive});
  ASSERT_EQ(a.code, exitSuccess) << a.err;
  const Result original = phigsCommand({"trace", source("structures/human_body.phs")});
  const Result retrieved = phigsCommand({"trace", archive});
  EXPECT_EQ(retrieved.code, exitSuccess) << retrieved.err;
  EXPECT_EQ(retrieved.out, original.out);
  EXPECT_EQ(phigsCommand({"archive", archive, "-o", "-"}).out, Scratch::read(archive));
}

TEST(PhigsCommand, ArchiveAtATimeHoldsTheAnimatedNetworkButNotTheAnimation) {
  // The walking figure at 0.3 s: the archive traces as the program does at --time 0.3, and
  // without the TIME SENSOR and routes it stays there at any time.
  Scratch scratch;
  const std::string archive = (scratch.dir / "walk.phs").string();
  const Result a = phigsCommand({"archive", source("structures/human_body.phs"), "--time", "0.3", "-o", archive});
  ASSERT_EQ(a.code, exitSuccess) << a.err;
  const Result animated = phigsCommand({"trace", source("structures/human_body.phs"), "--time", "0.3"});
  const Result still = phigsCommand({"trace", source("structures/human_body.phs")});
  const Result archived = phigsCommand({"trace", archive});
  EXPECT_EQ(archived.out, animated.out);
  EXPECT_NE(archived.out, still.out);
  EXPECT_EQ(Scratch::read(archive).find("TIME SENSOR"), std::string::npos);
  const Result later = phigsCommand({"trace", archive, "--time", "0.9"});
  EXPECT_EQ(later.out, animated.out);
  EXPECT_NE(later.err.find("defines no animation"), std::string::npos) << later.err;
}

TEST(PhigsCommand, ArchiveFailureLeavesNoFileAndExits5) {
  const Result r = phigsCommand({"archive", source("structures/car.phs"), "-o", "/nonexistent/dir/out.phs"});
  EXPECT_EQ(r.code, exitIoError);
  EXPECT_EQ(r.err,
            "phigs: error: cannot write '/nonexistent/dir/out.phs': cannot create a temporary file in "
            "'/nonexistent/dir': No such file or directory\n");
  EXPECT_FALSE(fs::exists("/nonexistent/dir/out.phs"));
}

TEST(PhigsCommand, TraceSendsProgramOutputToStandardError) {
  const Result r = phigsCommand({"trace", "-", "--format", "csv", "--symbolic"},
                                "INQUIRE STRUCTURE IDENTIFIERS\nPOST STRUCTURE (3)\n");
  EXPECT_EQ(r.err, "STRUCTURE IDENTIFIERS:\n");
  EXPECT_EQ(r.out, "op,label,structure,element,depth,local,global,composite\npost,post(3),3,0,0,I,I,I\n");
}

TEST(PhigsCommand, TheTourRunsEveryStatementAndOnlyItsSilencedPickFails) {
  const Result r = phigsCommand({"run", source("structures/tour.phs")});
  EXPECT_EQ(r.code, exitSuccess) << r.err;
  EXPECT_EQ(r.err, "");  // PICK on the trace workstation (error 60) runs with ERROR HANDLING MODE OFF
  // --strict stops at the first error even while the program has silenced errors.
  const Result strict = phigsCommand({"run", "--strict", source("structures/tour.phs")});
  EXPECT_EQ(strict.code, exitPhigsError);
  // The line of the tour's PICK statement, so that the tour can grow.
  const std::string tour = Scratch::read(source("structures/tour.phs"));
  const std::size_t pick = tour.find("\nPICK (");
  ASSERT_NE(pick, std::string::npos);
  const auto line = std::count(tour.begin(), tour.begin() + static_cast<std::ptrdiff_t>(pick) + 1, '\n') + 1;
  EXPECT_NE(strict.err.find("tour.phs:" + std::to_string(line) + ":1: error 60 in PICK"), std::string::npos)
      << strict.err;
  EXPECT_NE(r.out.find("STRUCTURE IDENTIFIERS: 100 101 106\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("CURRENT ELEMENT CONTENT: EXECUTE STRUCTURE (101)\n"), std::string::npos) << r.out;
}

TEST(PhigsCommand, TraceOfAnExponentialNetworkStopsAtMaxRowsAndSaysSo) {
  // 40 structures, each executing the next twice: 2^40 instances from a five-line program.
  const std::string program =
      "FOR i = 1 TO 40\nOPEN STRUCTURE (i)\nEXECUTE STRUCTURE (i + 1)\nEXECUTE STRUCTURE (i + 1)\n"
      "CLOSE STRUCTURE\nEND FOR\nPOST STRUCTURE (1)\n";
  const Result r = phigsCommand({"trace", "-", "--format", "csv", "--max-rows", "50"}, program);
  EXPECT_EQ(r.code, exitSuccess);
  EXPECT_EQ(r.err,
            "phigs: warning: the trace stopped after 50 rows (the network has more instances); raise "
            "--max-rows to see more\n");
  std::istringstream lines(r.out);
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 1u + 50u + 1u);  // header, 50 rows, the marker
  EXPECT_EQ(rows.back().substr(0, 36), "truncated,truncated(after 50 rows),0");
  EXPECT_EQ(phigsCommand({"trace", "-", "--max-rows", "0"}, program).code, exitUsage);
}

// ---- --time: the network at an animation time

namespace {
const std::string swingingArm = R"(OPEN STRUCTURE (1)
LABEL (1)
SET LOCAL TRANSFORMATION 3 (TRANSLATE 3 (0, 0, 0), REPLACE)
POLYLINE 3 ((0, 0, 0), (1, 0, 0))
CLOSE STRUCTURE
POST STRUCTURE (1)
TIME SENSOR (clock, 2)
POSITION INTERPOLATOR (move, (0, 1), ((0, 0, 0), (4, 0, 0)))
TRANSFORMATION TARGET (arm, 1, 1)
ROUTE (clock, move)
ROUTE (move, arm, TRANSLATION)
)";
}

TEST(PhigsCommand, TimeShowsTheNetworkAtThatTimeAndJsonRowsCarryIt) {
  const Result half = phigsCommand({"trace", "-", "--time", "1", "--format", "json"}, swingingArm);
  ASSERT_EQ(half.code, 0) << half.err;
  EXPECT_NE(half.out.find("\"time\": 1.0"), std::string::npos);
  // Half way: translated by 2 in x (row-major: the translation is the 4th number of row 1).
  const Result csv = phigsCommand({"trace", "-", "--time", "1", "--format", "csv"}, swingingArm);
  EXPECT_NE(csv.out.find("local,\"local(arm,REPLACE)\",1,2,0,1 0 0 2 0 1 0 0 0 0 1 0 0 0 0 1,"), std::string::npos)
      << csv.out;
  const Result table = phigsCommand({"trace", "-", "--time", "1"}, swingingArm);
  EXPECT_NE(table.out.find("local(arm,REPLACE)"), std::string::npos) << table.out;
  const Result before = phigsCommand({"trace", "-", "--time", "-1", "--format", "json"}, swingingArm);
  EXPECT_EQ(before.code, 0);
  EXPECT_EQ(before.out.find("arm"), std::string::npos);  // the program's own element: no animation yet
  EXPECT_NE(half.out, phigsCommand({"trace", "-", "--time", "2", "--format", "json"}, swingingArm).out);
  const Result plain = phigsCommand({"trace", "-", "--format", "json"}, swingingArm);
  EXPECT_EQ(plain.out.find("\"time\""), std::string::npos);
}

TEST(PhigsCommand, TimeWithoutAnAnimationWarnsAndABadTimeIsAUsageError) {
  const Result none = phigsCommand({"trace", source("structures/car.phs"), "--time", "1"});
  EXPECT_EQ(none.code, 0);
  EXPECT_NE(none.err.find("phigs: warning: the program defines no animation"), std::string::npos);
  for (const std::string bad : {"nan", "inf", "1e99", "soon"}) {
    const Result r = phigsCommand({"trace", "-", "--time", bad}, swingingArm);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find("--time"), std::string::npos) << r.err;
  }
}

TEST(PhigsCommand, AnAnimationTargetDeletedByTheProgramIsReportedAtTime) {
  const Result r =
      phigsCommand({"trace", "-", "--time", "1"},
                   swingingArm + "OPEN STRUCTURE (1)\nSET ELEMENT POINTER (1)\nDELETE ELEMENT\nCLOSE STRUCTURE\n");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("the animation cannot be applied at --time: arm: structure 1 no longer has LABEL 1"),
            std::string::npos)
      << r.err;
}

// ---- phigs graph: the network diagram

TEST(PhigsCommand, GraphWritesTheNetworkAsDotSvgOrPng) {
  Scratch scratch;
  const std::string dot = (scratch.dir / "net.dot").string(), svg = (scratch.dir / "net.svg").string();
  const Result r = phigsCommand({"graph", "--symbolic", source("structures/example_19_1.phs"), "-o", dot});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = Scratch::read(dot);
  // Figure 19.3: 4 executes 6 and 7, 7 executes 10; 4 is posted.
  EXPECT_NE(text.find("s4 [label=\"structure 4\\n5 elements\\nposted: ws 1 (0.5)\", peripheries=2"), std::string::npos)
      << text;
  EXPECT_NE(text.find("s4 -> s6 [label=\"element 3\"]"), std::string::npos);
  EXPECT_NE(text.find("s4 -> s7 [label=\"element 5\"]"), std::string::npos);
  EXPECT_NE(text.find("s7 -> s10 [label=\"element 3\"]"), std::string::npos);
  ASSERT_EQ(phigsCommand({"graph", "--symbolic", source("structures/example_19_1.phs"), "-o", svg}).code, 0);
  EXPECT_NE(Scratch::read(svg).find("structure 10"), std::string::npos);
  const Result bad = phigsCommand({"graph", source("structures/car.phs"), "-o", (scratch.dir / "net.pdf").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("-o must end in .dot, .svg or .png"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(scratch.dir / "net.pdf"));
}

// ---- phigs export: glTF and OBJ

TEST(PhigsCommand, ExportWritesGltfGlbX3dAndObjWithItsMtl) {
  Scratch scratch;
  const std::string arm = source("structures/robot_arm.phs");
  const Result gltf = phigsCommand({"export", arm, "-o", (scratch.dir / "arm.gltf").string()});
  ASSERT_EQ(gltf.code, 0) << gltf.err;
  EXPECT_EQ(gltf.err,
            "phigs: warning: 1 text primitive(s) (TEXT, ANNOTATION TEXT) not exported: glTF, OBJ and the web page have "
            "no text (.x3d keeps it)\n"
            "phigs: warning: the animation is not exported: its time sensors loop (give --duration S to export "
            "its first S seconds)\n");
  const std::string text = Scratch::read((scratch.dir / "arm.gltf").string());
  EXPECT_EQ(text.rfind("{\n \"accessors\"", 0), 0u) << text.substr(0, 40);
  EXPECT_NE(text.find("\"uri\": \"data:application/octet-stream;base64,"), std::string::npos);
  EXPECT_NE(text.find("\"name\": \"structure 1 [label 10] (posted)\""), std::string::npos);
  ASSERT_EQ(phigsCommand({"export", arm, "-o", (scratch.dir / "arm.GLB").string()}).code, 0);
  EXPECT_EQ(Scratch::read((scratch.dir / "arm.GLB").string()).substr(0, 4), "glTF");
  ASSERT_EQ(phigsCommand({"export", arm, "-o", (scratch.dir / "arm.obj").string()}).code, 0);
  EXPECT_NE(Scratch::read((scratch.dir / "arm.obj").string()).find("mtllib arm.mtl\n"), std::string::npos);
  EXPECT_NE(Scratch::read((scratch.dir / "arm.mtl").string()).find("newmtl colour0\n"), std::string::npos);
  const Result x3dRun = phigsCommand({"export", arm, "--duration", "4", "-o", (scratch.dir / "arm.X3D").string()});
  ASSERT_EQ(x3dRun.code, 0) << x3dRun.err;
  EXPECT_EQ(x3dRun.err, "");  // X3D keeps the text: nothing left out
  const std::string x3d = Scratch::read((scratch.dir / "arm.X3D").string());
  EXPECT_NE(x3d.find("<Text string='\"gripper\"'>"), std::string::npos);
  EXPECT_NE(x3d.find("<X3D profile=\"Interchange\" version=\"3.3\""), std::string::npos);
  EXPECT_NE(x3d.find("<!-- structure 1 [label 10] (posted) -->"), std::string::npos);
  EXPECT_NE(x3d.find("<TimeSensor DEF=\"A0_clock\" cycleInterval=\"4\" loop=\"true\"/>"), std::string::npos);
}

TEST(PhigsCommand, ExportWritesTheWebPageWithTheTraceOfTheSameNetwork) {
  Scratch scratch;
  const std::string page = (scratch.dir / "lesson.html").string();
  const Result r = phigsCommand({"export", source("structures/example_19_1_numeric.phs"), "-o", page});
  const char* required = std::getenv("PHIGS_REQUIRE_BROWSER");
  if (r.code == 3 && r.err.find("built without the web page viewer") != std::string::npos &&
      !(required && std::string(required) == "1"))
    GTEST_SKIP() << r.err;
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err,
            "phigs: warning: 1 text primitive(s) (TEXT, ANNOTATION TEXT) not exported: glTF, OBJ and the web page have "
            "no text (.x3d keeps it)\n");
  const std::string html = Scratch::read(page);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n", 0), 0u);
  EXPECT_NE(html.find("<title>example_19_1_numeric.phs</title>"), std::string::npos);
  EXPECT_NE(html.find("{\"mode\":\"symbolic\""), std::string::npos);  // it names its matrices
  ASSERT_EQ(phigsCommand({"export", "--numeric", source("structures/example_19_1_numeric.phs"), "-o", page}).code, 0);
  EXPECT_NE(Scratch::read(page).find("{\"mode\":\"numeric\""), std::string::npos);
  // At a time, and for one structure: the trace is of the same network.
  const std::string arm = source("structures/robot_arm.phs");
  const Result at = phigsCommand({"export", arm, "--time", "1", "-o", page});
  ASSERT_EQ(at.code, 0) << at.err;
  EXPECT_NE(at.err.find("the animation is not exported: .html files hold one moment (--time T chooses it)"),
            std::string::npos)
      << at.err;
  const Result one = phigsCommand({"export", arm, "--structure", "5", "--workstation", "9", "-o", page});
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(Scratch::read(page).find("\"label\":\"post(5)\""), std::string::npos);
  // 2^14 executions: more rows than a page's table holds.
  std::string wide;
  for (int s = 1; s <= 14; ++s)
    wide += "OPEN STRUCTURE (" + std::to_string(s) + ")\nEXECUTE STRUCTURE (" + std::to_string(s + 1) +
            ")\nEXECUTE STRUCTURE (" + std::to_string(s + 1) + ")\nCLOSE STRUCTURE\n";
  wide += "OPEN STRUCTURE (15)\nPOLYLINE 3 ((0, 0, 0), (1, 1, 0))\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n";
  const Result cut = phigsCommand({"export", scratch.write("wide.phs", wide), "-o", page});
  ASSERT_EQ(cut.code, 0) << cut.err;
  EXPECT_NE(cut.err.find("phigs: warning: the page's trace stops after 10000 rows (the network has more)\n"),
            std::string::npos)
      << cut.err;
  const std::string text = Scratch::read(page);
  EXPECT_NE(text.find("\"label\":\"truncated(after 10000 rows)\""), std::string::npos);
  EXPECT_NE(text.find("{\"mode\":\"numeric\",\"rows\":"), std::string::npos);
}

TEST(PhigsCommand, ExportAtATimeAppliesTheAnimationFirst) {
  Scratch scratch;
  const std::string arm = source("structures/robot_arm.phs");
  const std::string at0 = (scratch.dir / "t0.gltf").string(), at1 = (scratch.dir / "t1.gltf").string();
  ASSERT_EQ(phigsCommand({"export", arm, "-o", at0, "--time", "0"}).code, 0);
  ASSERT_EQ(phigsCommand({"export", arm, "-o", at1, "--time", "1"}).code, 0);
  // The elbow's angle at t = 0 is -50 degrees, at t = 1 (a quarter of the 4 s cycle, halfway to
  // the key at 0.5) -30: the node of structure 3 turns.
  EXPECT_NE(Scratch::read(at0), Scratch::read(at1));
  const Result none = phigsCommand({"export", source("structures/human_body.phs"), "-o", at0, "--time", "0.3"});
  EXPECT_EQ(none.code, 0) << none.err;
}

TEST(PhigsCommand, ExportErrorsSayWhatIsWrongAndWriteNothing) {
  Scratch scratch;
  const std::string arm = source("structures/robot_arm.phs");
  const Result bad = phigsCommand({"export", arm, "-o", (scratch.dir / "arm.fbx").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("-o must end in .gltf, .glb, .x3d, .obj or .html (the scene's format), not '"),
            std::string::npos)
      << bad.err;
  const Result unknown = phigsCommand({"export", arm, "--structure", "77", "-o", (scratch.dir / "arm.gltf").string()});
  EXPECT_EQ(unknown.code, 3);
  EXPECT_NE(unknown.err.find("cannot export: structure 77 does not exist"), std::string::npos) << unknown.err;
  const Result closed = phigsCommand({"export", arm, "--workstation", "5", "-o", (scratch.dir / "arm.gltf").string()});
  EXPECT_EQ(closed.code, 3);
  EXPECT_NE(closed.err.find("workstation 5 is not open after the program ran"), std::string::npos) << closed.err;
  const std::string nowhere = (scratch.dir / "no" / "arm.glb").string();
  const Result unwritable = phigsCommand({"export", arm, "-o", nowhere});
  EXPECT_EQ(unwritable.code, 5);
  EXPECT_NE(unwritable.err.find("cannot write '" + nowhere + "': "), std::string::npos) << unwritable.err;
  EXPECT_TRUE(fs::is_empty(scratch.dir)) << "a file was left behind";
  // One structure's network, coloured by the predefined table when no workstation is open.
  const Result one = phigsCommand(
      {"export", arm, "--structure", "5", "--workstation", "9", "-o", (scratch.dir / "finger.gltf").string()});
  EXPECT_EQ(one.code, 0) << one.err;
  EXPECT_NE(Scratch::read((scratch.dir / "finger.gltf").string()).find("\"structure 5 (posted)\""), std::string::npos);
}

TEST(PhigsCommand, ExportWritesTheAnimationAsChannelsForItsDuration) {
  Scratch scratch;
  const std::string arm = source("structures/robot_arm.phs"), out = (scratch.dir / "arm.gltf").string();
  const Result r = phigsCommand({"export", arm, "--duration", "4", "--fps", "5", "-o", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json g = nlohmann::json::parse(Scratch::read(out));
  ASSERT_EQ(g["animations"].size(), 1u);
  const auto& a = g["animations"][0];
  ASSERT_EQ(a["channels"].size(), 2u);  // the elbow and the wrist turn
  for (const auto& c : a["channels"]) EXPECT_EQ(c["target"]["path"], "rotation");
  EXPECT_EQ(g["accessors"][a["samplers"][0]["input"].get<std::size_t>()]["count"], 21);  // 0, 0.2, ..., 4 s
  // A ball that stops after 2 s: its natural duration, no --duration needed; OBJ holds one moment.
  const std::string ball = source("structures/bouncing_ball.phs");
  ASSERT_EQ(phigsCommand({"export", ball, "-o", out}).code, 0);
  EXPECT_EQ(nlohmann::json::parse(Scratch::read(out))["animations"][0]["samplers"].size() > 0, true);
  const Result obj = phigsCommand({"export", ball, "-o", (scratch.dir / "ball.obj").string()});
  EXPECT_EQ(obj.code, 0);
  EXPECT_NE(obj.err.find("the animation is not exported: .obj files hold one moment (--time T chooses it)"),
            std::string::npos)
      << obj.err;
}
