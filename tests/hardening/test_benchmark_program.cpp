// The standard benchmark network expressed as a structure program (explicit 16-number
// matrices) gives exactly the checksums of the network built in C++ and of the naive baseline,
// and `phigs bench` reports them.
#include "standard_network.hpp"

#include <phigs/cli/cli.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/trace.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace phigs;
using namespace phigs::bench;

namespace {

/// Runs `text` as a structure program in `phigs`.
void runProgram(Phigs& phigs, const std::string& text) {
  const script::SourceFile source{"network.phs", text};
  std::ostringstream out, diagnostics;
  registerTraceWorkstation(phigs);
  script::Interpreter interpreter(phigs, {}, {}, out, diagnostics);
  interpreter.run(script::parse(source));
  EXPECT_EQ(diagnostics.str(), "");
}

/// A program file removed when the test ends.
struct TempProgram {
  std::filesystem::path path;
  explicit TempProgram(const std::string& text, const std::string& name) {
    path = std::filesystem::temp_directory_path() / ("phigs_bench_" + std::to_string(::getpid()) + "_" + name + ".phs");
    std::ofstream(path) << text;
  }
  ~TempProgram() { std::filesystem::remove(path); }
};

struct CliResult {
  int code;
  std::string out, err;
};

CliResult phigsCli(const std::vector<std::string>& args) {
  std::istringstream in;
  std::ostringstream out, err;
  const int code = cli::runCli(args, cli::Streams{in, out, err});
  return {code, out.str(), err.str()};
}

}  // namespace

TEST(BenchmarkProgram, TheStandardNetworkAsAProgramGivesTheChecksumsOfTheCppBuildAndTheBaseline) {
  for (const NetworkShape shape : {NetworkShape{10, 3, 8}, NetworkShape{4, 4, 5}, NetworkShape{1000, 1, 8}}) {
    SCOPED_TRACE("B=" + std::to_string(shape.branching) + " D=" + std::to_string(shape.depth));
    const NetworkData data = makeNetworkData(shape);
    Phigs built;
    buildNetwork(built, data);
    Phigs scripted;
    runProgram(scripted, networkProgram(data));

    const Checksums baseline = baselineTraversal(data, true);
    const Checksums fromCpp = phigsTraversal(built.store(), rootStructure, true);
    const Checksums fromProgram = phigsTraversal(scripted.store(), rootStructure, true);
    long long instances = 1;
    for (int d = 0; d < shape.depth; ++d) instances *= shape.branching;
    EXPECT_EQ(baseline.instances, instances);
    EXPECT_EQ(fromCpp.instances, instances);
    EXPECT_EQ(fromProgram.instances, instances);
    EXPECT_EQ(fromCpp.composite, baseline.composite);  // bit for bit: same products, same order
    EXPECT_EQ(fromCpp.points, baseline.points);
    EXPECT_EQ(fromProgram.composite, baseline.composite);
    EXPECT_EQ(fromProgram.points, baseline.points);
  }
}

TEST(BenchmarkProgram, MatricesAreRoundedToFloatAndTheLeafHoldsPPoints) {
  const Matrix4 m = standardMatrix(2, 3);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(entry(m, r, c), static_cast<double>(static_cast<float>(entry(m, r, c))));
  EXPECT_EQ(entry(m, 3, 3), 1.0);
  // Rotation part orthonormal (to float precision), translation in [0.5, 1.5).
  const glm::dvec3 x(entry(m, 0, 0), entry(m, 1, 0), entry(m, 2, 0));
  EXPECT_NEAR(glm::dot(x, x), 1.0, 1e-6);
  EXPECT_GE(entry(m, 0, 3), 0.5);
  EXPECT_LT(entry(m, 0, 3), 1.5);
  EXPECT_EQ(standardPoint(0), Point3(0.3f, 0.0, 0.0));
  EXPECT_EQ(makeNetworkData({2, 2, 6}).leafPoints.size(), 6u);
}

TEST(PhigsBench, JsonReportsInstancesMedianAndTheExactChecksums) {
  const NetworkData data = makeNetworkData({10, 3, 8});
  const Checksums expected = baselineTraversal(data, true);
  const TempProgram program(networkProgram(data), "json");
  const CliResult r = phigsCli({"bench", program.path.string(), "--points", "--repeat", "3", "--format", "json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report.at("instances").get<long long>(), 1000);
  EXPECT_EQ(report.at("checksum_composite").get<double>(), expected.composite);
  EXPECT_EQ(report.at("checksum_points").get<double>(), expected.points);
  EXPECT_GE(report.at("median_ms").get<double>(), 0.0);
  EXPECT_EQ(report.at("workload"), "T2");
  EXPECT_EQ(report.at("repeat"), 3);
}

TEST(PhigsBench, TextFormatTimesT1AndStillReportsBothChecksums) {
  const NetworkData data = makeNetworkData({4, 2, 3});
  const Checksums expected = baselineTraversal(data, true);
  const TempProgram program(networkProgram(data), "text");
  const CliResult r = phigsCli({"bench", program.path.string(), "--repeat", "1"});
  ASSERT_EQ(r.code, 0) << r.err;
  char composite[40], points[40];
  std::snprintf(composite, sizeof composite, "%.17g", expected.composite);
  std::snprintf(points, sizeof points, "%.17g", expected.points);
  EXPECT_NE(r.out.find("instances           16\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(T1, 1 runs)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::string("checksum_composite  ") + composite + "\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::string("checksum_points     ") + points + "\n"), std::string::npos) << r.out;
}

TEST(PhigsBench, AProgramThatPostsNothingIsAnErrorWithExitCode3) {
  const TempProgram program("OPEN STRUCTURE (1)\nLABEL (1)\nCLOSE STRUCTURE\n", "unposted");
  const CliResult r = phigsCli({"bench", program.path.string()});
  EXPECT_EQ(r.code, cli::exitScriptError);
  EXPECT_EQ(r.err,
            "phigs: error: nothing is posted on workstation 1 after the program ran: nothing to time "
            "(POST STRUCTURE (id) posts on workstation 1)\n");
  EXPECT_EQ(r.out, "");
}

TEST(PhigsBench, AnExponentialNetworkIsRefusedBeforeItIsTraversed) {
  // 50 structures, each executing the next twice: 2^50 leaf instances from a 150-line program.
  std::string text;
  for (int i = 1; i <= 50; ++i)
    text += "OPEN STRUCTURE (" + std::to_string(i) + ")\nEXECUTE STRUCTURE (" + std::to_string(i + 1) +
            ")\nEXECUTE STRUCTURE (" + std::to_string(i + 1) + ")\nCLOSE STRUCTURE\n";
  text += "OPEN STRUCTURE (51)\nPOLYLINE 3 ((0, 0, 0), (1, 1, 1))\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n";
  const TempProgram program(text, "exponential");
  const CliResult r = phigsCli({"bench", program.path.string()});
  EXPECT_EQ(r.code, cli::exitScriptError);
  EXPECT_EQ(r.err,
            "phigs: error: a traversal of what is posted on workstation 1 visits 3.378e+15 elements, "
            "more than --max-elements 1e+09: nothing is timed\n");
  EXPECT_EQ(r.out, "");
}

TEST(PhigsBench, MaxElementsBoundsTheNetworksItTimes) {
  // Levels of 1, 2 and 4 instances hold 4 elements each, and 8 leaf instances 1: 36 visits.
  const NetworkData data = makeNetworkData({2, 3, 4});
  const TempProgram program(networkProgram(data), "bounded");
  const CliResult refused = phigsCli({"bench", program.path.string(), "--max-elements", "10"});
  EXPECT_EQ(refused.code, cli::exitScriptError);
  EXPECT_NE(refused.err.find("visits 36 elements, more than --max-elements 10"), std::string::npos) << refused.err;
  const CliResult timed = phigsCli({"bench", program.path.string(), "--max-elements", "36", "--repeat", "1"});
  EXPECT_EQ(timed.code, cli::exitSuccess) << timed.err;
  EXPECT_NE(timed.out.find("instances           8\n"), std::string::npos) << timed.out;
}

TEST(PhigsBench, RepeatBelowOneIsAUsageError) {
  const TempProgram program("POST STRUCTURE (1)\n", "repeat");
  const CliResult r = phigsCli({"bench", program.path.string(), "--repeat", "0"});
  EXPECT_EQ(r.code, cli::exitUsage);
  EXPECT_NE(r.err.find("--repeat"), std::string::npos) << r.err;
}

TEST(PhigsBench, AnUnknownFormatIsAUsageError) {
  const TempProgram program("POST STRUCTURE (1)\n", "format");
  const CliResult r = phigsCli({"bench", program.path.string(), "--format", "xml"});
  EXPECT_EQ(r.code, cli::exitUsage);
  EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
}

TEST(PhigsBench, AMissingFileIsAnIoError) {
  const CliResult r = phigsCli({"bench", "/nonexistent/network.phs"});
  EXPECT_EQ(r.code, cli::exitIoError);
  EXPECT_EQ(r.err, "phigs: error: cannot read '/nonexistent/network.phs': No such file or directory\n");
}
